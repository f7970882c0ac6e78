"""Eigenvalues of the rotor on its support: in multiblade coordinates
(Coleman, time-invariant) or by Floquet theory (the periodic system), and
the modes named by what moves.

A mode is named in the multiblade coordinates by its largest share of
``|y_j|^2 M_jj`` (motion weighted by the coordinate's mass): the hub
("body x", "body y") or a harmonic of a blade coordinate. Cyclic motion of
order n whirls forward (with the rotor) or backward at the fixed-frame
frequency; ``omega_f`` signed by the whirl, the mode is *regressing* when
``omega_f < n Omega`` (the blade's motion runs against the rotation in its
own frame) and *advancing* otherwise, so the regressing lag mode is at
``|1 - nu| Omega`` for a lag frequency ``nu`` per rev.

Floquet (Peters and Hohenemser 1971; Friedmann 1986): the monodromy matrix
``Phi(T)``, ``T = 2 pi / Omega``, integrated by the classical Runge-Kutta
scheme; the characteristic exponents ``ln(mu) / T`` are known modulo
``i Omega``. The branch is the fixed-frame one: the periodic part of the
mode, transformed to multiblade coordinates over the revolution, is
expanded in harmonics of Omega and its largest harmonic is taken into the
exponent. For an isotropic rotor the periodic part is then constant and
the exponents are the Coleman eigenvalues.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from rotorlag.physics.linear import one_blas_thread
from rotorlag.rotor.system import multiblade_harmonics


@dataclass
class RotorMode:
    """One mode: eigenvalue ``s`` [1/s] (fixed frame, Im >= 0), its name
    and its shape in multiblade coordinates (positions)."""

    eigenvalue: complex
    name: str
    shape: np.ndarray

    @property
    def frequency_hz(self):
        return abs(self.eigenvalue.imag) / (2 * math.pi)

    @property
    def damping_ratio(self):
        return -self.eigenvalue.real / abs(self.eigenvalue)


def _eig(m, d, k):
    size = m.shape[0]
    a = np.block([[np.zeros((size, size)), np.eye(size)],
                  [-np.linalg.solve(m, k), -np.linalg.solve(m, d)]])
    return np.linalg.eig(a)


def coleman_modes(system, named=True):
    """The modes of an isotropic rotor of N >= 3 blades from its
    multiblade system, sorted by frequency (non-oscillating ones last);
    ``named``: False leaves the names empty and the order that of the
    eigensolver (:func:`name_modes` names them later)."""
    m, d, k = system.coleman()
    values, vectors = _eig(m, d, k)
    keep = values.imag >= -1e-12 * np.abs(values).max()
    size = system.size
    modes = [RotorMode(complex(s), "", v[:size])
             for s, v in zip(values[keep], vectors[:, keep].T)]
    return name_modes(system, modes) if named else modes


def name_modes(system, modes):
    """``modes`` of the multiblade ``system`` named and sorted by
    frequency (as :func:`coleman_modes`)."""
    return _named(system, modes, system.multiblade_weight())


def floquet_multipliers(system, steps=256, samples=64):
    """Monodromy over one revolution: (multipliers, eigenvectors, the
    transition matrices at ``samples`` equally spaced times of the
    revolution, those times), by ``steps`` steps of the fourth-order
    Magnus integrator (two Gauss points; its error follows how fast A(t)
    varies, harmonics of Omega, not the system's fastest mode:
    :data:`MAGNUS_STEPS`)."""
    with one_blas_thread():
        return _monodromy(system, steps, samples)


def _monodromy(system, steps, samples):
    period = 2 * math.pi / system.rotor_speed
    steps = samples * math.ceil(steps / samples)
    h = period / steps
    gauss = (0.5 - math.sqrt(3) / 6, 0.5 + math.sqrt(3) / 6)
    phi = np.eye(2 * system.size)
    saved, times = [phi], [0.0]
    for i in range(steps):
        a1, a2 = (system.state_matrix((i + g) * h) for g in gauss)
        omega = h / 2 * (a1 + a2) + math.sqrt(3) / 12 * h**2 * (
            a2 @ a1 - a1 @ a2)
        phi = scipy.linalg.expm(omega) @ phi
        if (i + 1) % (steps // samples) == 0:
            saved.append(phi)
            times.append((i + 1) * h)
    values, vectors = np.linalg.eig(phi)
    return values, vectors, saved[:-1], np.array(times[:-1])


def floquet_modes(system, steps=256, samples=64):
    """The modes of the periodic system by Floquet theory (any rotor of
    N >= 2 blades, alike or not), named and with the fixed-frame branch of
    their exponents (module docstring)."""
    om = system.rotor_speed
    period = 2 * math.pi / om
    multipliers, vectors, transitions, times = floquet_multipliers(
        system, steps, samples)
    size = system.size
    inverse = [np.linalg.inv(system.transformation(om * t)) for t in times]
    modes = []
    scale = np.abs(multipliers).max()
    for mu, v in zip(multipliers, vectors.T):
        if mu.imag < -1e-12 * scale:
            continue  # the conjugate of another
        s0 = np.log(mu) / period
        path = np.array([inv @ (phi @ v)[:size] * np.exp(-s0 * t)
                         for inv, phi, t in zip(inverse, transitions, times)])
        coefficients = np.fft.fft(path, axis=0) / len(times)
        harmonic = np.fft.fftfreq(len(times), 1.0 / len(times))
        best = int(np.argmax(np.sum(np.abs(coefficients)**2, axis=1)))
        s = s0 + 1j * harmonic[best] * om
        shape = coefficients[best]
        if s.imag < 0:
            s, shape = np.conj(s), np.conj(shape)
        modes.append(RotorMode(complex(s), "", shape))
    return _named(system, modes, system.multiblade_weight())


def _named(system, modes, weight):
    harmonics = multiblade_harmonics(system.n_blades)
    n = system.n
    blade = system.blades[0]
    om = system.rotor_speed
    named = []
    for mode in modes:
        y = mode.shape
        share = np.abs(y)**2 * np.abs(weight)
        share = share / max(share.sum(), 1e-300)
        hub = share[-2:]
        if hub.sum() > 0.5:
            name = _body_name(y[-2:], hub)
        else:
            blocks = share[:-2].reshape(len(harmonics), n)
            j, c = np.unravel_index(int(np.argmax(blocks)), blocks.shape)
            label, kind, order = harmonics[j]
            what = blade.names[c]
            if kind == "0":
                name = f"collective {what}"
            elif kind == "d":
                name = f"reactionless {what}"
            else:
                cos_index = [h[0] for h in harmonics].index(f"{order}c")
                yc = y[cos_index * n:(cos_index + 1) * n]
                ys = y[(cos_index + 1) * n:(cos_index + 2) * n]
                forward = np.linalg.norm(yc + 1j * ys) >= np.linalg.norm(
                    yc - 1j * ys)
                whirl = abs(mode.eigenvalue.imag) * (1 if forward else -1)
                sense = "regressing" if whirl < order * om else "advancing"
                name = f"{sense} {what}" + (f" ({order}/rev)" if order > 1
                                             else "")
        named.append(RotorMode(mode.eigenvalue, name, y))
    oscillating = [m for m in named if abs(m.eigenvalue.imag) > 0]
    still = [m for m in named if m.eigenvalue.imag == 0]
    return sorted(oscillating, key=lambda m: m.frequency_hz) + still


def _body_name(h, share):
    """"body x" or "body y" where one direction holds two thirds of the
    hub's motion, else the whirl: "body forward" (with the rotor) or
    "body backward"."""
    if max(share) >= 2 * min(share):
        return "body x" if share[0] >= share[1] else "body y"
    forward = abs(h[0] + 1j * h[1]) >= abs(h[0] - 1j * h[1])
    return "body forward" if forward else "body backward"
