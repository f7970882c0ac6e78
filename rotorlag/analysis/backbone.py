"""The amplitude-dependent lag mode from describing functions of the root
attachment, without time integration (the paper's outlook: "a modified
stiffness and a damper model without the stick-slip property").

About the relaxed hover trim (joint angle ``phi0``, sliders unstressed) the
linearized blade is ``M q'' + D q' + K q = 0`` on independent coordinates.
The joint enters it only through its torque ``M(phi)`` with ``phi = g^T q``:
``K = K0 + k_t g g^T``. :meth:`Root.linear_joint` replaces the torque by
``k phi``, so two linearizations (k = 0 and k = 1) give ``K0`` and the
joint's direction ``G = g g^T`` exactly. At a joint amplitude ``a`` and
frequency ``w`` the describing function of the joint law
(:mod:`rotorlag.physics.describing`: spring about the bias ``phi0``, Iwan
sliders) has the in-phase stiffness ``k_eq`` and the loss stiffness
``c_eq w``; the amplitude-dependent system is

    K' = K0 + k_eq(a) G,   D' = D + (c_eq w)(a) / w  G,

whose lag eigenvalue ``s`` gives the frequency ``|s|/2 pi`` and damping
``-Re s/|s|``. For a tip lead amplitude ``A`` the joint amplitude is
``a = r A`` with ``r = |g^T phi| / |tip lead of phi|`` of the lag mode
``phi`` itself, and the rate-independent damping depends on ``w``: ``a`` and
``w`` are iterated to a fixed point (secant steps on ``a``), continued from
one amplitude to the next. The cycle is centred where the spring's mean
torque balances the static load (a dual-input describing function,
:func:`rotorlag.physics.describing.cycle_centre`), the blade seen from the
joint as its static condensation ``k_c = 1 / (g^T K0^-1 g)``: for the
default Mod at 10 deg and 1000 N this brings the frequency from 10 % to
1-2 % of the release test.

What it leaves out, by construction: higher harmonics (the joint's motion
in a cycle is taken sinusoidal; near the soft region's edges it is not),
the slider state a decay carries from larger cycles, and the decay
within a cycle (a slowly decaying free vibration is assumed). Without a
free joint (Lin, Lin2, locked) the backbone is the ordinary linearization
at every amplitude. docs/backbone.md has the validation against release
tests.
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg

from rotorlag.errors import InputError
from rotorlag.physics.aero import AeroSettings
from rotorlag.physics.linear import LinearSystem
from rotorlag.model.build import build_model
from rotorlag.analysis.modal import fundamental_lag_mode, modal_result
from rotorlag.analysis.defaults import DECAY_PERIODS
from rotorlag.analysis.release import check_collective_deg, release_test
from rotorlag.analysis.trim import hover_trim

#: Relative tolerance of the joint amplitude's fixed point.
TOLERANCE = 1e-7
MAX_ITERATIONS = 60
#: The largest tip lead amplitude accepted [m] (a tenth of the radius is
#: far beyond any small-perturbation linearization about the trim).
MAX_AMPLITUDE_FRACTION = 0.1
#: The largest joint amplitude accepted [rad] (10 deg: the attachment's
#: soft region is under a degree wide).
MAX_JOINT_AMPLITUDE = math.radians(10.0)


@dataclass
class BackboneResult:
    """Frequency and damping of the lag mode over tip lead amplitude."""

    config: str
    collective: float                  # [rad]
    amplitude: np.ndarray              # tip lead amplitude [m]
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    joint_amplitude: np.ndarray | None  # [rad], None without a joint
    sticking: np.ndarray | None        # fraction of the cycle all stick
    stiffness: np.ndarray | None       # k_eq of the joint [N m/rad]
    loss_stiffness: np.ndarray | None  # c_eq w of the joint [N m/rad]
    iterations: np.ndarray
    tangent: dict                      # the ordinary linearization's lag mode
    trim_angle: float | None           # joint angle of the trim [rad]
    rotor_speed: float
    shapes: list = field(default_factory=list, repr=False)
    releases: dict = field(default_factory=dict)  # force -> per_cycle rows
    centre: np.ndarray | None = None   # mean joint angle of the cycle [rad]

    @property
    def frequency_per_rev(self):
        return 2 * math.pi * self.frequency_hz / self.rotor_speed

    def to_dict(self):
        """The JSON schema of ``rotorlag backbone --json``."""
        def listed(values, scale=1.0):
            return None if values is None else [float(v) * scale
                                                for v in values]
        out = {"config": self.config,
               "collective_deg": math.degrees(self.collective),
               "amplitude_m": listed(self.amplitude),
               "frequency_hz": listed(self.frequency_hz),
               "frequency_per_rev": listed(self.frequency_per_rev),
               "damping_ratio": listed(self.damping_ratio),
               "joint_amplitude_deg": listed(self.joint_amplitude,
                                             180 / math.pi),
               "sticking_fraction": listed(self.sticking),
               "joint_stiffness_nm_rad": listed(self.stiffness),
               "joint_loss_stiffness_nm_rad": listed(self.loss_stiffness),
               "iterations": [int(i) for i in self.iterations],
               "tangent": self.tangent,
               "trim_joint_angle_deg": (None if self.trim_angle is None
                                        else math.degrees(self.trim_angle)),
               "cycle_centre_deg": listed(self.centre, 180 / math.pi)}
        if self.releases:
            out["releases"] = {f"{force:g}": rows
                               for force, rows in self.releases.items()}
        return out

    def to_json(self, **kwargs):
        return json.dumps(self.to_dict(), **kwargs)

    def plot(self, path=None):
        from rotorlag.plots import plot_backbone
        return plot_backbone(self, path)


def check_amplitudes(amplitudes, radius, option="amplitudes"):
    """Tip lead amplitudes [m]: positive, finite, at most
    :data:`MAX_AMPLITUDE_FRACTION` of the radius."""
    values = np.atleast_1d(np.asarray(amplitudes, dtype=float))
    limit = MAX_AMPLITUDE_FRACTION * radius
    bad = [a for a in values if not (math.isfinite(a) and 0 < a <= limit)]
    if not len(values) or bad:
        raise InputError.of(option, bad[0] if bad else [], f"expected tip "
                            f"lead amplitudes in (0, {limit:g}] m")
    return values


class LagSystem:
    """The linearized blade about its trim with the joint's stiffness
    split off: ``K0``, ``D`` and the joint direction ``g`` on independent
    coordinates (``K = K0 + k g g^T``).

    With the joint's ``k`` and ``c`` the eigenvalues solve
    ``det(A(s) + (k + s c) g g^T) = 0``, ``A(s) = s^2 M + s D + K0``; by
    the matrix determinant lemma that is the scalar equation
    ``1 + (k + s c) h(s) = 0`` with the joint receptance ``h = g^T A^-1
    g``, and the mode is ``A(s)^-1 g``: Newton steps from the previous
    eigenvalue (two LU solves each) instead of a full eigenproblem.
    """

    def __init__(self, model):
        root = model.root
        with root.linear_joint(0.0):
            base = LinearSystem.from_model(model)
        with root.linear_joint(1.0):
            unit = LinearSystem.from_model(model)
        self.model = model
        self.base = base
        direction = unit.stiffness - base.stiffness       # g g^T
        j = int(np.argmax(np.diag(direction)))
        self.g = direction[:, j] / math.sqrt(direction[j, j])
        # the blade without the joint spring seen statically from the joint
        # (centrifugal and elastic restoring of the joint rotation)
        self.static_stiffness = float(
            1.0 / (self.g @ np.linalg.solve(base.stiffness, self.g)))

    def eigen(self, stiffness, damping, s):
        """The eigenvalue near ``s`` and its mode (full coordinates) of the
        system with the joint's ``stiffness`` [N m/rad] and viscous
        ``damping`` [N m s/rad], and the mode's joint angle per tip lead.
        Newton on the scalar equation; where it strays (a large change of
        the joint's stiffness in one step), the full eigenproblem's
        eigenvalue nearest ``s``."""
        m, d, k0, g = (self.base.mass, self.base.damping,
                       self.base.stiffness, self.g.astype(complex))
        start, found = s, None
        with np.errstate(all="ignore"):
            for _ in range(30):
                lu = scipy.linalg.lu_factor(s * s * m + s * d + k0,
                                            check_finite=False)
                x = scipy.linalg.lu_solve(lu, g, check_finite=False)
                y = scipy.linalg.lu_solve(lu, g, trans=1, check_finite=False)
                joint = stiffness + s * damping
                step = (1 + joint * (g @ x)) / (
                    damping * (g @ x) - joint * (y @ ((2 * s * m + d) @ x)))
                s = s - step
                if not np.isfinite(s) or abs(s - start) > 0.5 * abs(start):
                    break
                if abs(step) <= 1e-10 * abs(s):       # round-off: ~1e-11
                    found = s
                    break
        if found is None:
            system = LinearSystem(m, k0 + stiffness * np.outer(self.g, self.g),
                                  d + damping * np.outer(self.g, self.g),
                                  self.base.null_space)
            values, _ = system.modes()
            found = values[np.argmin(np.abs(values - start))]
        x = scipy.linalg.solve(found * found * m + found * d + k0, g)
        mode = modal_result(self.model, np.array([found]),
                            (self.base.null_space @ x)[:, None])
        return found, mode, abs(self.g @ x) / abs(mode.tip_motion(0)[1])


def backbone(blade, config, collective, amplitudes=None, n_elements=9,
             rotor_speed=None, joint_amplitudes=None):
    """The describing-function backbone of ``config``'s lag mode (module
    docstring, docs/backbone.md).

    Parameters
    ----------
    blade : rotorlag.inputs.blade.Blade
    config : rotorlag.inputs.configurations.Configuration
    collective : float
        Collective pitch at the pitch bearing [rad].
    amplitudes : array_like
        Tip lead amplitudes of the lag motion [m].
    n_elements : int
        Flexible beam elements.
    rotor_speed : float, optional
        Omega [rad/s] (default the blade's).
    joint_amplitudes : array_like, optional
        Joint amplitudes [rad] instead of ``amplitudes`` (a free joint
        only): the tip amplitude follows from the mode.

    Returns
    -------
    BackboneResult
    """
    check_collective_deg(math.degrees(collective))
    if joint_amplitudes is not None:
        if amplitudes is not None:
            raise InputError.of("joint_amplitudes", list(joint_amplitudes),
                                "give amplitudes or joint_amplitudes, not "
                                "both")
        joint_amplitudes = np.asarray(joint_amplitudes, float)
        if joint_amplitudes.ndim != 1 or not len(joint_amplitudes) or not (
                np.all(np.isfinite(joint_amplitudes))
                and np.all(joint_amplitudes > 0)
                and np.all(joint_amplitudes <= MAX_JOINT_AMPLITUDE)):
            raise InputError.of(
                "joint_amplitudes", joint_amplitudes.tolist(),
                f"expected positive joint amplitudes up to "
                f"{math.degrees(MAX_JOINT_AMPLITUDE):g} deg [rad]")
        amplitudes = np.full(len(joint_amplitudes), np.nan)
    else:
        amplitudes = check_amplitudes(amplitudes, blade.radius)
    model = build_model(blade, config, rotor_speed, collective, n_elements,
                        aero=AeroSettings())
    hover_trim(blade, collective, model=model)
    root = model.root
    tangent, lag = fundamental_lag_mode(model)
    tangent_dict = {"frequency_hz": float(tangent.frequency_hz[lag]),
                    "damping_ratio": float(tangent.damping_ratio[lag])}
    n = len(amplitudes)
    if joint_amplitudes is not None and not root.free_joint:
        raise InputError.of("joint_amplitudes", joint_amplitudes.tolist(),
                            f"configuration '{config.name}' has no free "
                            f"lag joint")
    if not root.free_joint:
        shape = tangent.shape("lag1", normalize="lag")
        return BackboneResult(
            config.name, collective, amplitudes,
            np.full(n, tangent_dict["frequency_hz"]),
            np.full(n, tangent_dict["damping_ratio"]), None, None, None, None,
            np.zeros(n, int), tangent_dict, None, model.rotor_speed,
            [shape] * n)
    bias = root.angle(model)
    system = LagSystem(model)
    s = tangent.eigenvalues[lag]
    joint_per_tip = None
    rows, shapes = [], []
    for i, amplitude in enumerate(amplitudes):
        if joint_amplitudes is not None:
            row = _at_joint_amplitude(system, root, bias,
                                      joint_amplitudes[i], s)
            amplitudes[i] = row["tip"]
        else:
            row = _fixed_point(system, root, bias, amplitude, joint_per_tip,
                               s)
            joint_per_tip = row["joint"] / amplitude
        s, mode = row.pop("eigenvalue"), row.pop("mode")
        shapes.append(mode.shape(mode.labels[0], normalize="lag"))
        rows.append(row)

    def column(name):
        return np.array([r[name] for r in rows])
    sticking = column("sticking") if root.has_friction else None
    return BackboneResult(
        config.name, collective, amplitudes,
        column("frequency_hz"),
        column("damping_ratio"), column("joint"), sticking,
        column("k_eq"), column("loss"), column("iterations"), tangent_dict,
        bias, model.rotor_speed, shapes, centre=column("centre"))


def _at_joint_amplitude(system, root, bias, a, s):
    """Lag eigenvalue and tip lead amplitude at the joint amplitude ``a``
    [rad]: the frequency of the describing function iterated to the
    eigenvalue's (from ``s``)."""
    for iteration in range(1, MAX_ITERATIONS + 1):
        eq = root.describing(a, abs(s.imag), bias, system.static_stiffness)
        new, mode, ratio = system.eigen(
            eq.k_eq, eq.loss_stiffness / abs(s.imag), s)
        done = abs(new - s) <= TOLERANCE * abs(s)
        s = new
        if done:
            break
    else:
        raise RuntimeError(f"the lag frequency at the joint amplitude "
                           f"{math.degrees(a):.4g} deg did not converge in "
                           f"{MAX_ITERATIONS} iterations")
    return {"joint": float(a), "tip": a / ratio,
            "frequency_hz": abs(s) / (2 * math.pi),
            "damping_ratio": -s.real / abs(s), "sticking": eq.sticking,
            "k_eq": eq.k_eq, "loss": eq.loss_stiffness, "centre": eq.centre,
            "iterations": iteration, "eigenvalue": s, "mode": mode}


def _fixed_point(system, root, bias, amplitude, joint_per_tip, s):
    """Joint amplitude and lag eigenvalue at the tip lead ``amplitude``:
    the fixed point of ``a = r(a, w) A`` by secant steps on ``a``, from
    the previous amplitude's ratio ``joint_per_tip`` and eigenvalue ``s``
    (the tangent's where None)."""
    def evaluate(a, s):
        eq = root.describing(a, abs(s.imag), bias, system.static_stiffness)
        s, mode, ratio = system.eigen(eq.k_eq, eq.loss_stiffness / abs(s.imag),
                                      s)
        return ratio * amplitude, s, eq, mode

    if joint_per_tip is None:
        k_t = root.describing(1e-9, abs(s.imag), bias).k_eq
        joint_per_tip = system.eigen(k_t, 0.0, s)[2]
    history = []
    a = joint_per_tip * amplitude
    for iteration in range(1, MAX_ITERATIONS + 1):
        image, s, eq, mode = evaluate(a, s)
        history.append((a, image - a))
        if abs(image - a) <= TOLERANCE * a:
            break
        if len(history) >= 2 and history[-1][1] != history[-2][1]:
            (a0, h0), (a1, h1) = history[-2:]
            a = a1 - h1 * (a1 - a0) / (h1 - h0)
            if not a > 0:
                a = image
        else:
            a = image
    else:
        raise RuntimeError(f"the joint amplitude at the tip amplitude "
                           f"{amplitude:g} m did not converge in "
                           f"{MAX_ITERATIONS} iterations (last "
                           f"{math.degrees(a):.4g} deg)")
    return {"joint": image, "frequency_hz": abs(s) / (2 * math.pi),
            "damping_ratio": -s.real / abs(s), "sticking": eq.sticking,
            "k_eq": eq.k_eq, "loss": eq.loss_stiffness, "centre": eq.centre,
            "iterations": iteration, "eigenvalue": s, "mode": mode}


def with_releases(result, blade, config, forces, n_elements=9,
                  decay_periods=DECAY_PERIODS):
    """``result`` with release tests of ``config`` at the same collective,
    recorded until decay: their per-cycle amplitude, frequency and damping
    (:meth:`ReleaseResult.per_cycle`) under ``releases``.

    Parameters
    ----------
    result : BackboneResult
    blade : rotorlag.inputs.blade.Blade
    config : rotorlag.inputs.configurations.Configuration
    forces : sequence of float
        Tip forces of the release tests [N].
    n_elements : int
        Flexible beam elements.
    decay_periods : float
        Cap of the records until decay [periods].

    Returns
    -------
    BackboneResult
    """
    releases = dict(result.releases)
    for force in forces:
        release = release_test(blade, config, result.collective, force,
                               n_elements=n_elements,
                               decay_periods=decay_periods)
        releases[float(force)] = release.per_cycle()
    return dataclasses.replace(result, releases=releases)
