"""Joint torque of the root attachment model for
``ObjectConnectorTorsionalSpringDamper(springTorqueUserFunction=...)``:
nonlinear spring plus Iwan friction (kernels in :mod:`rotorlag.physics.friction`)
and a linear viscous damper on the joint's rate.
"""
from __future__ import annotations

import numpy as np


class JointTorque:
    """Restoring torque ``M(phi)`` [N m] of the lag joint, with the Iwan
    sliders' state.

    During a Newton solve the torque is the return mapping from the slider
    angles committed at the last accepted step (rate-independent, implicit);
    :meth:`commit` advances them once per accepted time or load step and
    books the friction work. With ``stick = True`` the sliders are held
    (elastic Jenkins springs), which gives the sticking tangent for
    linearization. With ``free = True`` the sliders follow the joint with
    no torque and no work (friction switched off: the relaxed trim, whose
    sliders end unstressed at the trim angle). With ``linear = k`` the
    torque is ``k phi`` alone (spring and sliders left out: the joint's
    stiffness direction in a linearization, the describing-function
    backbone).
    """

    def __init__(self, spring=None, friction=None, slip=None, damper=0.0):
        self.spring = spring
        self.damper = float(damper)
        self.friction = friction
        n = friction.n if friction is not None else 0
        self.slip = (np.asarray(friction.slip, float) if slip is None
                     else np.asarray(slip, float)) if n else np.zeros(0)
        self.sliders = np.zeros(n)
        self.work = np.zeros(n)
        self.sticking = np.ones(n, dtype=bool)
        self.stick = False
        self.free = False
        self.linear = None
        self.calls = 0

    def torque(self, angle):
        """Joint torque at ``angle`` [rad] from the committed state."""
        angle = float(angle)
        if self.linear is not None:
            return self.linear * angle
        m = self.spring.torque_of(angle) if self.spring is not None else 0.0
        if self.friction is not None and not self.free:
            sliders = self.sliders.tolist()
            if self.stick:
                m += sum(k * (angle - z)
                         for k, z in zip(self.friction.k, sliders))
            else:
                m += self.friction.torque_of(angle, sliders,
                                             self.slip.tolist())
        return m

    def __call__(self, mbs, t, itemNumber, rotation, angularVelocity,
                 stiffness, damping, offset):
        self.calls += 1
        return self.torque(rotation) + self.damper * angularVelocity

    def commit(self, angle):
        """Accept ``angle`` [rad]: advance the sliders, add their work."""
        if self.friction is None or self.stick:
            return
        if self.free:
            self.sliders = np.full(self.friction.n, float(angle))
            self.sticking = np.ones(self.friction.n, dtype=bool)
            return
        sliders, sticking, work = self.friction.step_of(
            float(angle), self.sliders.tolist(), self.slip.tolist())
        self.sliders = np.array(sliders)
        self.sticking = np.array(sticking)
        self.work = self.work + work
