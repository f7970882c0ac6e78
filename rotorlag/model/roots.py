"""Root strategies of :class:`rotorlag.model.blade_model.BladeModel`: how
the blade is held at its root. One interface, :class:`Root`, with no-op
defaults, which every strategy implements, so that callers ask a root
questions instead of probing it:

- :class:`ClampedRoot`: the root node fixed (Lin, Lin2);
- :class:`JointRoot`: the reduced-order model of the loop-type attachment
  (paper section 3, Fig. 12): a revolute lag joint at a fixed pivot, its
  axis normal to the loop (chord) plane so that it pitches with the blade,
  carrying in parallel a nonlinear (backlash-like) spring and an Iwan
  friction model (:mod:`rotorlag.physics.friction`); outboard of the pivot
  ``n_root`` flexible elements of the blade root with its nominal stiffness
  (pivot to ``root_end``), then the blade. The casing inboard of the pivot
  is rigid and not modelled (Mod, ModNoFrict, ModLinStiff);
- :class:`LockedRoot`: the same geometry with the joint locked at an angle
  (the sticking limit, paper Fig. 16 b).

Slip torques are constant, or ``T_i = mu_i N lever`` with N the
centrifugal force at the pivot, because the centrifugal load presses the
loop into its casing; N is the steady value at the model's rotor speed
(``sum m_i Omega^2 r_i`` of the nodal masses outboard of the pivot) plus an
axial tip load.
"""
from __future__ import annotations

import contextlib

import numpy as np

import exudyn as exu
from exudyn.itemInterface import (MarkerBodyRigid, MarkerNodeRigid,
                                  ObjectConnectorTorsionalSpringDamper,
                                  ObjectJointGeneric,
                                  ObjectJointRevoluteZ)

from userfunctions import JointTorque

from rotorlag.errors import FrictionParameterError
from rotorlag.physics.discretize import discretize
from rotorlag.physics.describing import joint_equivalent


def _clamp(model, marker_ground, marker_node):
    return model.mbs.AddObject(ObjectJointGeneric(
        markerNumbers=[marker_ground, marker_node], constrainedAxes=[1] * 6))


class Root:
    """What a blade model and its analyses ask of the root; the defaults
    are those of a root without a free joint."""

    #: The root has a free lag joint (its angle is a state of the model).
    free_joint = False
    #: The joint has friction (Iwan sliders).
    has_friction = False

    def discretize(self, blade, n_elements):
        """The blade's mesh (:class:`rotorlag.physics.discretize.
        Discretization`)."""
        raise NotImplementedError

    def attach(self, model):
        """Add the root to ``model.mbs``; returns the object whose
        reactions are the root loads."""
        raise NotImplementedError

    def loads_changed(self, model):
        """The model's rotor speed or tip force changed."""

    def angle(self, model):
        """Joint (sweep) angle [rad], None without a joint."""
        return None

    def friction_off(self):
        """Context in which friction is switched off (the relaxed trim)."""
        return contextlib.nullcontext()

    def commit(self, model, time=None):
        """Accept the current state (post-step): advance path-dependent
        states."""

    def friction_work(self):
        """(N,) cumulative friction work of each slider [J]."""
        return np.zeros(0)

    def slider_state(self):
        """(slider angles [rad], sticking flags) or None without friction."""
        return None

    def history_length(self):
        """Number of committed states recorded so far."""
        return 0

    def state(self):
        """The root's own path-dependent state (copies) and the number of
        committed states recorded, for :meth:`restore` on this model or
        another model of the same root."""
        return {}

    def restore(self, state):
        """Take over a :meth:`state` (committed states recorded after it
        are dropped)."""

    def records(self, start=0):
        """Committed states from entry ``start`` on as arrays (see
        :meth:`JointRoot.records`); empty without a joint."""
        return {}

    def joint_energy(self, model):
        """Energy stored in the joint spring and slider springs [J]."""
        return 0.0

    def joint_energies(self, angle, sliders):
        """Energy stored in the joint spring and slider springs [J] at
        joint angles ``angle`` (n,) [rad] with slider angles ``sliders``
        (n, N) [rad], e.g. the committed states of :meth:`records`."""
        return np.zeros(len(angle))

    def soft_region(self):
        """The bounds (lower, upper) of the spring's soft region [rad]
        (its centre -+ transition angle), None without a nonlinear
        spring."""
        return None

    def spring_regime(self, angle):
        """'soft', 'transition', 'stiff' or 'linear' of the joint spring at
        ``angle`` [rad]; None without a free joint."""
        return None

    def linear_joint(self, stiffness):
        """Context in which the joint torque is ``stiffness`` [N m/rad]
        times the joint angle alone (a free joint only)."""
        raise TypeError(f"{type(self).__name__} has no free joint")

    def describing(self, amplitude, frequency, bias, static_stiffness=None):
        """First-harmonic equivalent of the joint torque
        (:class:`rotorlag.physics.describing.Equivalent`) at joint
        ``amplitude`` [rad] and ``frequency`` [rad/s] about ``bias`` [rad],
        balanced against ``static_stiffness`` [N m/rad] if given
        (:func:`rotorlag.physics.describing.joint_equivalent`; a free joint
        only)."""
        raise TypeError(f"{type(self).__name__} has no free joint")


class ClampedRoot(Root):
    """Root clamp: the root node fixed in position and (pitched) rotation.

    ``breakpoints`` are radii [m] that the mesh must have as nodes.
    """

    def __init__(self, breakpoints=()):
        self.breakpoints = tuple(breakpoints)

    def discretize(self, blade, n_elements):
        """The mesh of the clamped blade, from its root station."""
        return discretize(blade, n_elements, self.breakpoints)

    def attach(self, model):
        mbs = model.mbs
        marker_ground = mbs.AddMarker(MarkerBodyRigid(
            bodyNumber=model.mount, localHT=exu.HT(
                rotation=model.section_frame(0),
                translation=model.reference_positions[0])))
        marker_node = mbs.AddMarker(MarkerNodeRigid(nodeNumber=model.nodes[0]))
        return _clamp(model, marker_ground, marker_node)


class _PivotRoot(Root):
    """The geometry of the attachment model: a pivot at ``pivot`` [m],
    ``pivot_offset`` [m] ahead of the blade's reference axis along the chord
    (toward the leading edge: the centrifugal force N along the blade has
    the lead moment ``N pivot_offset`` about the joint, a built-in lead of
    the attachment), ``n_root`` flexible elements from the pivot to
    ``root_end`` [m]."""

    def __init__(self, attachment, pivot, root_end, n_root=4,
                 pivot_offset=0.0):
        if not root_end > pivot:
            raise FrictionParameterError(
                f"root_end = {root_end} m must lie outboard of the pivot "
                f"{pivot} m")
        if n_root < 1:
            raise FrictionParameterError(f"n_root = {n_root} must be >= 1")
        self.attachment = attachment
        self.pivot = float(pivot)
        self.root_end = float(root_end)
        self.n_root = int(n_root)
        self.pivot_offset = float(pivot_offset)

    def discretize(self, blade, n_elements):
        inboard = np.linspace(self.pivot, self.root_end, self.n_root + 1)
        return discretize(blade.replace(root=self.pivot), n_elements,
                          inboard=inboard)

    def axial_force(self, model):
        """Axial force at the pivot [N]: the steady centrifugal force of the
        nodal masses plus an axial (x) force applied at the tip (the
        prescribed axial load of a non-rotating component test)."""
        return float(np.sum(model.mesh.mass * model.mesh.radii)
                     * model.rotor_speed**2 + model.tip_force[0])

    def _markers(self, model, rotation=0.0):
        """Marker at the pivot on the model's mount (turned by
        ``rotation`` [rad] about the joint axis) and the marker on the first
        body."""
        mbs = model.mbs
        frame = model.section_frame(0)
        # the pivot is pivot_offset ahead of the reference axis; the node is
        # on the elastic axis
        offset = np.array([0.0, self.pivot_offset - model.axis_offset(0),
                           0.0])
        c, s = np.cos(rotation), np.sin(rotation)
        held = frame @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        marker_ground = mbs.AddMarker(MarkerBodyRigid(
            bodyNumber=model.mount, localHT=exu.HT(
                rotation=held,
                translation=model.reference_positions[0] + frame @ offset)))
        marker_node = mbs.AddMarker(MarkerBodyRigid(
            bodyNumber=model.bodies[0], localPosition=list(offset)))
        return marker_ground, marker_node


class LockedRoot(_PivotRoot):
    """The attachment's joint locked at ``lock_angle`` [rad] (e.g. the
    angle of a frictionless trim: paper Fig. 16 b, Table 1)."""

    def __init__(self, attachment, pivot, root_end, n_root=4,
                 pivot_offset=0.0, lock_angle=0.0):
        super().__init__(attachment, pivot, root_end, n_root, pivot_offset)
        self.lock_angle = float(lock_angle)

    def attach(self, model):
        return _clamp(model, *self._markers(model, self.lock_angle))

    def angle(self, model):
        return self.lock_angle


class JointRoot(_PivotRoot):
    """The free lag joint of the attachment model with its spring and
    friction (:class:`rotorlag.physics.friction.Attachment`)."""

    free_joint = True

    def __init__(self, attachment, pivot, root_end, n_root=4,
                 pivot_offset=0.0):
        super().__init__(attachment, pivot, root_end, n_root, pivot_offset)
        self.has_friction = attachment.friction is not None
        self.torque = None
        self.history = []

    def attach(self, model):
        att = self.attachment
        marker_ground, marker_node = self._markers(model)
        joint = model.mbs.AddObject(ObjectJointRevoluteZ(
            markerNumbers=[marker_ground, marker_node]))
        self.torque = JointTorque(att.spring, att.friction,
                                  att.slip_torques(self.axial_force(model)),
                                  damper=att.damper)
        self.connector = model.mbs.AddObject(
            ObjectConnectorTorsionalSpringDamper(
                markerNumbers=[marker_ground, marker_node],
                springTorqueUserFunction=self.torque))
        # Exudyn calls the post-step function after every converged static
        # or time step (not after a failed Newton), which is where the
        # sliders are committed
        model.post_step_hooks.append(self.commit)
        return joint

    def friction_off(self):
        """Friction switched off inside the block: the sliders follow the
        joint without torque or work, so static solves find the
        frictionless equilibrium; on exit the sliders rest unstressed at the
        joint angle of the last solve (the relaxed state, after vibration
        has settled). A no-op without friction."""
        if not self.has_friction:
            return contextlib.nullcontext()
        if self.attachment.spring is None:
            raise FrictionParameterError(
                "a joint with friction and no spring has no frictionless "
                "equilibrium: use the virgin trim state")
        return self._free()

    @contextlib.contextmanager
    def _free(self):
        self.torque.free = True
        try:
            yield
        finally:
            self.torque.free = False

    def loads_changed(self, model):
        if self.torque is not None and self.has_friction:
            self.torque.slip = self.attachment.slip_torques(
                self.axial_force(model))

    def angle(self, model, configuration=exu.ConfigurationType.Current):
        """Joint angle [rad] (lead positive about the section normal)."""
        return float(model.mbs.GetObjectOutput(
            self.connector, exu.OutputVariableType.Rotation,
            configuration=configuration))

    def commit(self, model, time=None):
        """Advance the sliders at the current joint angle and record it."""
        angle = self.angle(model)
        self.torque.commit(angle)
        self.history.append((time, angle, self.torque.sliders.copy(),
                             self.torque.sticking.copy(),
                             self.torque.work.copy()))

    def friction_work(self):
        return self.torque.work.copy()

    def slider_state(self):
        if not self.has_friction:
            return None
        return self.torque.sliders.copy(), self.torque.sticking.copy()

    def history_length(self):
        return len(self.history)

    def state(self):
        t = self.torque
        state = {name: getattr(t, name).copy()
                 for name in ("sliders", "work", "sticking", "slip")}
        state["history"] = len(self.history)
        return state

    def restore(self, state):
        state = dict(state)
        del self.history[state.pop("history"):]
        for name, value in state.items():
            setattr(self.torque, name, value.copy())

    def records(self, start=0):
        """Committed states from entry ``start`` on as arrays: ``time`` [s]
        (nan for static steps), ``angle`` [rad], ``sliders`` (n, N) [rad],
        ``sticking`` (n, N), ``work`` (n, N) cumulative friction work of
        each slider [J]."""
        if len(self.history) <= start:
            return {}
        time, angle, sliders, sticking, work = zip(*self.history[start:])
        return {"time": np.array([np.nan if t is None else t for t in time]),
                "angle": np.array(angle), "sliders": np.array(sliders),
                "sticking": np.array(sticking), "work": np.array(work)}

    def joint_energy(self, model):
        return float(self.joint_energies(
            np.array([self.angle(model)]), self.torque.sliders[None])[0])

    def joint_energies(self, angle, sliders):
        torque = self.torque
        energy = (torque.spring.energy(angle) if torque.spring is not None
                  else np.zeros_like(angle))
        if torque.friction is not None:
            k = np.asarray(torque.friction.k)
            energy = energy + 0.5 * np.sum(
                k * (angle[:, None] - sliders)**2, axis=1)
        return energy

    def soft_region(self):
        return self.attachment.spring_soft_region()

    def spring_regime(self, angle):
        return self.attachment.spring_regime(angle)

    @contextlib.contextmanager
    def linear_joint(self, stiffness):
        self.torque.linear = float(stiffness)
        try:
            yield
        finally:
            self.torque.linear = None

    def describing(self, amplitude, frequency, bias, static_stiffness=None):
        att = self.attachment
        return joint_equivalent(att.spring, att.friction, amplitude, bias,
                                frequency, self.torque.slip
                                if self.has_friction else None,
                                static_stiffness)
