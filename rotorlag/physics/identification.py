"""Frequency and damping of a free decay (paper section 4; REFERENCES
section 5). Pure numpy/scipy; works on any sampled signal.

- :func:`fft_frequency`: the FFT peak with zero padding and parabolic
  interpolation of the log magnitude (a raw three-period FFT has bins 1/T
  apart, about 17 % of the frequency).
- :func:`log_decrement`: ``delta = (1/n) ln(x_0/x_n)`` over the n full
  periods between the first and last positive peak, ``zeta = delta /
  sqrt(4 pi^2 + delta^2)``; frequency from the peak spacing. Exact for
  viscous decay only: friction gives a linear envelope.
- :func:`damped_sine_fit`: least squares ``x = A exp(-zeta w t) cos(w_d t +
  phi) + c``, the better estimator for short records.
- :func:`matrix_pencil`: Hua & Sarkar (1990), poles of the signal
  (:func:`signal_poles`: all of them).
- :func:`per_cycle_decrement` and :func:`hilbert_backbone`: amplitude-
  dependent frequency and damping from a longer record (Feldman 1994).
- :class:`SwingCounter`: the extremes of a decay as it is computed, for the
  release test's window of the motion's own periods and its stop at decay.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import least_squares
from scipy.signal import hilbert


def _uniform(t, x):
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.ndim != 1 or t.shape != x.shape or len(t) < 8:
        raise ValueError("t and x must be 1-D arrays of the same length >= 8")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean() + 1e-12:
        raise ValueError("t must be uniformly sampled and increasing")
    return t, x, float(dt.mean())


def fft_frequency(t, x, pad=16):
    """Dominant frequency [Hz]: FFT with ``pad``-fold zero padding of the
    mean-free, Hann-windowed signal, the peak refined by a parabola through
    the log magnitudes of three bins."""
    t, x, dt = _uniform(t, x)
    y = (x - x.mean()) * np.hanning(len(x))
    n = pad * len(x)
    spectrum = np.abs(np.fft.rfft(y, n))
    k = int(np.argmax(spectrum[1:-1])) + 1
    a, b, c = np.log(spectrum[k - 1:k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return (k + shift) / (n * dt)


def _peaks(x, from_rest=False):
    """Positions and values of the positive local maxima, refined by a
    parabola through three samples; with ``from_rest`` the first sample is a
    peak too (a release from rest starts at an extremum)."""
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])
                       & (x[1:-1] > 0)) + 1
    a, b, c = x[i - 1], x[i], x[i + 1]
    denom = a - 2 * b + c
    shift = np.where(denom != 0, 0.5 * (a - c) / np.where(denom != 0, denom,
                                                           1), 0.0)
    value = b - 0.25 * (a - c) * shift
    where = i + shift
    if from_rest and x[0] > 0 and x[0] > x[1]:
        where = np.concatenate([[0.0], where])
        value = np.concatenate([[x[0]], value])
    return where, value


def log_decrement(t, x, offset=None, from_rest=False):
    """(frequency [Hz], damping ratio) from the positive peaks of ``x`` about
    its equilibrium ``offset`` (default: the mean, which is biased for a
    short decaying record): logarithmic decrement over all full periods.
    ``from_rest``: the record starts at rest (a release), so its first
    sample is the first peak."""
    t, x, dt = _uniform(t, x)
    y = x - (x.mean() if offset is None else offset)
    where, value = _peaks(y, from_rest)
    if len(value) < 2:
        raise ValueError("fewer than two positive peaks: record too short")
    n = len(value) - 1
    delta = math.log(value[0] / value[-1]) / n
    zeta = delta / math.sqrt(4 * math.pi**2 + delta**2)
    period = (where[-1] - where[0]) * dt / n
    damped = 1.0 / period
    return damped / math.sqrt(1 - zeta**2), zeta


def damped_sine_fit(t, x, frequency=None, damping=None):
    """(frequency [Hz], damping ratio, fit dict) of the least-squares damped
    sinusoid; ``frequency``/``damping`` are start values (default: the FFT
    and the log decrement). The frequency is the undamped natural one."""
    t, x, dt = _uniform(t, x)
    f0 = fft_frequency(t, x) if frequency is None else frequency
    if damping is None:
        try:
            damping = max(log_decrement(t, x)[1], 1e-4)
        except ValueError:
            damping = 0.01
    t0 = t - t[0]
    y = x - x.mean()
    w = 2 * math.pi * f0
    # linear start for amplitude and phase at fixed w, zeta
    env = np.exp(-damping * w * t0)
    basis = np.column_stack([env * np.cos(w * t0), env * np.sin(w * t0)])
    (ca, cb), *_ = np.linalg.lstsq(basis, y, rcond=None)
    p0 = [math.hypot(ca, cb), math.atan2(-cb, ca), math.log(w),
          math.atan(damping), x.mean()]

    def model(p):
        amp, phase, logw, atz, offset = p
        wn = math.exp(logw)
        zeta = math.tan(atz)
        wd = wn * math.sqrt(max(1 - zeta**2, 1e-12))
        return amp * np.exp(-zeta * wn * t0) * np.cos(wd * t0 + phase) \
            + offset

    fit = least_squares(lambda p: model(p) - x, p0, method="lm")
    amp, phase, logw, atz, offset = fit.x
    residual = model(fit.x) - x
    quality = {"amplitude": float(amp), "offset": float(offset),
               "rms_relative": float(np.sqrt(np.mean(residual**2))
                                     / (np.ptp(x) + 1e-300))}
    return math.exp(logw) / (2 * math.pi), math.tan(atz), quality


def signal_poles(t, x, order=2, pencil=None):
    """Poles ``s`` [1/s] and amplitudes of the uniformly sampled signal
    ``x(t)`` by the matrix pencil (Hua and Sarkar 1990) of ``order`` (two
    per oscillating mode), the mean removed; sorted by amplitude, largest
    first."""
    t, x, dt = _uniform(t, x)
    y = x - x.mean()
    n = len(y)
    L = pencil or n // 3
    hankel = np.lib.stride_tricks.sliding_window_view(y, L + 1)
    _, _, vh = np.linalg.svd(hankel, full_matrices=False)
    v = vh[:order].T
    z = np.linalg.eigvals(np.linalg.pinv(v[:-1]) @ v[1:])
    s = np.log(z.astype(complex)) / dt
    # amplitudes by least squares on the Vandermonde basis
    basis = np.exp(np.outer(np.arange(n) * dt, s))
    amps = np.abs(np.linalg.lstsq(basis, y.astype(complex), rcond=None)[0])
    ranked = np.argsort(-amps, kind="stable")
    return s[ranked], amps[ranked]


def matrix_pencil(t, x, order=2, pencil=None):
    """Poles s = -zeta w + i w_d of ``x`` by the matrix pencil method;
    returns (frequency [Hz], damping ratio) of the dominant oscillatory
    pole (largest amplitude)."""
    s, _ = signal_poles(t, x, order, pencil)
    oscillatory = s[s.imag > 0]
    if oscillatory.size == 0:
        raise ValueError("no oscillatory pole found")
    pole = oscillatory[0]
    wn = abs(pole)
    return wn / (2 * math.pi), -pole.real / wn


def per_cycle_decrement(t, x):
    """Amplitude-dependent decay: for each pair of consecutive positive
    peaks, (mean amplitude, frequency [Hz], damping ratio)."""
    t, x, dt = _uniform(t, x)
    where, value = _peaks(x - x.mean())
    rows = []
    for i in range(len(value) - 1):
        delta = math.log(value[i] / value[i + 1])
        zeta = delta / math.sqrt(4 * math.pi**2 + delta**2)
        fd = 1.0 / ((where[i + 1] - where[i]) * dt)
        rows.append((0.5 * (value[i] + value[i + 1]),
                     fd / math.sqrt(1 - zeta**2), zeta))
    return np.array(rows).reshape(-1, 3)


def hilbert_backbone(t, x, trim=0.1):
    """Instantaneous amplitude, frequency [Hz] and damping ratio from the
    analytic signal (Feldman's FREEVIB, free decay): ``zeta = -A'/(A w)``;
    ``trim`` of the record at each end is dropped (end effects)."""
    t, x, dt = _uniform(t, x)
    analytic = hilbert(x - x.mean())
    amp = np.abs(analytic)
    phase = np.unwrap(np.angle(analytic))
    w = np.gradient(phase, dt)
    damping = -np.gradient(np.log(amp), dt) / w
    k = int(trim * len(t))
    sl = slice(k, len(t) - k)
    return amp[sl], w[sl] / (2 * math.pi), damping[sl]


def identify(t, x, offset=None, from_rest=False):
    """All estimators on one record: the paper's (FFT frequency, log
    decrement damping), the damped-sine fit and the matrix pencil.

    ``offset`` is the equilibrium of the decay if known (a release test's
    final trim state: 0); otherwise the fit's offset is used for the log
    decrement. ``from_rest``: see :func:`log_decrement`."""
    f_fft = fft_frequency(t, x)
    f_log, z_log = log_decrement(t, x, offset, from_rest)
    f_fit, z_fit, quality = damped_sine_fit(t, x, f_fft, max(z_log, 1e-4))
    if offset is None:
        f_log, z_log = log_decrement(t, x, quality["offset"], from_rest)
    f_mp, z_mp = matrix_pencil(t, x)
    return {"frequency_hz": f_fft, "damping_ratio": z_log,
            "log_decrement_frequency_hz": f_log,
            "fit": {"frequency_hz": f_fit, "damping_ratio": z_fit,
                    **quality},
            "matrix_pencil": {"frequency_hz": f_mp, "damping_ratio": z_mp}}


class SwingCounter:
    """The extremes of a free decay, found sample by sample while it is
    computed (the release test stops on them).

    The record starts at rest at an extremum ``start`` (a release) and
    moves back toward the equilibrium. A new extreme is confirmed when the
    signal has turned back from it by more than ``threshold`` of the half
    swing that led to it (so ripple of higher modes and numerical noise is not
    counted). Differences of consecutive extremes do not depend on the
    equilibrium, which friction shifts.

    Attributes: ``times`` [s] and ``values`` of the confirmed extremes, the
    release first.
    """

    def __init__(self, start, threshold=0.25, time=0.0):
        if start == 0:
            raise ValueError("a release starts away from the equilibrium")
        self.times, self.values = [float(time)], [float(start)]
        self.threshold = float(threshold)
        self.direction = -math.copysign(1.0, start)
        self._candidate = (float(time), float(start))

    def add(self, t, x):
        """Take the sample ``x`` at time ``t`` [s]; returns True when it
        confirmed an extreme."""
        ct, cx = self._candidate
        if self.direction * (x - cx) >= 0:
            self._candidate = (float(t), float(x))
            return False
        swing = abs(cx - self.values[-1])
        if swing > 0 and self.direction * (cx - x) > self.threshold * swing:
            self.times.append(ct)
            self.values.append(cx)
            self.direction = -self.direction
            self._candidate = (float(t), float(x))
            return True
        return False

    @property
    def half_swings(self):
        """Number of confirmed half swings (extremes after the release)."""
        return len(self.times) - 1

    def period(self):
        """Mean period of the swings so far [s] (None before one half
        swing)."""
        n = self.half_swings
        return 2.0 * (self.times[-1] - self.times[0]) / n if n else None

    def amplitudes(self):
        """Half the height of each half swing (its amplitude)."""
        v = np.asarray(self.values)
        return 0.5 * np.abs(np.diff(v))
