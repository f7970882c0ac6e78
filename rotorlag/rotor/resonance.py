"""Ground resonance over rotor speed: the rotor's modes on its support at
each speed (Coleman or Floquet, :mod:`rotorlag.rotor.stability`), tracked
from speed to speed by MAC as in the Campbell diagram, the largest real
part of all eigenvalues and the speed ranges where it is positive.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from rotorlag.physics.linear import one_blas_thread
from rotorlag.rotor.stability import coleman_modes, floquet_modes
from rotorlag.rotor.system import RotorSystem

METHODS = ("coleman", "floquet")

#: Real parts smaller than this share of the largest eigenvalue's modulus
#: are round-off (:func:`sweep`).
ROUND_OFF = 1e-9


def _mac(a, b, weight):
    num = np.abs(a.conj() @ (weight * b))**2
    return num / max((a.conj() @ (weight * a)).real
                     * (b.conj() @ (weight * b)).real, 1e-300)


@dataclass
class ResonanceResult:
    """Modes of the rotor on its support over rotor speed.

    omega : (n,) rotor speeds [rad/s]
    names : the tracked modes' names (at the lowest speed)
    eigenvalues : (n_modes, n) complex [1/s], fixed frame, Im >= 0
    max_real_part : (n,) the largest real part of all eigenvalues [1/s]
    """

    omega: np.ndarray
    method: str
    names: list
    eigenvalues: np.ndarray
    max_real_part: np.ndarray
    body_frequencies_hz: tuple = ()
    info: dict = field(default_factory=dict)
    config: object = field(default=None, repr=False)  # as analysed
    least_stable: list = field(default_factory=list)  # its name per speed

    def unstable_ranges(self):
        """Speed intervals [rad/s] where the largest real part is positive,
        the edges interpolated linearly between the speeds."""
        w, r = self.omega, self.max_real_part
        out, start = [], None
        for i in range(len(w)):
            if r[i] > 0 and start is None:
                start = w[0] if i == 0 else _zero(w[i - 1], w[i], r[i - 1],
                                                  r[i])
            if r[i] <= 0 and start is not None:
                out.append([start, _zero(w[i - 1], w[i], r[i - 1], r[i])])
                start = None
        if start is not None:
            out.append([start, w[-1]])
        return out

    def mode(self, name):
        return self.eigenvalues[self.names.index(name)]

    def to_dict(self):
        modes = []
        for name, s in zip(self.names, self.eigenvalues):
            modes.append({
                "name": name,
                "frequency_hz": (np.abs(s.imag) / (2 * math.pi)).tolist(),
                "damping_ratio": (-s.real / np.maximum(np.abs(s), 1e-300))
                .tolist(),
                "real_part_per_s": s.real.tolist()})
        out = {"omega_rad_s": self.omega.tolist(), "method": self.method,
               "modes": modes,
               "max_real_part_per_s": self.max_real_part.tolist(),
               "least_stable_mode": list(self.least_stable),
               "unstable_omega_rad_s": self.unstable_ranges()}
        out.update(self.info)
        return out

    def to_json(self, **kwargs):
        return json.dumps(self.to_dict(), **kwargs)

    def plot(self, path=None):
        """Fixed-frame frequencies and real parts over rotor speed; see
        :func:`rotorlag.plots.plot_resonance`."""
        from rotorlag.plots import plot_resonance
        return plot_resonance(self, path)


def _zero(w0, w1, r0, r1):
    return float(w0 + (w1 - w0) * r0 / (r0 - r1)) if r0 != r1 else float(w0)


def modes_at(system, method="coleman"):
    """Named modes of one :class:`rotorlag.rotor.system.RotorSystem`."""
    if method not in METHODS:
        from rotorlag.errors import InputError
        raise InputError.of("method", method,
                            f"expected one of {', '.join(METHODS)}")
    with one_blas_thread():
        return (coleman_modes if method == "coleman" else
                floquet_modes)(system)


def sweep(systems, omegas, method="coleman", n_modes=None, progress=None):
    """The :class:`ResonanceResult` of ``systems(omega)`` (a function
    giving the rotor system at a speed) over ``omegas``; the lowest
    ``n_modes`` oscillating modes of the first speed are tracked (default
    all that every speed has)."""
    omegas = np.asarray(omegas, dtype=float)
    per_speed, weights, max_real, least = [], None, [], []
    for i, om in enumerate(omegas):
        system = systems(om)
        modes = modes_at(system, method)
        weights = system.multiblade_weight()
        # real parts within round-off of zero (1e-9 of the largest
        # eigenvalue: an undamped rotor's) count as zero, neither stable
        # nor unstable
        scale = max(abs(m.eigenvalue) for m in modes)
        largest = max(m.eigenvalue.real for m in modes)
        max_real.append(0.0 if abs(largest) < ROUND_OFF * scale
                        else largest)
        per_speed.append([m for m in modes if m.eigenvalue.imag > 0])
        least.append(max(modes, key=lambda m: m.eigenvalue.real).name)
        if progress is not None:
            progress(i + 1, len(omegas))
    count = min(len(m) for m in per_speed)
    if n_modes is not None:
        count = min(count, n_modes)
    tracked = per_speed[0][:count]
    names = _unique_names([m.name for m in tracked])
    values = np.zeros((count, len(omegas)), dtype=complex)
    values[:, 0] = [m.eigenvalue for m in tracked]
    for j in range(1, len(omegas)):
        candidates = per_speed[j]
        mac = np.array([[_mac(a.shape, b.shape, weights)
                         for b in candidates] for a in tracked])
        # MAC alone cannot tell the regressing from the advancing mode of
        # the same blade mode (both whirl alike in multiblade coordinates
        # when nu < 1), nor collective from reactionless when degenerate:
        # the eigenvalue's relative change from the last speed counts too
        distance = np.array([[abs(a.eigenvalue - b.eigenvalue)
                              / max(abs(a.eigenvalue), 1e-300)
                              for b in candidates] for a in tracked])
        cost = 1.0 - mac + distance
        rows, cols = linear_sum_assignment(cost)
        order = [None] * count
        for r, c in zip(rows, cols):
            order[r] = candidates[c]
        tracked = order
        values[:, j] = [m.eigenvalue for m in tracked]
    return ResonanceResult(omega=omegas, method=method, names=names,
                           eigenvalues=values,
                           max_real_part=np.array(max_real),
                           least_stable=least)


def _unique_names(names):
    seen, out = {}, []
    for name in names:
        seen[name] = seen.get(name, 0) + 1
        out.append(name if names.count(name) == 1 else
                   f"{name} #{seen[name]}")
    return out


def rotor_resonance(blade, config, support, omegas, collective=0.0,
                    aero=True, dampers_off=(), method="coleman",
                    n_elements=9, n_modes=None, progress=None, dampers=None):
    """Ground resonance of ``blade``'s rotor (its ``number_of_blades``) in
    ``config`` on ``support`` (:class:`rotorlag.inputs.support.Support`)
    over ``omegas`` [rad/s] at ``collective`` [rad]: each blade linearized
    about its hover trim at each speed (``aero``; in vacuo about its
    static equilibrium otherwise) and reduced (:mod:`rotorlag.rotor.
    blades`). ``dampers_off``: the blade numbers (1..N) whose lag damper is
    inoperative, or ``dampers``: each blade's damper [N m s/rad]
    (:func:`rotorlag.rotor.blades.blade_configurations`; blades that differ
    need Floquet). Every blade is projected on the first one's basis. A
    friction configuration is linearized with its sliders stuck, the limit
    of vanishing amplitude (no friction damping). Returns a
    :class:`ResonanceResult`."""
    from rotorlag.analysis.lin2 import resolved
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.rotor.blades import N_MODES, Linearizer, \
        blade_configurations
    n_blades = blade.number_of_blades
    config = resolved(blade, config, n_elements)
    configs = blade_configurations(config, n_blades, dampers_off, dampers)
    air = AeroSettings() if aero and blade.aero is not None else None
    matrices = support.matrices()
    count = n_modes or N_MODES
    # one linearizer per distinct blade (the configurations differ in
    # their damper only)
    linearizers = {}
    for c in configs:
        key = (c.damper, c.rom.damper if c.rom is not None else 0.0)
        if key not in linearizers:
            linearizers[key] = Linearizer(blade, c, collective, air,
                                          n_elements, count)
    keys = [(c.damper, c.rom.damper if c.rom is not None else 0.0)
            for c in configs]
    blade_mass = []

    def system(omega):
        first = linearizers[keys[0]].at(omega)
        at = {keys[0]: first}
        for key, linearizer in linearizers.items():
            if key not in at:
                at[key] = linearizer.at(omega, first)
        blade_mass.append(first.blade_mass)
        return RotorSystem([at[key] for key in keys], matrices[0],
                           matrices[1], matrices[2], omega)

    result = sweep(system, omegas, method, progress=progress)
    result.body_frequencies_hz = support.frequencies_hz(
        n_blades * blade_mass[0])
    result.config = config
    result.info = {"config": config.name, "blade": blade.name,
                   "number_of_blades": n_blades,
                   "collective_deg": math.degrees(collective),
                   "aero": air is not None,
                   "dampers_off": list(dampers_off),
                   "dampers_nms_per_rad": (None if dampers is None
                                           else [float(c) for c in dampers]),
                   "support": support.to_dict(),
                   "body_frequencies_hz": list(result.body_frequencies_hz)}
    return result
