"""Amplitude-dependent ground resonance: each blade's joint replaced by its
equivalent spring and damper (describing functions, :mod:`rotorlag.
analysis.equivalent`) at the joint amplitude of the whirling motion, in the
multiblade analysis of :mod:`rotorlag.rotor.resonance`.

At a rotor speed and a joint amplitude ``a`` (every blade's, the cyclic
whirl moves them alike) the joint torque's first harmonic gives ``k_eq``
and the loss stiffness ``k_loss`` (about the trim angle, the cycle centred
where the spring's mean torque balances the blade's static restoring, as
in the backbone). The blade's own lag motion in the whirl oscillates at
``w_r = |Omega - w_f|`` in its rotating frame, ``w_f`` the fixed-frame
frequency of the least-stable (regressing) mode, so the damper is
``c_eq = k_loss / w_r``: ``w_r`` is iterated with the mode until the
fixed-frame frequency changes by less than 1e-6 of itself (at most
:data:`FREQUENCY_PASSES` passes). The least-stable real
part over speed and amplitude is the stability map; along the amplitude,
where it crosses zero there is a limit cycle, stable where the real part
falls with the amplitude (a larger cycle decays back), unstable where it
rises.

On a configuration without a free joint (Lin, Lin2, a locked joint) the
map does not depend on the amplitude and is the multiblade analysis.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from rotorlag.analysis.backbone import LagSystem
from rotorlag.analysis.lin2 import resolved
from rotorlag.physics.aero import AeroSettings
from rotorlag.physics.linear import one_blas_thread
from rotorlag.rotor.blades import N_MODES, Linearizer, linearized_blade
from rotorlag.rotor.stability import coleman_modes
from rotorlag.rotor.system import RotorSystem

#: The most passes of the whirl's rotating-frame frequency (module
#: docstring).
FREQUENCY_PASSES = 12


@dataclass
class StabilityMap:
    """The least-stable real part [1/s] of the rotor over rotor speed
    (rows) and joint amplitude (columns), with the mode's fixed-frame
    frequency [rad/s] and the blades' equivalent joints."""

    omega: np.ndarray
    joint_amplitude: np.ndarray        # [rad]
    tip_amplitude: np.ndarray          # [m] (the single blade's lag mode)
    max_real_part: np.ndarray          # (n_speeds, n_amplitudes)
    frequency: np.ndarray              # [rad/s], the least-stable mode's
    stiffness: np.ndarray              # k_eq [N m/rad]
    damping: np.ndarray                # c_eq [N m s/rad]
    info: dict = field(default_factory=dict)

    def limit_cycles(self):
        """Where the least-stable real part crosses zero along the
        amplitude at each speed: ``{omega_rad_s, joint_amplitude_deg,
        amplitude_m, stable}`` (edges interpolated linearly; stable where
        the real part falls through zero as the amplitude grows)."""
        out = []
        a, tip = self.joint_amplitude, self.tip_amplitude
        for i, om in enumerate(self.omega):
            r = self.max_real_part[i]
            for j in range(len(a) - 1):
                if (r[j] > 0) != (r[j + 1] > 0):
                    f = r[j] / (r[j] - r[j + 1])
                    out.append({
                        "omega_rad_s": float(om),
                        "joint_amplitude_deg": math.degrees(
                            float(a[j] + f * (a[j + 1] - a[j]))),
                        "amplitude_m": float(tip[j] + f * (tip[j + 1]
                                                           - tip[j])),
                        "stable": bool(r[j] > 0)})
        return out

    def to_dict(self):
        out = {"omega_rad_s": self.omega.tolist(),
               "joint_amplitude_deg": np.degrees(
                   self.joint_amplitude).tolist(),
               "amplitude_m": self.tip_amplitude.tolist(),
               "max_real_part_per_s": self.max_real_part.tolist(),
               "frequency_rad_s": self.frequency.tolist(),
               "stiffness_nm_per_rad": self.stiffness.tolist(),
               "damping_nms_per_rad": self.damping.tolist(),
               "limit_cycles": self.limit_cycles()}
        out.update(self.info)
        return out


class _EquivalentBlade:
    """One trimmed blade model (and its airload-free twin) whose joint can
    be replaced by a spring ``k`` and damper ``c``."""

    def __init__(self, blade, config, collective, aero, n_elements, n_modes):
        self.linearizer = Linearizer(blade, config, collective, aero,
                                     n_elements, n_modes)
        self.config = config

    def at(self, omega):
        """Trim at ``omega``; the tangent blade (the basis of the others),
        the trim angle and the blade's static restoring of the joint."""
        tangent = self.linearizer.at(omega)
        model = self.linearizer.model
        self.tangent = tangent
        if model.root.free_joint:
            self.bias = model.root.angle(model)
            self.lag = LagSystem(model)
        return tangent

    def with_joint(self, stiffness, damping):
        lin = self.linearizer
        roots = [m.root for m in (lin.model, lin.vacuum) if m is not None]
        saved = [r.torque.damper for r in roots]
        try:
            for r in roots:
                r.torque.damper = saved[0] + damping
            with roots[0].linear_joint(stiffness):
                if len(roots) > 1:
                    with roots[1].linear_joint(stiffness):
                        return linearized_blade(lin.model, lin.vacuum,
                                                lin.n_modes, self.tangent)
                return linearized_blade(lin.model, None, lin.n_modes,
                                        self.tangent)
        finally:
            for r, d in zip(roots, saved):
                r.torque.damper = d


def stability_map(blade, config, support, omegas, joint_amplitudes,
                  collective=0.0, aero=True, n_elements=9, n_modes=None,
                  progress=None):
    """The :class:`StabilityMap` of ``config`` on ``blade``'s rotor on
    ``support`` over ``omegas`` [rad/s] and ``joint_amplitudes`` [rad] at
    ``collective`` [rad] (module docstring)."""
    config = resolved(blade, config, n_elements)
    air = AeroSettings() if aero and blade.aero is not None else None
    omegas = np.asarray(omegas, float)
    amplitudes = np.asarray(joint_amplitudes, float)
    n_blades = blade.number_of_blades
    matrices = support.matrices()
    shape = (len(omegas), len(amplitudes))
    real, freq, k_eq, c_eq = (np.zeros(shape) for _ in range(4))
    tip = np.full(len(amplitudes), np.nan)
    passes = []
    free = config.root == "joint"
    eq_blade = _EquivalentBlade(blade, config, collective, air, n_elements,
                                n_modes or N_MODES)

    def modes_of(blade_linear, omega):
        with one_blas_thread():
            return coleman_modes(RotorSystem([blade_linear] * n_blades,
                                             *matrices, omega))

    def least_stable(modes):
        return max(modes, key=lambda m: m.eigenvalue.real)

    def nearest(modes, s):
        return min(modes, key=lambda m: abs(m.eigenvalue - s))

    for i, omega in enumerate(omegas):
        tangent = eq_blade.at(omega)
        modes = modes_of(tangent, omega)
        if not free:
            mode = least_stable(modes)
            real[i], freq[i] = mode.eigenvalue.real, abs(mode.eigenvalue.imag)
            continue
        root = eq_blade.linearizer.model.root
        # the whirl: the tangent's least-stable mode, followed over the
        # amplitudes (the least-stable mode may be another one once the
        # friction damps it)
        whirl = least_stable(modes).eigenvalue
        for j, a in enumerate(amplitudes):
            for passes_done in range(1, FREQUENCY_PASSES + 1):
                w_r = max(abs(omega - abs(whirl.imag)), 1e-3 * omega)
                eq = root.describing(a, w_r, eq_blade.bias,
                                     eq_blade.lag.static_stiffness)
                c = eq.loss_stiffness / w_r
                modes = modes_of(eq_blade.with_joint(eq.k_eq, c), omega)
                previous, whirl = whirl, nearest(modes, whirl).eigenvalue
                if abs(abs(whirl.imag) - abs(previous.imag)) <= 1e-6 * abs(
                        whirl.imag):
                    break
            passes.append(passes_done)
            worst = least_stable(modes)
            real[i, j] = worst.eigenvalue.real
            freq[i, j] = abs(worst.eigenvalue.imag)
            k_eq[i, j], c_eq[i, j] = eq.k_eq, c
            if i == 0:
                tip[j] = _tip_amplitude(eq_blade, a, eq, w_r)
        if progress is not None:
            progress(i + 1, len(omegas))
    return StabilityMap(
        omega=omegas, joint_amplitude=amplitudes, tip_amplitude=tip,
        max_real_part=real, frequency=freq, stiffness=k_eq, damping=c_eq,
        info={"config": config.name, "collective_deg":
              math.degrees(collective), "aero": air is not None,
              "number_of_blades": n_blades, "support": support.to_dict(),
              "frequency_passes_max": max(passes, default=0)})


def _tip_amplitude(eq_blade, a, eq, w_r):
    """The tip lead amplitude [m] of the single blade's lag mode with the
    joint amplitude ``a`` [rad] and its equivalent joint ``eq`` at the
    whirl's rotating-frame frequency ``w_r`` [rad/s]."""
    _, _, ratio = eq_blade.lag.eigen(eq.k_eq, eq.loss_stiffness / w_r,
                                     complex(0.0, w_r))
    return a / ratio
