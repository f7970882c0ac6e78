"""Amplitude-dependent ground resonance: each blade's joint replaced by its
equivalent spring and damper (describing functions, :mod:`rotorlag.
analysis.equivalent`) at the joint amplitude of the whirling motion, in the
multiblade analysis of :mod:`rotorlag.rotor.resonance`.

At a rotor speed and a joint amplitude ``a`` (every blade's, the cyclic
whirl moves them alike) the joint torque's first harmonic gives ``k_eq``
and the loss stiffness ``k_loss`` (the cycle centred where the spring's
mean torque balances the blade's static restoring, as in the backbone).
The blade's own lag motion in the whirl oscillates at ``w_r = |Omega -
w_f|`` in its rotating frame, ``w_f`` the fixed-frame frequency of the
whirl, so the damper is ``c_eq = k_loss / w_r``: ``w_r`` is iterated with
the mode until the fixed-frame frequency changes by less than 1e-6 of
itself (at most :data:`FREQUENCY_PASSES` passes). A damper tuned to one
mode's frequency is wrong for the others, so the :data:`WHIRLS` least
stable of the tangent's modes that move the hub (:func:`_whirls`: the
body modes and the regressing lag) are each followed over the amplitudes
with their own damper, and the map takes the least stable of them. The
default rotor's first (stable) limit cycle at 36 rad/s is in the body x
mode (12.76 rad/s), its next (unstable) one in the body y mode (15.49
rad/s), whose damper is 13 % stronger at the same loss stiffness. With a
tip amplitude instead, the joint amplitude at each pass is the one whose
single-blade lag mode (with that equivalent joint, at ``w_r``) has that
tip lead.

The least-stable real part over speed and amplitude is the stability
map. Along the amplitude, where it changes sign between two amplitudes
of the map, there is a limit cycle: its amplitude is the real part's root
(Brent's method on the log of the amplitude, not the linear
interpolation between the two, which misplaced the default rotor's
stable cycle by 41 %), stable where the real part falls with the
amplitude (a larger cycle decays back), unstable where it rises.

On a configuration without a free joint (Lin, Lin2, a locked joint) the
map does not depend on the amplitude and is the multiblade analysis.
"""
from __future__ import annotations

import contextlib
import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize

from rotorlag.analysis.backbone import LagSystem
from rotorlag.analysis.lin2 import resolved
from rotorlag.physics.aero import AeroSettings
from rotorlag.physics.linear import one_blas_thread
from rotorlag.rotor.blades import N_MODES, Linearizer, linearized_blade
from rotorlag.rotor.stability import coleman_modes, name_modes
from rotorlag.rotor.system import RotorSystem, multiblade_harmonics

#: The most passes of the whirl's rotating-frame frequency (module
#: docstring).
FREQUENCY_PASSES = 12
#: Of a limit cycle's log amplitude (Brent's method), and of the joint
#: amplitude of a tip amplitude.
CYCLE_TOLERANCE = 1e-4
#: The whirls followed: the tangent's least-stable modes (module
#: docstring).
WHIRLS = 3


def _listed(values):
    """A list (nested) of floats, None where nan (JSON has no nan)."""
    return np.where(np.isnan(values), None, values).tolist()


@dataclass
class StabilityMap:
    """The least-stable real part [1/s] of the rotor over rotor speed
    (rows) and amplitude (columns: the ``axis``, joint [rad] or tip [m]
    as ``by_tip``), with the mode's fixed-frame frequency [rad/s], the
    blades' equivalent joints, and the limit cycles (:meth:`
    limit_cycles`). The joint and tip amplitudes of each point are those
    of the equivalent joint there (nan on a configuration without a free
    joint)."""

    omega: np.ndarray
    axis: np.ndarray
    by_tip: bool
    joint_amplitude: np.ndarray        # [rad] (n_speeds, n_amplitudes)
    tip_amplitude: np.ndarray          # [m] (the single blade's lag mode)
    max_real_part: np.ndarray          # [1/s]
    frequency: np.ndarray              # [rad/s], the least-stable mode's
    stiffness: np.ndarray              # k_eq [N m/rad]
    damping: np.ndarray                # c_eq [N m s/rad]
    cycles: list = field(default_factory=list)
    info: dict = field(default_factory=dict)

    def limit_cycles(self):
        """The limit cycles (module docstring): ``{omega_rad_s, refined,
        joint_amplitude_deg, amplitude_m, stable, frequency_rad_s, mode,
        stiffness_nm_per_rad, damping_nms_per_rad}``, the amplitude in
        joint and tip terms, the critical mode's fixed-frame frequency and
        name, and the equivalent joint there; ``refined`` False where the
        root could not be bracketed (the grid's crossing, interpolated)."""
        return list(self.cycles)

    def plot(self, path=None, runs=()):
        """The map's figure (:func:`rotorlag.plots.plot_stability_map`),
        with time-domain ``runs`` (:func:`limit_cycle_run`'s dicts)."""
        from rotorlag.plots import plot_stability_map
        return plot_stability_map(self, path, runs)

    def to_dict(self):
        out = {"omega_rad_s": self.omega.tolist(),
               "amplitude_axis": "tip" if self.by_tip else "joint",
               "joint_amplitude_deg": _listed(np.degrees(
                   self.joint_amplitude)),
               "amplitude_m": _listed(self.tip_amplitude),
               "max_real_part_per_s": self.max_real_part.tolist(),
               "frequency_rad_s": self.frequency.tolist(),
               "stiffness_nm_per_rad": _listed(self.stiffness),
               "damping_nms_per_rad": _listed(self.damping),
               "limit_cycles": self.limit_cycles()}
        out.update(self.info)
        return out


class _EquivalentBlade:
    """One trimmed blade model (and its airload-free twin) whose joint can
    be replaced by a spring ``k`` and damper ``c``.

    The joint's torque ``k phi + c phi'`` enters the Jacobians linearly,
    as ``k G G^T`` and ``c G G^T`` (``G`` the joint angle's gradient) in
    the stiffness and damping of the model and of its twin alike (the
    airload parts do not change): the blade is linearized at each speed
    with the joint at 0 and at 1 N m/rad, and every equivalent joint is
    the rank-one update of the first by their difference.

    The reduced basis is the tangent's (sliders stuck) with the blade's
    static deflection under a joint torque with the joint's spring at 0
    (:func:`_joint_mode`): the stuck blade's modes alone cannot rotate the
    blade about a slipping joint, and put the default blade's lag
    frequency at 36 rad/s 3 % high at ``k`` = 95 kN m/rad (the sliders
    slipping at 0.1 deg) and 48 % high at 0 (the full model's 20.70 and
    12.71 rad/s); with the added vector the lag eigenvalue is the full
    model's to 3e-5 from stuck to free (tests/test_amplitude.py)."""

    def __init__(self, blade, config, collective, aero, n_elements, n_modes):
        self.linearizer = Linearizer(blade, config, collective, aero,
                                     n_elements, n_modes)

    def at(self, omega):
        """Trim at ``omega``; the tangent blade (the basis of the others),
        the trim angle and the blade's static restoring of the joint."""
        lin = self.linearizer
        tangent = lin.at(omega)
        model = lin.model
        self.tangent = tangent
        if model.root.free_joint:
            self.bias = model.root.angle(model)
            self.lag = LagSystem(model)
            like = dataclasses.replace(
                tangent, names=tangent.names + ["lag1"],
                basis=np.hstack([tangent.basis,
                                 _joint_mode(self.lag, tangent.basis)]))
            self.tangent = linearized_blade(model, lin.vacuum, lin.n_modes,
                                            like)
            self.free = self._linearized(0.0)
            self.joint = self._linearized(1.0).stiffness - self.free.stiffness
        return self.tangent

    def _linearized(self, stiffness):
        lin = self.linearizer
        with contextlib.ExitStack() as stack:
            for m in (lin.model, lin.vacuum):
                if m is not None:
                    stack.enter_context(m.root.linear_joint(stiffness))
            return linearized_blade(lin.model, lin.vacuum, lin.n_modes,
                                    self.tangent)

    def with_joint(self, stiffness, damping):
        """The blade with the joint's spring ``stiffness`` [N m/rad] and
        the damper ``damping`` [N m s/rad] added to the configuration's
        own (which the linearizations keep)."""
        return dataclasses.replace(
            self.free, stiffness=self.free.stiffness + stiffness * self.joint,
            damping=self.free.damping + damping * self.joint)

    def equivalent(self, a, w_r):
        """The joint's describing function at the joint amplitude ``a``
        [rad] and frequency ``w_r`` [rad/s], about the balanced centre."""
        return self.linearizer.model.root.describing(
            a, w_r, self.bias, self.lag.static_stiffness)

    def joint_amplitude(self, tip, w_r):
        """The joint amplitude [rad] whose single-blade lag mode has the
        tip lead amplitude ``tip`` [m] at ``w_r`` [rad/s]: Brent's root of
        the tip amplitude over the log of the joint amplitude (between
        1e-3 and 1 rad per metre of tip lead)."""
        def log_tip(x):
            a = math.exp(x)
            return math.log(a / self.joint_per_tip(self.equivalent(a, w_r),
                                                  w_r) / tip)
        return math.exp(scipy.optimize.brentq(
            log_tip, math.log(1e-3 * tip), math.log(tip),
            xtol=CYCLE_TOLERANCE))

    def joint_per_tip(self, eq, w_r):
        """The joint angle per tip lead of the single blade's lag mode with
        the equivalent joint ``eq`` at the frequency ``w_r`` [rad/s]."""
        return self.lag.eigen(eq.k_eq, eq.loss_stiffness / w_r,
                              complex(0.0, w_r))[2]


def _joint_mode(lag, basis):
    """The blade's static deflection under a joint torque with the joint's
    spring at 0 (``K0^-1 g``, ``lag`` a :class:`rotorlag.analysis.
    backbone.LagSystem`), made mass-orthogonal to ``basis`` (full
    coordinates) and of unit modal mass, in full coordinates: the
    coordinate that the stuck blade's basis lacks (:class:`
    _EquivalentBlade`)."""
    free = lag.base
    m = 0.5 * (free.mass + free.mass.T)
    shape = np.linalg.solve(free.stiffness, lag.g)[:, None]
    z = free.null_space.T @ basis
    shape = shape - z @ np.linalg.solve(z.T @ m @ z, z.T @ m @ shape)
    return free.null_space @ (shape / math.sqrt((shape.T @ m @ shape).item()))


@dataclass
class _Point:
    """The rotor at one amplitude with one whirl's damper."""

    mode: object                       # the whirl's RotorMode
    system: RotorSystem
    equivalent: object                 # the joint's Equivalent
    damping: float                     # c_eq [N m s/rad]
    joint: float                       # [rad]
    frequency: float                   # w_r [rad/s]
    tip: float = math.nan              # [m]


class _Rotor:
    """The rotor of :func:`stability_map` at one speed after another, its
    whirls followed over the amplitudes (module docstring)."""

    def __init__(self, blade, config, support, collective, aero, n_elements,
                 n_modes, by_tip):
        self.config = resolved(blade, config, n_elements)
        self.air = AeroSettings() if aero and blade.aero is not None else None
        self.n_blades = blade.number_of_blades
        self.matrices = support.matrices()
        self.by_tip = by_tip
        self.passes = 0
        self.blade = _EquivalentBlade(blade, self.config, collective,
                                      self.air, n_elements,
                                      n_modes or N_MODES)

    @property
    def free(self):
        return self.config.root == "joint"

    def system(self, blade_linear):
        return RotorSystem([blade_linear] * self.n_blades, *self.matrices,
                           self.omega)

    def at(self, omega):
        """Trim and linearize at ``omega``: the tangent's least-stable
        mode, and its whirls (the eigenvalues to follow)."""
        self.omega = omega
        system = self.system(self.blade.at(omega))
        modes = coleman_modes(system)
        whirls = sorted(_whirls(modes, system),
                        key=lambda m: -m.eigenvalue.real)[:WHIRLS]
        return (max(modes, key=lambda m: m.eigenvalue.real),
                [m.eigenvalue for m in whirls])

    def follow(self, amplitude, whirl):
        """One whirl at ``amplitude`` (of the axis), its rotating-frame
        frequency iterated from the eigenvalue ``whirl``: a
        :class:`_Point`."""
        omega, eq_blade = self.omega, self.blade
        for n_pass in range(1, FREQUENCY_PASSES + 1):
            w_r = max(abs(omega - abs(whirl.imag)), 1e-3 * omega)
            a = (eq_blade.joint_amplitude(amplitude, w_r) if self.by_tip
                 else amplitude)
            eq = eq_blade.equivalent(a, w_r)
            c = eq.loss_stiffness / w_r
            system = self.system(eq_blade.with_joint(eq.k_eq, c))
            previous = whirl
            mode = min(coleman_modes(system, named=False),
                       key=lambda m: abs(m.eigenvalue - previous))
            whirl = mode.eigenvalue
            if abs(abs(whirl.imag) - abs(previous.imag)) <= 1e-6 * abs(
                    whirl.imag):
                break
        self.passes = max(self.passes, n_pass)
        return _Point(mode, system, eq, float(c), float(a), w_r,
                      float(amplitude) if self.by_tip else math.nan)

    def evaluate(self, amplitude, whirls):
        """Every whirl followed at ``amplitude``: the least stable of them
        (a :class:`_Point`, its mode named, its tip amplitude) and the
        whirls' new eigenvalues."""
        points = [self.follow(amplitude, w) for w in whirls]
        worst = max(points, key=lambda p: p.mode.eigenvalue.real)
        named = name_modes(worst.system, [worst.mode])[0]
        tip = (worst.tip if self.by_tip else worst.joint
               / self.blade.joint_per_tip(worst.equivalent, worst.frequency))
        return (dataclasses.replace(worst, mode=named, tip=float(tip)),
                [p.mode.eigenvalue for p in points])

    def limit_cycle(self, low, high, whirls, grid):
        """The limit cycle between the axis amplitudes ``low`` and
        ``high`` where the least-stable real part changes sign: Brent's
        root of the real part over the log of the amplitude (to
        :data:`CYCLE_TOLERANCE` of it), every evaluation from the whirls
        ``whirls`` at ``low``; ``grid``: the map's real parts at the two
        (where the whirls followed from ``low`` do not change sign between
        them, the grid's crossing interpolated, ``refined`` False)."""
        found = {}

        def real_part(x):
            found[x] = self.evaluate(math.exp(x), whirls)[0]
            return found[x].mode.eigenvalue.real

        ends = real_part(math.log(low)), real_part(math.log(high))
        refined = (ends[0] > 0) != (ends[1] > 0)
        if refined:
            x = scipy.optimize.brentq(real_part, math.log(low),
                                      math.log(high), xtol=CYCLE_TOLERANCE)
        else:
            # followed from ``low``'s whirls the crossing is not between
            # the two (the grid's ``high`` followed another branch): the
            # grid's crossing, interpolated
            x = math.log(low) + grid[0] / (grid[0] - grid[1]) * (
                math.log(high) - math.log(low))
        p = found[x] if x in found else self.evaluate(math.exp(x),
                                                      whirls)[0]
        return {"omega_rad_s": float(self.omega), "refined": refined,
                "joint_amplitude_deg": math.degrees(p.joint),
                "amplitude_m": p.tip, "stable": bool(grid[0] > 0),
                "frequency_rad_s": abs(p.mode.eigenvalue.imag),
                "mode": p.mode.name,
                "stiffness_nm_per_rad": p.equivalent.k_eq,
                "damping_nms_per_rad": p.damping}


def stability_map(blade, config, support, omegas, joint_amplitudes=None,
                  collective=0.0, aero=True, n_elements=9, n_modes=None,
                  progress=None, tip_amplitudes=None):
    """The :class:`StabilityMap` of ``config`` on ``blade``'s rotor on
    ``support`` over ``omegas`` [rad/s] and ``joint_amplitudes`` [rad] (or
    ``tip_amplitudes`` [m], the single blade's lag mode's tip lead) at
    ``collective`` [rad] (module docstring)."""
    if (joint_amplitudes is None) == (tip_amplitudes is None):
        raise ValueError("give joint_amplitudes or tip_amplitudes")
    by_tip = tip_amplitudes is not None
    axis = np.asarray(tip_amplitudes if by_tip else joint_amplitudes, float)
    omegas = np.asarray(omegas, float)
    with one_blas_thread():
        return _map(_Rotor(blade, config, support, collective, aero,
                           n_elements, n_modes, by_tip), omegas, axis,
                    collective, support, progress)


def _map(rotor, omegas, axis, collective, support, progress):
    by_tip = rotor.by_tip
    shape = (len(omegas), len(axis))
    real, freq, k_eq, c_eq, joint, tip = (np.full(shape, np.nan)
                                          for _ in range(6))
    cycles = []
    for i, omega in enumerate(omegas):
        worst, whirls = rotor.at(omega)
        if not rotor.free:
            real[i] = worst.eigenvalue.real
            freq[i] = abs(worst.eigenvalue.imag)
            continue
        starts = []
        for j, amplitude in enumerate(axis):
            starts.append(whirls)
            p, whirls = rotor.evaluate(amplitude, whirls)
            real[i, j] = p.mode.eigenvalue.real
            freq[i, j] = abs(p.mode.eigenvalue.imag)
            k_eq[i, j], c_eq[i, j] = p.equivalent.k_eq, p.damping
            joint[i, j], tip[i, j] = p.joint, p.tip
        for j in range(len(axis) - 1):
            if (real[i, j] > 0) != (real[i, j + 1] > 0):
                cycles.append(rotor.limit_cycle(
                    axis[j], axis[j + 1], starts[j], real[i, j:j + 2]))
        if progress is not None:
            progress(i + 1, len(omegas))
    if not rotor.free:
        (tip if by_tip else joint)[:] = axis
    return StabilityMap(
        omega=omegas, axis=axis, by_tip=by_tip, joint_amplitude=joint,
        tip_amplitude=tip, max_real_part=real, frequency=freq,
        stiffness=k_eq, damping=c_eq, cycles=cycles,
        info={"config": rotor.config.name, "collective_deg":
              math.degrees(collective), "aero": rotor.air is not None,
              "number_of_blades": rotor.n_blades,
              "support": support.to_dict(),
              "frequency_passes_max": rotor.passes})


def _whirl_at(rotor, omega, amplitude):
    """The whirls followed from the tangent's over amplitudes rising by
    factors of 2 (from 1e-5 rad or 1e-4 m, where the sliders stick) to
    ``amplitude``, as in the map."""
    _, whirls = rotor.at(omega)
    if not rotor.free:
        raise ValueError(f"configuration '{rotor.config.name}' has no free "
                         f"joint")
    low = 1e-4 if rotor.by_tip else 1e-5
    steps = max(1, math.ceil(math.log2(max(amplitude / low, 2.0))))
    for a in np.geomspace(min(low, amplitude / 2), amplitude, steps + 1):
        point, whirls = rotor.evaluate(a, whirls)
    return point


def _whirls(modes, system):
    """The modes that move the hub: more than half of their mass-weighted
    motion in the cyclic multiblade coordinates and the hub (not the
    collective and reactionless ones, which the hub does not feel and
    whose stability is the single blade's)."""
    kinds = [kind for _, kind, _ in multiblade_harmonics(system.n_blades)]
    weight, n = system.multiblade_weight(), system.n
    out = []
    for m in modes:
        x = weight * np.abs(m.shape)**2
        cyclic = sum(x[j * n:(j + 1) * n].sum() for j, kind in
                     enumerate(kinds) if kind in "cs") + x[-2:].sum()
        if cyclic > 0.5 * x.sum():
            out.append(m)
    return out


@dataclass
class WhirlRun:
    """The full nonlinear rotor started in the map's whirl and integrated
    (:func:`whirl_run`)."""

    point: _Point                      # the map's whirl it started in
    frequency: float                   # w_r = |Omega - w_f| [rad/s]
    start: float                       # the joint amplitude [rad]
    result: object                     # its TimeDomainResult
    models: list                       # the blades' models
    records: list                      # their roots' records from t = 0
    blade: _EquivalentBlade            # the map's blade (its joint's DF)

    def tip(self, joint):
        """The tip lead amplitude [m] of the joint amplitude ``joint``
        [rad]: the single blade's lag mode with the equivalent joint of
        that amplitude at ``w_r``."""
        eq = self.blade.equivalent(joint, self.frequency)
        return joint / self.blade.joint_per_tip(eq, self.frequency)


def whirl_run(blade, config, support, omega, amplitude, seconds,
              collective=0.0, start=None, aero=True, n_elements=9,
              steps_per_revolution=35, by_tip=False):
    """The full nonlinear rotor (:class:`rotorlag.rotor.time_domain.
    RotorTimeDomain`, every blade with its root model) started in the
    map's whirl at ``omega`` [rad/s] and ``amplitude`` (joint [rad], or
    tip [m] with ``by_tip``; its shape; its size ``start``, in the same
    terms, default the same), integrated for ``seconds``: a
    :class:`WhirlRun`."""
    from rotorlag.rotor.time_domain import RotorTimeDomain
    rotor = _Rotor(blade, config, support, collective, aero, n_elements,
                   None, by_tip)
    with one_blas_thread():
        point = _whirl_at(rotor, omega, amplitude)
    w_r = abs(omega - abs(point.mode.eigenvalue.imag))
    start = amplitude if start is None else start
    start = rotor.blade.joint_amplitude(start, w_r) if by_tip else start
    time_domain = RotorTimeDomain(blade, rotor.config, support, omega,
                                  collective, n_elements, rotor.air)
    first = [m.root.history_length() for m in time_domain.models]
    time_domain.set_whirl(point.system, point.mode, start)
    res = time_domain.simulate(seconds,
                               steps_per_revolution=steps_per_revolution,
                               initial_accelerations=False)
    return WhirlRun(point, w_r, start, res, time_domain.models,
                    [m.root.records(k)
                     for m, k in zip(time_domain.models, first)],
                    rotor.blade)


def limit_cycle_run(blade, config, support, omega, amplitude, seconds,
                    collective=0.0, start=None, aero=True, n_elements=9,
                    steps_per_revolution=35, windows=6, by_tip=False):
    """Where the joint amplitude of the :func:`whirl_run` (the same
    arguments) goes.

    Every blade's joint angle is fitted by a sinusoid (:func:`rotorlag.
    rotor.time_domain.sinusoid`) in ``windows`` equal windows of the
    record, from the whirl's rotating-frame frequency ``w_r = |Omega -
    w_f|``; the hub's larger in-plane motion likewise from ``w_f``.
    Returns a dict: ``time_s`` (window centres), ``joint_amplitude_deg``
    (the blades' mean per window) and ``amplitude_m`` (its tip lead,
    :meth:`WhirlRun.tip`), ``joint_frequency_rad_s`` and
    ``hub_frequency_rad_s`` (last window), ``start_joint_amplitude_deg``,
    ``start_amplitude_m``, the predicted ``whirl`` (``frequency_rad_s``,
    ``mode``, ``max_real_part_per_s``) and ``wall_time_s``."""
    from rotorlag.rotor.time_domain import sinusoid
    run = whirl_run(blade, config, support, omega, amplitude, seconds,
                    collective, start, aero, n_elements,
                    steps_per_revolution, by_tip)
    mode, w_r, res = run.point.mode, run.frequency, run.result
    w_f = abs(mode.eigenvalue.imag)
    edges = np.linspace(0.0, seconds, windows + 1)
    joint, joint_frequency = [], None
    for lo, hi in zip(edges[:-1], edges[1:]):
        fits = []
        for r in run.records:
            keep = (r["time"] >= lo) & (r["time"] <= hi)
            fits.append(sinusoid(r["time"][keep], r["angle"][keep], w_r))
        joint.append(float(np.mean([f[0] for f in fits])))
        joint_frequency = float(np.mean([f[1] for f in fits]))
    keep = res.time >= edges[-2]
    hub = res.hub[keep]
    axis = int(np.argmax(np.ptp(hub, axis=0)))
    _, hub_frequency = sinusoid(res.time[keep], hub[:, axis], w_f)
    return {"omega_rad_s": float(omega),
            "start_joint_amplitude_deg": math.degrees(run.start),
            "start_amplitude_m": run.tip(run.start),
            "time_s": (0.5 * (edges[:-1] + edges[1:])).tolist(),
            "joint_amplitude_deg": [math.degrees(a) for a in joint],
            "amplitude_m": [run.tip(a) for a in joint],
            "joint_frequency_rad_s": joint_frequency,
            "hub_frequency_rad_s": hub_frequency,
            "whirl": {"frequency_rad_s": w_f, "mode": mode.name,
                      "max_real_part_per_s": mode.eigenvalue.real},
            "wall_time_s": res.wall_time}
