"""Laws of the root attachment model: the backlash-like nonlinear spring and
the Iwan friction model (pure numpy).

Nonlinear spring (paper Fig. 10, 12)
------------------------------------
A joint torque ``M(phi)`` that is soft (``k_soft``) about the centre of
its soft region ``phi_c`` and stiff (``k_stiff``) beyond the transition
angle ``phi_t`` from it on either side. The stiffness ``dM/dphi`` blends
linearly from ``k_soft`` to ``k_stiff`` over ``phi_t -+ width/2``, so M is
C1 (continuous stiffness):

    k(phi) = k_soft + (k_stiff - k_soft) * ramp((|u| - phi_t)/width + 1/2)

with ``u = phi - phi_c`` and ``ramp`` clipped to [0, 1]; M is its integral
from 0 (``M(0) = 0``). With ``phi_c = 0`` (the default) M is odd; a centre
off zero is a loop whose gap is not centred on the blade's unloaded
position (the soft region ``[phi_c - phi_t, phi_c + phi_t]``).

Iwan model (Iwan 1966; Segalman 2005)
-------------------------------------
N Jenkins elements in parallel, element i a spring ``k_i`` in series with a
Coulomb slider of slip torque ``T_i``. Its state is the slider angles
``z_i``; the torque of element i at joint angle phi is
``k_i (phi - z_i)`` while ``|k_i (phi - z_i)| <= T_i`` (stick), else the
slider moves so that the torque is ``+-T_i`` (slip). The update is a return
mapping, exact and rate-independent, with no regularization: for a trial
``tau = k (phi - z)``, ``z_new = phi - clip(tau, -T, T) / k``. The work
dissipated by slider i over a step is ``T_i |z_new - z|``.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from rotorlag.errors import FrictionParameterError


#: Trim states of a root with friction: ``relaxed`` solves the trim with
#: the friction switched off and leaves the sliders unstressed at the trim
#: angle (the state after vibration has settled: the frictionless trim, as
#: the paper's Table 1 and Fig. 16 b); ``virgin`` loads the sliders along
#: the trim iterations from zero (they hold the joint short of the
#: frictionless angle, pre-stressed).
TRIM_STATES = ("relaxed", "virgin")


@dataclass(frozen=True)
class NonlinearSpring:
    """Backlash-like C1 spring [N m/rad, rad]; see the module docstring."""

    k_soft: float
    k_stiff: float
    transition: float
    width: float = 0.0
    center: float = 0.0

    def __post_init__(self):
        for name in ("k_soft", "k_stiff"):
            if not getattr(self, name) > 0:
                raise FrictionParameterError(
                    f"spring field '{name}' = {getattr(self, name)} must be "
                    f"positive [N m/rad]")
        if not self.transition > 0:
            raise FrictionParameterError(
                f"spring field 'transition' = {self.transition} must be "
                f"positive [rad]")
        if not 0 <= self.width < 2 * self.transition:
            raise FrictionParameterError(
                f"spring field 'width' = {self.width} must lie in "
                f"[0, 2 transition) = [0, {2 * self.transition}) [rad]")
        if not abs(self.center) < self.transition - 0.5 * self.width:
            raise FrictionParameterError(
                f"spring field 'center' = {self.center} must lie inside the "
                f"soft regime, |center| < transition - width / 2 = "
                f"{self.transition - 0.5 * self.width} [rad]")

    def stiffness(self, angle):
        """Tangent stiffness dM/dphi [N m/rad]."""
        a = np.abs(np.asarray(angle, dtype=float) - self.center)
        if self.width == 0:
            ramp = (a > self.transition).astype(float)
        else:
            ramp = np.clip((a - self.transition) / self.width + 0.5, 0, 1)
        return self.k_soft + (self.k_stiff - self.k_soft) * ramp

    def torque(self, angle):
        """Restoring torque M(phi) [N m] (zero at phi = 0; odd for a
        centred soft region)."""
        u = np.asarray(angle, dtype=float) - self.center
        return self._centred(u) + self._offset

    def _centred(self, phi):
        """The odd law about the centre, at ``phi`` from it [N m]."""
        a = np.abs(phi)
        dk = self.k_stiff - self.k_soft
        lo = self.transition - 0.5 * self.width
        hi = self.transition + 0.5 * self.width
        if self.width == 0:
            extra = dk * np.maximum(a - self.transition, 0.0)
        else:
            inside = np.clip(a, lo, hi) - lo
            extra = dk * (inside**2 / (2 * self.width)
                          + np.maximum(a - hi, 0.0))
        return np.sign(phi) * (self.k_soft * a + extra)

    def torque_of(self, phi):
        """:meth:`torque` of one angle as a Python float (the joint's user
        function calls it every Newton iteration; numpy's overhead on
        scalars was most of its cost)."""
        return self._centred_of(phi - self.center) + self._offset

    @functools.cached_property
    def _offset(self):
        """The centred law at the centre, ``-M_c(-center)`` [N m]: what makes
        ``M(0) = 0`` (once per spring, not per Newton iteration)."""
        return self._centred_of(self.center)

    def _centred_of(self, phi):
        a = abs(phi)
        dk = self.k_stiff - self.k_soft
        if self.width == 0:
            extra = dk * max(a - self.transition, 0.0)
        else:
            lo = self.transition - 0.5 * self.width
            inside = min(max(a, lo), lo + self.width) - lo
            extra = dk * (inside * inside / (2 * self.width)
                          + max(a - lo - self.width, 0.0))
        return math.copysign(self.k_soft * a + extra, phi)

    def energy(self, angle):
        """Potential ``int_0^phi M dphi`` [J] (even in phi for a centred
        soft region)."""
        phi = np.asarray(angle, dtype=float)
        c = self.center
        return (self._centred_energy(phi - c) - self._centred_energy(-c)
                + self._offset * phi)

    def _centred_energy(self, u):
        a = np.abs(u)
        dk = self.k_stiff - self.k_soft
        w = self.width
        beyond = np.maximum(a - self.transition - 0.5 * w, 0.0)
        extra = 0.5 * beyond**2
        if w > 0:
            inside = np.clip(a - self.transition + 0.5 * w, 0.0, w)
            extra = extra + inside**3 / (6 * w) + 0.5 * w * beyond
        return 0.5 * self.k_soft * a**2 + dk * extra

    def linear_soft(self):
        """The linear spring of the soft regime (ModLinStiff)."""
        return LinearSpring(self.k_soft)

    @property
    def soft_region(self):
        """The bounds of the soft region (lower, upper) [rad]: the centre
        -+ the transition angle (the middle of the stiffness blend; the
        dashed lines of the paper's Figs. 17-18)."""
        return (self.center - self.transition, self.center + self.transition)

    def regime(self, angle):
        """'soft', 'transition' or 'stiff' at ``angle`` [rad]."""
        a = abs(angle - self.center)
        if a <= self.transition - self.width / 2:
            return "soft"
        if a >= self.transition + self.width / 2:
            return "stiff"
        return "transition"


@dataclass(frozen=True)
class LinearSpring:
    """Linear joint spring [N m/rad]."""

    k: float

    def __post_init__(self):
        if not self.k > 0:
            raise FrictionParameterError(
                f"spring field 'k' = {self.k} must be positive [N m/rad]")

    def stiffness(self, angle):
        return np.full_like(np.asarray(angle, dtype=float), self.k)

    def torque(self, angle):
        return self.k * np.asarray(angle, dtype=float)

    def torque_of(self, phi):
        return self.k * phi

    def energy(self, angle):
        return 0.5 * self.k * np.asarray(angle, dtype=float)**2

    #: A linear spring has no soft region.
    soft_region = None

    def regime(self, angle):
        return "linear"


@dataclass(frozen=True)
class Iwan:
    """Parallel Jenkins elements: spring stiffnesses ``k`` [N m/rad] and
    slip torques ``slip`` [N m] (arrays of length N >= 1)."""

    k: tuple
    slip: tuple

    def __post_init__(self):
        k = np.atleast_1d(np.asarray(self.k, dtype=float))
        slip = np.atleast_1d(np.asarray(self.slip, dtype=float))
        object.__setattr__(self, "k", tuple(k))
        object.__setattr__(self, "slip", tuple(slip))
        if k.size == 0:
            raise FrictionParameterError(
                "Iwan model needs at least one slider (N = 0 given); use no "
                "friction model instead")
        if k.shape != slip.shape:
            raise FrictionParameterError(
                f"Iwan fields 'k' ({k.size}) and 'slip' ({slip.size}) must "
                f"have one entry per slider")
        for i, (ki, ti) in enumerate(zip(k, slip)):
            if not ki > 0:
                raise FrictionParameterError(
                    f"Iwan field 'k[{i}]' = {ki} must be positive [N m/rad]")
            if not ti >= 0:
                raise FrictionParameterError(
                    f"Iwan field 'slip[{i}]' = {ti} must not be negative "
                    f"[N m]")

    @property
    def n(self):
        return len(self.k)

    def step(self, angle, sliders, slip=None):
        """Return mapping at joint angle ``angle`` [rad] from the committed
        slider angles ``sliders`` (N,) [rad].

        Returns (torque [N m], new slider angles, element torques, sticking
        flags, dissipated work of each slider [J]). ``slip`` overrides the
        slip torques (e.g. proportional to the centrifugal force).
        """
        k = np.asarray(self.k)
        limit = np.asarray(self.slip if slip is None else slip)
        sliders = np.asarray(sliders, dtype=float)
        trial = k * (angle - sliders)
        element = np.clip(trial, -limit, limit)
        stick = np.abs(trial) <= limit
        new = np.where(stick, sliders, angle - element / k)
        work = limit * np.abs(new - sliders)
        return element.sum(), new, element, stick, work

    def step_of(self, angle, sliders, slip):
        """:meth:`step` for one angle [rad] in Python floats, from the
        committed ``sliders`` and ``slip`` torques (sequences): (new slider
        angles, sticking flags, work of each slider [J]) as lists. The
        post-step commit calls it every step; numpy's overhead on a few
        sliders was most of its cost (29 us against 4 us)."""
        new, stick, work = [], [], []
        for k, z, limit in zip(self.k, sliders, slip):
            trial = k * (angle - z)
            sticks = abs(trial) <= limit
            moved = z if sticks else angle - min(max(trial, -limit),
                                                  limit) / k
            new.append(moved)
            stick.append(sticks)
            work.append(limit * abs(moved - z))
        return new, stick, work

    def torque_of(self, angle, sliders, slip):
        """The torque of :meth:`step` alone, as a Python float, for one
        angle [rad], the committed ``sliders`` and ``slip`` torques."""
        total = 0.0
        for k, z, limit in zip(self.k, sliders, slip):
            total += min(max(k * (angle - z), -limit), limit)
        return total

    def tangent(self, angle, sliders, slip=None):
        """Tangent stiffness dM/dphi at fixed committed sliders: the sum of
        the sticking springs [N m/rad]."""
        k = np.asarray(self.k)
        limit = np.asarray(self.slip if slip is None else slip)
        trial = k * (angle - np.asarray(sliders, dtype=float))
        return float(np.sum(np.where(np.abs(trial) <= limit, k, 0.0)))

    def backbone(self, angle):
        """Virgin (initial loading) torque from zero state [N m]."""
        a = np.abs(np.asarray(angle, dtype=float))[..., None]
        k = np.asarray(self.k)
        limit = np.asarray(self.slip)
        return np.sign(angle) * np.minimum(k * a, limit).sum(-1)

    def energy_per_cycle(self, amplitude):
        """Energy dissipated in a symmetric cycle of amplitude A [J]:
        sum of 4 T_i (A - T_i/k_i) over the sliders that slip."""
        k = np.asarray(self.k)
        limit = np.asarray(self.slip)
        return float(np.sum(np.maximum(0.0, 4 * limit * (amplitude
                                                          - limit / k))))


@dataclass(frozen=True)
class Attachment:
    """Parameters of the root attachment model.

    Attributes
    ----------
    spring : NonlinearSpring, LinearSpring or None
        Joint spring (None: no spring).
    friction : Iwan or None
        Jenkins elements; their ``slip`` are the slip torques [N m] when
        ``friction_coefficients`` is None.
    friction_coefficients : tuple or None
        mu_i: slip torques ``mu_i N lever`` from the centrifugal force N.
    lever : float
        Lever arm of the friction forces about the pivot [m].
    locked : bool
        Joint locked (the sticking limit, paper Fig. 16 b).
    damper : float
        Linear viscous lag damper at the joint [N m s/rad] (the classical
        rotor's; 0 without). A free joint with neither spring, friction
        nor damper is an articulated lag hinge held by the centrifugal
        force alone.
    """

    spring: object = None
    friction: Iwan | None = None
    friction_coefficients: tuple | None = None
    lever: float = 0.0
    locked: bool = False
    damper: float = 0.0

    def __post_init__(self):
        mu = self.friction_coefficients
        if mu is not None:
            if self.friction is None:
                raise FrictionParameterError(
                    "friction coefficients given without an Iwan model")
            mu = tuple(float(v) for v in np.atleast_1d(mu))
            object.__setattr__(self, "friction_coefficients", mu)
            if len(mu) != self.friction.n:
                raise FrictionParameterError(
                    f"friction_coefficients has {len(mu)} entries for "
                    f"{self.friction.n} sliders")
            for i, v in enumerate(mu):
                if v < 0:
                    raise FrictionParameterError(
                        f"friction_coefficients[{i}] = {v} must not be "
                        f"negative")
            if not self.lever > 0:
                raise FrictionParameterError(
                    f"lever = {self.lever} must be positive [m] with "
                    f"friction coefficients")
        if not self.damper >= 0:
            raise FrictionParameterError(
                f"damper = {self.damper} must be zero or positive "
                f"[N m s/rad]")

    def spring_soft_region(self):
        """The spring's soft-region bounds (lower, upper) [rad] (None:
        linear or none)."""
        return None if self.spring is None else self.spring.soft_region

    def spring_regime(self, angle):
        """The spring's regime at ``angle`` [rad] (None without one)."""
        return None if self.spring is None else self.spring.regime(angle)

    def slip_torques(self, axial_force):
        """Slip torques [N m] at the root axial force ``axial_force`` [N]."""
        if self.friction is None:
            return np.zeros(0)
        if self.friction_coefficients is None:
            return np.asarray(self.friction.slip, float)
        return np.asarray(self.friction_coefficients) * axial_force \
            * self.lever
