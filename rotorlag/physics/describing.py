"""Describing functions of the root attachment laws (pure numpy): the first
harmonic of the joint torque over one cycle of joint rotation
``phi(t) = phi0 + A sin(w t)`` about a bias ``phi0`` (the trim angle).

For a torque law ``M(phi)`` (with memory for the sliders) the first harmonic
of its steady cycle is ``M0 + A (k_eq sin(w t) + c_eq w cos(w t))``:

- ``k_eq = 1/(pi A) int_0^{2 pi} M sin(theta) dtheta`` (in phase),
- ``c_eq w = 1/(pi A) int_0^{2 pi} M cos(theta) dtheta`` (quadrature),
  so that the energy dissipated per cycle is ``D = pi c_eq w A^2``.

Nonlinear spring (memoryless, odd about zero, not about ``phi0``):
``c_eq = 0`` and ``k_eq`` by a numerical Fourier integral (Gauss-Legendre
on each smooth piece would be exact; the trapezoid on a uniform grid of
the periodic integrand converges spectrally where ``M`` is smooth and as
``h^2`` across the ramp's kinks, which is ample).

Jenkins element (spring ``k`` in series with a slider of slip torque ``T``,
``u_s = T/k``; docs/references.md section 4): for ``A > u_s``,
``cos(beta) = 1 - 2 u_s / A``, ``k_eq = (k/pi)(beta - sin(2 beta)/2)``,
``c_eq = k sin^2(beta) / (pi w)``; for ``A <= u_s`` it sticks: ``k_eq = k``,
``c_eq = 0``. The steady cycle of a Jenkins element is symmetric about the
bias whatever the slider's initial state (its first half cycle slides it to
the Masing loop), so the bias does not enter. After each reversal the
element sticks until its spring torque has changed by ``2 T``, i.e. for the
phase ``beta`` of each half cycle: its sticking fraction is ``beta / pi``.

Iwan model: the sum of its Jenkins elements; all its sliders stick for the
fraction ``min_i beta_i / pi`` of the cycle (right after each reversal,
until the first one slips).

Dual input (the centre of the cycle): a spring that is not odd about the
bias has a mean torque over the cycle that differs from ``M(phi0)``, so the
cycle's centre ``c`` moves until the mean torque is balanced by the static
load. With the rest of the blade seen from the joint as a static stiffness
``k_c`` (the joint's static condensation of the blade without the joint
spring) the centre solves ``mean M(c + A sin) + k_c (c - phi0) = M(phi0)``
(:func:`cycle_centre`); the Iwan loops are symmetric about ``c`` and add no
mean torque. For a spring stiff on one side of the trim this shift moves
the cycle away from the stiff side and lowers ``k_eq`` markedly.

Rate-independent friction dissipates ``D`` per cycle whatever the frequency,
so ``c_eq`` scales with ``1/w``: the equivalent viscous damping is a
hysteretic one, ``c_eq w`` (a loss stiffness) is what does not change.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.optimize


@dataclass(frozen=True)
class Equivalent:
    """First-harmonic equivalent of a law at one amplitude: stiffness
    ``k_eq`` [N m/rad], viscous damping ``c_eq`` [N m s/rad] at the
    frequency ``frequency`` [rad/s], mean torque ``mean`` [N m] over the
    cycle, and the fraction of the cycle in which every slider sticks."""

    k_eq: float
    c_eq: float
    frequency: float
    mean: float = 0.0
    sticking: float = 1.0
    centre: float = 0.0               # mean joint angle of the cycle [rad]

    @property
    def loss_stiffness(self):
        """``c_eq w`` [N m/rad]: the quadrature stiffness (frequency
        independent for rate-independent friction)."""
        return self.c_eq * self.frequency

    def energy_per_cycle(self, amplitude):
        """``D = pi c_eq w A^2`` [J]."""
        return math.pi * self.loss_stiffness * amplitude**2

    def __add__(self, other):
        if other.frequency != self.frequency:
            raise ValueError("equivalents at different frequencies")
        return Equivalent(self.k_eq + other.k_eq, self.c_eq + other.c_eq,
                          self.frequency, self.mean + other.mean,
                          min(self.sticking, other.sticking), self.centre)


def _check(amplitude, frequency):
    if not amplitude > 0 or not math.isfinite(amplitude):
        raise ValueError(f"amplitude = {amplitude} rad: expected a positive "
                         f"joint amplitude")
    if not frequency > 0 or not math.isfinite(frequency):
        raise ValueError(f"frequency = {frequency} rad/s: expected a "
                         f"positive frequency")


def spring_equivalent(spring, amplitude, bias=0.0, frequency=1.0,
                      samples=512):
    """Describing function of a memoryless spring law: ``k_eq`` by the Fourier
    integral, ``c_eq = 0``, ``mean`` the mean of ``M`` over the cycle less
    ``M(bias)`` (the shift of the equilibrium torque a biased nonlinear
    spring makes).

    Parameters
    ----------
    spring : rotorlag.physics.friction.NonlinearSpring or LinearSpring
    amplitude : float
        Joint angle amplitude [rad].
    bias : float
        Centre of the cycle [rad].
    frequency : float
        Of the cycle [rad/s].
    samples : int
        Points of the Fourier integral.

    Returns
    -------
    Equivalent
    """
    _check(amplitude, frequency)
    theta = _cycle(samples)
    torque = np.asarray(spring.torque(bias + amplitude * np.sin(theta)))
    k_eq = 2.0 * float(np.mean(torque * np.sin(theta))) / amplitude
    mean = float(np.mean(torque) - spring.torque(bias))
    return Equivalent(k_eq, 0.0, float(frequency), mean, 1.0)


def jenkins_phase(k, slip, amplitude):
    """The sticking phase ``beta`` of each half cycle of a Jenkins element.

    Parameters
    ----------
    k : float or array_like
        Spring stiffness [N m/rad].
    slip : float or array_like
        Slip torque [N m].
    amplitude : float
        Joint angle amplitude [rad].

    Returns
    -------
    float or numpy.ndarray
        ``beta`` [rad]; pi when it never slips.
    """
    u_s = slip / k
    if amplitude <= u_s:
        return math.pi
    return math.acos(1.0 - 2.0 * u_s / amplitude)


def jenkins_equivalent(k, slip, amplitude, frequency=1.0):
    """Describing function of one Jenkins element (closed form, module
    docstring).

    Parameters
    ----------
    k : float
        Spring stiffness [N m/rad].
    slip : float
        Slip torque [N m].
    amplitude : float
        Joint angle amplitude [rad].
    frequency : float
        Of the cycle [rad/s].

    Returns
    -------
    Equivalent
    """
    _check(amplitude, frequency)
    beta = jenkins_phase(k, slip, amplitude)
    if beta == math.pi:
        return Equivalent(float(k), 0.0, float(frequency), 0.0, 1.0)
    k_eq = k / math.pi * (beta - math.sin(2 * beta) / 2)
    c_eq = k * math.sin(beta)**2 / (math.pi * frequency)
    return Equivalent(float(k_eq), float(c_eq), float(frequency), 0.0,
                      beta / math.pi)


def iwan_equivalent(iwan, amplitude, frequency=1.0, slip=None):
    """Describing function of an Iwan model: the sum of its Jenkins elements,
    sticking while all of them stick.

    Parameters
    ----------
    iwan : rotorlag.physics.friction.Iwan
    amplitude : float
        Joint angle amplitude [rad].
    frequency : float
        Of the cycle [rad/s].
    slip : array_like, optional
        Slip torques overriding the model's [N m].

    Returns
    -------
    Equivalent
    """
    _check(amplitude, frequency)
    limits = iwan.slip if slip is None else slip
    parts = [jenkins_equivalent(k, t, amplitude, frequency)
             for k, t in zip(iwan.k, limits)]
    total = parts[0]
    for part in parts[1:]:
        total = total + part
    return total


def _cycle(samples=512):
    return 2 * math.pi * np.arange(samples) / samples


def cycle_centre(spring, amplitude, bias, static_stiffness, samples=512):
    """The centre ``c`` of a cycle whose mean spring torque balances the static
    load at ``bias``, the rest of the structure acting as
    ``static_stiffness`` (module docstring).

    Parameters
    ----------
    spring : rotorlag.physics.friction.NonlinearSpring or LinearSpring
    amplitude : float
        Joint angle amplitude [rad].
    bias : float
        Joint angle of the static equilibrium [rad].
    static_stiffness : float
        Stiffness of the rest of the structure at the joint [N m/rad].
    samples : int
        Points of the Fourier integral.

    Returns
    -------
    float
        ``c`` [rad]; ``bias`` for a spring that is odd about it.
    """
    sine = np.sin(_cycle(samples))
    target = float(spring.torque(bias))

    def residual(c):
        return float(np.mean(spring.torque(c + amplitude * sine))) \
            + static_stiffness * (c - bias) - target
    if abs(residual(bias)) <= 1e-12 * (abs(target) + 1.0):
        return float(bias)
    # the mean torque rises with c (a spring whose stiffness is positive)
    lo, hi = bias - amplitude, bias + amplitude
    while residual(lo) > 0:
        lo -= 2 * amplitude
    while residual(hi) < 0:
        hi += 2 * amplitude
    return float(scipy.optimize.brentq(residual, lo, hi, xtol=1e-14))


def joint_equivalent(spring, iwan, amplitude, bias=0.0, frequency=1.0,
                     slip=None, static_stiffness=None):
    """Describing function of the whole joint, spring and Iwan model in
    parallel.

    Parameters
    ----------
    spring : NonlinearSpring, LinearSpring or None
    iwan : rotorlag.physics.friction.Iwan or None
    amplitude : float
        Joint angle amplitude [rad].
    bias : float
        Centre of the cycle [rad].
    frequency : float
        Of the cycle [rad/s].
    slip : array_like, optional
        Slip torques overriding the Iwan model's [N m].
    static_stiffness : float, optional
        Stiffness of the rest of the structure at the joint [N m/rad]: the
        cycle is then about its balanced centre (:func:`cycle_centre`,
        returned as ``centre``).

    Returns
    -------
    Equivalent
    """
    _check(amplitude, frequency)
    centre = bias
    if spring is not None and static_stiffness is not None:
        centre = cycle_centre(spring, amplitude, bias, static_stiffness)
    total = Equivalent(0.0, 0.0, float(frequency), 0.0, 1.0, centre)
    if spring is not None:
        total = total + spring_equivalent(spring, amplitude, centre,
                                          frequency)
    if iwan is not None:
        total = total + iwan_equivalent(iwan, amplitude, frequency, slip)
    return total
