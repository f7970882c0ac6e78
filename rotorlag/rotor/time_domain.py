"""The time domain of the N-bladed rotor on its translating hub: every
blade the full nonlinear Exudyn blade of its configuration
(:class:`rotorlag.model.blade_model.BladeModel`, in its own rotating frame),
all of them in one Exudyn system with the hub's two in-plane coordinates,
integrated by generalized-alpha from the hover trim (issue 23, item 3).

Blade ``k`` turns at ``psi_k = Omega t + 2 pi k / N``; ``R_k`` (2 x 2) turns
its frame to the fixed frame, ``h`` is the hub's in-plane displacement
(fixed frame) on the support (``M_s``, ``C_s``, ``K_s``, rotor excluded).
A material point of blade ``k`` is at ``H + R_k p`` (``p`` its position in
the blade frame, ``H = (h, 0)``), so the kinetic energy gains

    T_c = H' . d/dt (R_k c_k),   c_k = sum_i m_i x_i + R_i chi_i

(``c_k`` the blade's first moment in its frame: node positions ``x_i``,
rotations ``R_i``, masses ``m_i`` and first moments ``chi_i`` of the
nodal bodies). With ``B_k = dc_k/dq_k`` (the node translations' ``m_i I``,
their angles' ``-R_i [chi_i]x G_i``) Lagrange's equations give

    blade k:  ... + B_k^T R_k^T h'' = (its own loads)
    hub:      (M_s + N m_b) h'' + sum_k R_k B_k q_k'' + C_s h' + K_s h
              = -sum_k R_k (-Omega^2 c_k + 2 Omega J c_k' + a_k)
                + sum_k R_k f_k

(``J`` the quarter turn, ``a_k = d/dt(B_k) q_k'``: the centripetal and
tangential acceleration of the nodal bodies' offset masses; ``f_k`` the
in-plane resultant of blade k's airloads): the mass coupling is
symmetric and time-varying, the velocity and stiffness terms of the hub
row are those of ``d^2/dt^2 (R_k c_k)``. The blade's own equations in its
rotating frame (centrifugal, Coriolis, gyroscopic terms) are untouched:
the origin's acceleration only adds the inertial load ``-B_k^T R_k^T h''``.

In Exudyn: ``N`` blade models built into one ``MainSystem``
(``BladeModel(mbs=...)``), a ``NodeGenericODE2`` of the hub, and one
``ObjectGenericODE2`` on [hub, all blade nodes] whose
``massMatrixUserFunction`` returns the hub's mass and the coupling
``R_k B_k`` (recomputed by Exudyn at every Newton iteration, checked on a
2-coordinate system with a time- and state-dependent mass matrix against
scipy: 1e-6) and whose ``forceUserFunction`` the hub row's right-hand side
and, with air, every blade's airloads evaluated at the section velocities
plus the hub's (``R_k^T h'`` on every node's translation: the air's
velocity relative to the section), which move from the blades' own items
to this one. The linear analysis of the same system is
:mod:`rotorlag.rotor.system` (``b = T^T M`` is ``B`` at the trim,
``E = D_a T`` the hub-velocity airload).

The trim is the single blade's (:func:`rotorlag.analysis.trim.hover_trim`
or its static equilibrium in vacuo), copied to every blade: with the hub
at rest and identical blades it is an equilibrium of the rotor (the
blades' steady first moments ``sum_k R_k c_k`` cancel for N >= 2).
"""
from __future__ import annotations

import contextlib
import math
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize

import exudyn as exu
from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2

from rotorlag.analysis.trim import hover_trim
from rotorlag.model.build import build_model
from rotorlag.model.dynamics import DYNAMIC_TOLERANCE
from rotorlag.physics.frames import tait_bryan_local_g, tait_bryan_to_matrix
from rotorlag.physics.identification import signal_poles
from rotorlag.physics.rotating import cross
from rotorlag.rotor.blades import blade_configurations
from rotorlag.rotor.system import multiblade_harmonics
from userfunctions import compiled
from userfunctions.hub import hub_terms

QUARTER_TURN = np.array([[0.0, -1.0], [1.0, 0.0]])


def _rotations(psi):
    """(N, 2, 2) in-plane rotations of the azimuths ``psi`` (N,)."""
    c, s = np.cos(psi), np.sin(psi)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def _g_dot_rate(angles, rates):
    """``(dG/dt) a'`` of xyz Tait-Bryan angles ``a`` (..., 3) at rates
    ``a'`` (:func:`rotorlag.physics.frames.tait_bryan_local_g`
    differentiated)."""
    b, c = angles[..., 1], angles[..., 2]
    da, db, dc = rates[..., 0], rates[..., 1], rates[..., 2]
    c1, s1, c2, s2 = np.cos(b), np.sin(b), np.cos(c), np.sin(c)
    out = np.empty(angles.shape)
    out[..., 0] = (-s1 * c2 * db - c1 * s2 * dc) * da + c2 * dc * db
    out[..., 1] = (s1 * s2 * db - c1 * c2 * dc) * da - s2 * dc * db
    out[..., 2] = c1 * db * da
    return out


class HubCoupling:
    """The user functions of the ``ObjectGenericODE2`` on the coordinates
    ``[h_x, h_y, blade 1 nodes, ..., blade N nodes]`` (6 a node):
    mass matrix, forces and their Jacobian (module docstring).

    Parameters
    ----------
    models : list of BladeModel
        The blades (alike), in one system.
    support : (mass, damping, stiffness)
        (2, 2) matrices of the support without the rotor.
    rotor_speed : float
        Omega [rad/s].
    hub_velocity_airloads : bool
        The blades' airloads are evaluated here, with the hub's velocity
        (the blades must have airloads).
    """

    def __init__(self, models, support, rotor_speed, airloads=False):
        first = models[0]
        self.n_blades = len(models)
        self.n_nodes = len(first.nodes)
        self.mass = np.asarray(first.mesh.mass, float)
        self.chi = np.asarray(first.mesh.first_moment, float)
        self.reference_positions = np.asarray(first.reference_positions)
        self.reference_rotations = np.asarray(first.reference_rotations)
        self.blade_mass = float(self.mass.sum())
        self.support_mass, self.support_damping, self.support_stiffness = (
            np.asarray(m, float) for m in support)
        self.hub_mass = self.support_mass + self.n_blades * \
            self.blade_mass * np.eye(2)
        self.rotor_speed = float(rotor_speed)
        self.phases = 2 * math.pi * np.arange(self.n_blades) / self.n_blades
        self.size = 2 + 6 * self.n_nodes * self.n_blades
        self.airloads = ([m.airloads for m in models] if airloads else None)
        self.calls = {"mass": 0, "force": 0, "jacobian": 0}
        self._last = None
        self.last_time = None
        self._mass = np.zeros((self.size, self.size))
        self._mass[:2, :2] = self.hub_mass
        self.sparse_mass = False     # measured: no faster (see benchmark)
        rows, cols = np.meshgrid(np.arange(2), np.arange(2, self.size),
                                 indexing="ij")
        hub = [(i, j, self.hub_mass[i, j]) for i in range(2)
               for j in range(2)]
        self._triplets = np.array(
            hub + [(i, j, 0.0) for i, j in zip(rows.ravel(), cols.ravel())]
            + [(j, i, 0.0) for i, j in zip(rows.ravel(), cols.ravel())],
            dtype=float)

    def azimuths(self, t):
        return self.rotor_speed * t + self.phases

    def _blades(self, q):
        return q[2:].reshape(self.n_blades, self.n_nodes, 6)

    def _b_matrix(self, angles):
        """(N, n, 2, 6): the in-plane rows of ``B`` per node (blade frame)."""
        rot = tait_bryan_to_matrix(angles)                     # (N, n, 3, 3)
        g = tait_bryan_local_g(angles)
        chi = self.chi
        # -R [chi]x G : columns are R (G e_j x chi)
        gcols = np.swapaxes(g, -1, -2)                         # rows: G e_j
        arm = cross(gcols, chi[None, :, None, :])              # (N, n, 3, 3)
        rot_block = rot @ np.swapaxes(arm, -1, -2)             # (N, n, 3, 3)
        out = np.zeros(angles.shape[:-1] + (2, 6))
        out[..., 0, 0] = self.mass
        out[..., 1, 1] = self.mass
        out[..., :, 3:] = rot_block[..., :2, :]
        return out, rot, g

    # Exudyn user functions -------------------------------------------
    def terms(self, t, q, q_t):
        """The in-plane mass coupling rows ``R_k B_k`` (2, 6 n N) and the
        hub's inertial force ``sum_k R_k (-Omega^2 c_k + 2 Omega J c_k' +
        a_k)`` (2,) at one state; Exudyn asks for the mass matrix and the
        forces at the same state, so the last evaluation is kept."""
        last = self._last
        if (last is not None and last[0] == t and np.array_equal(last[1], q)
                and np.array_equal(last[2], q_t)):
            return last[3], last[4]
        if compiled.AVAILABLE:
            coupling = np.empty((2, self.size - 2))
            inertial = np.empty(2)
            hub_terms(q, q_t, float(t), self.mass, self.chi,
                      self.reference_positions, self.reference_rotations,
                      self.phases, self.rotor_speed, coupling, inertial)
        else:
            coupling, inertial = self.terms_numpy(t, q, q_t)
        self._last = (t, q.copy(), q_t.copy(), coupling, inertial)
        return coupling, inertial

    def terms_numpy(self, t, q, q_t):
        """:meth:`terms` by the numpy kernels (the reference)."""
        blades = self._blades(q)
        angles = self.reference_rotations + blades[..., 3:]
        b, _, _ = self._b_matrix(angles)
        r = _rotations(self.azimuths(t))                       # (N, 2, 2)
        coupling = np.concatenate(list(np.einsum(
            "kab,knbj->kanj", r, b).reshape(self.n_blades, 2,
                                            6 * self.n_nodes)), axis=1)
        om = self.rotor_speed
        c, c_t, a = self.first_moments(q, q_t)
        inertial = (-om**2 * c[:, :2] + 2 * om * c_t[:, :2] @ QUARTER_TURN.T
                    + a[:, :2])                                # (N, 2)
        return coupling, np.einsum("kab,kb->a", r, inertial)

    # Exudyn user functions -------------------------------------------
    def mass_matrix(self, mbs, t, itemNumber, q, q_t):
        self.calls["mass"] += 1
        coupling, _ = self.terms(t, np.asarray(q, float),
                                 np.asarray(q_t, float))
        if self.sparse_mass:
            # sparse triplets (row, column, value): the hub's block and
            # the coupling rows and columns only (the dense matrix costs
            # Exudyn its full size at every iteration)
            triplets = self._triplets
            n = coupling.size
            triplets[4:4 + n, 2] = coupling.ravel()
            triplets[4 + n:, 2] = coupling.ravel()
            container = exu.MatrixContainer()
            container.SetWithSparseMatrix(triplets, self.size, self.size,
                                          False)
            return container
        m = self._mass
        m[:2, 2:] = coupling
        m[2:, :2] = coupling.T
        return m

    def first_moments(self, q, q_t):
        """(N, 3) the blades' first moments ``c_k``, their rates and
        ``a_k`` (blade frames)."""
        blades = self._blades(q)
        rates = self._blades(q_t)
        angles = self.reference_rotations + blades[..., 3:]
        rot = tait_bryan_to_matrix(angles)
        g = tait_bryan_local_g(angles)
        omega = (g @ rates[..., 3:, None])[..., 0]
        chi = np.broadcast_to(self.chi, omega.shape)
        m = self.mass[:, None]
        rchi = (rot @ self.chi[..., None])[..., 0]
        c = np.sum(m * (self.reference_positions + blades[..., :3]) + rchi,
                   axis=1)
        c_t = np.sum(m * rates[..., :3]
                     + (rot @ cross(omega, chi)[..., None])[..., 0], axis=1)
        alpha = _g_dot_rate(angles, rates[..., 3:])
        acc = cross(alpha, chi) + cross(omega, cross(omega, chi))
        a = np.sum((rot @ acc[..., None])[..., 0], axis=1)
        return c, c_t, a

    def _shifted(self, q_t, r):
        """Blade node velocities plus the hub's, in each blade frame."""
        v = self._blades(q_t).copy()
        hub = np.einsum("kba,b->ka", r, q_t[:2])               # R_k^T h'
        v[..., :2] += hub[:, None, :]
        return v

    def force(self, mbs, t, itemNumber, q, q_t):
        self.calls["force"] += 1
        q, q_t = np.asarray(q, float), np.asarray(q_t, float)
        _, inertial = self.terms(t, q, q_t)
        out = np.zeros(self.size)
        out[:2] = (-self.support_damping @ q_t[:2]
                   - self.support_stiffness @ q[:2] - inertial)
        if self.airloads is not None:
            r = _rotations(self.azimuths(t))
            blades = self._blades(q)
            v = self._shifted(q_t, r)
            n6 = 6 * self.n_nodes
            for k, loads in enumerate(self.airloads):
                qk = np.ascontiguousarray(blades[k].reshape(n6))
                vk = np.ascontiguousarray(v[k].reshape(n6))
                f = loads.single(qk, vk)
                loads.last = (qk, vk, f)
                out[2 + k * n6:2 + (k + 1) * n6] = f
                resultant = f.reshape(-1, 6)[:, :2].sum(axis=0)
                out[:2] += r[k] @ resultant
        return out

    def jacobian(self, mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        """Of the left-hand side (minus the forces): the support exactly,
        the hub row's dependence on the blades in its leading (point-mass)
        terms, the airloads by their batched central differences."""
        self.calls["jacobian"] += 1
        q, q_t = np.asarray(q, float), np.asarray(q_t, float)
        om = self.rotor_speed
        r = _rotations(self.azimuths(t))
        d_q = np.zeros((self.size, self.size))
        d_v = np.zeros((self.size, self.size))
        d_q[:2, :2] = -self.support_stiffness
        d_v[:2, :2] = -self.support_damping
        blades = self._blades(q)
        n6 = 6 * self.n_nodes
        coupling, _ = self.terms(t, q, q_t)
        d_q[:2, 2:] = om**2 * coupling
        d_v[:2, 2:] = -2 * om * QUARTER_TURN @ coupling
        if self.airloads is not None:
            v = self._shifted(q_t, r)
            translation = np.zeros((n6, 2))
            translation[0::6, 0] = translation[1::6, 1] = 1.0
            for k, loads in enumerate(self.airloads):
                cols = slice(2 + k * n6, 2 + (k + 1) * n6)
                fq, fv = loads.derivatives(blades[k].reshape(n6),
                                           v[k].reshape(n6))
                hub_v = fv @ translation @ r[k].T             # (6n, 2)
                d_q[cols, cols] += fq
                d_v[cols, cols] += fv
                d_v[cols, :2] += hub_v
                d_q[:2, cols] += r[k] @ translation.T @ fq
                d_v[:2, cols] += r[k] @ translation.T @ fv
                d_v[:2, :2] += r[k] @ translation.T @ hub_v
        return -(fODE2 * d_q + fODE2_t * d_v)


@dataclass
class TimeDomainResult:
    """The record of a rotor time integration: time [s], hub displacement
    and velocity (fixed frame, (n, 2) [m], [m/s]), each blade's tip-node
    lag (lead) and flap displacement from the trim ((n, N) [m]), the
    cyclic lag ``(2/N) sum zeta_k (cos, sin) psi_k`` ((n, 2) [m]) and the
    cost."""

    time: np.ndarray
    hub: np.ndarray
    hub_velocity: np.ndarray
    lag: np.ndarray
    flap: np.ndarray
    cyclic_lag: np.ndarray
    rotor_speed: float
    step: float
    wall_time: float
    info: dict = field(default_factory=dict)


class RotorTimeDomain:
    """N blades of ``config`` on ``blade`` (its ``number_of_blades`` unless
    ``n_blades``) on ``support`` (a :class:`rotorlag.inputs.support.
    Support` or ``(mass, damping, stiffness)`` (2, 2) matrices), at
    ``rotor_speed`` [rad/s] and ``collective`` [rad]; ``aero``: a
    :class:`rotorlag.physics.aero.AeroSettings` (trimmed in hover) or None
    (in vacuo, about the static equilibrium); ``dampers_off``: the blade
    numbers (1..N) whose lag damper is inoperative, or ``dampers`` each
    blade's damper [N m s/rad] (as :func:`rotorlag.rotor.resonance.
    rotor_resonance`).

    The reference blade (``self.reference``) is the single blade's own
    model, solved or trimmed; the rotor's system (``self.mbs``) holds the
    ``N`` blade models (``self.models``), the hub node and the coupling
    (:class:`HubCoupling`), in the trimmed state, hub at rest.
    """

    def __init__(self, blade, config, support, rotor_speed, collective=0.0,
                 n_elements=9, aero=None, n_blades=None, dampers_off=(),
                 dampers=None):
        self.blade, self.config = blade, config
        self.dampers_off = tuple(dampers_off)
        self.rotor_speed = float(rotor_speed)
        self.collective = float(collective)
        self.n_blades = int(n_blades or blade.number_of_blades)
        if hasattr(support, "matrices"):
            support = support.matrices()
        self.support = tuple(np.asarray(m, float) for m in support)
        ref = build_model(blade, config, rotor_speed, collective, n_elements,
                          aero=aero)
        if aero is None:
            ref.solve_static()
            self.trim = None
        else:
            self.trim = hover_trim(blade, collective, model=ref)
        self.reference = ref
        self.trim_coordinates = np.array(ref.mbs.systemData.GetODE2Coordinates(
            configuration=exu.ConfigurationType.Initial))
        self.container = exu.SystemContainer()
        self.mbs = mbs = self.container.AddSystem()
        self.models = []
        # a damper changes no static state: the trim holds for every blade
        configs = blade_configurations(config, self.n_blades,
                                       self.dampers_off, dampers)
        for own in configs:
            model = build_model(blade, own, rotor_speed, collective,
                                n_elements, aero=aero, mbs=mbs)
            if aero is not None:
                # the airloads move to the coupling (with the hub's velocity)
                model.set_inflow(ref.inflow_ratio)
                mbs.SetObjectParameter(model.rotating_frame,
                                       "forceUserFunction",
                                       model.rotating_loads)
                mbs.SetObjectParameter(model.rotating_frame,
                                       "jacobianUserFunction",
                                       model.rotating_loads.jacobian)
                model.loads = model.rotating_loads
            model.root.restore(ref.root.state())
            self.models.append(model)
        self.hub = mbs.AddNode(NodeGenericODE2(
            referenceCoordinates=[0.0, 0.0], initialCoordinates=[0.0, 0.0],
            initialCoordinates_t=[0.0, 0.0], numberOfODE2Coordinates=2))
        self.coupling = HubCoupling(self.models, self.support, rotor_speed,
                                    airloads=aero is not None)
        nodes = [self.hub] + [n for m in self.models for n in m.nodes]
        c = self.coupling
        self.coupling_object = mbs.AddObject(ObjectGenericODE2(
            nodeNumbers=nodes, massMatrix=np.zeros((c.size, c.size)),
            massMatrixUserFunction=c.mass_matrix,
            forceUserFunction=c.force, jacobianUserFunction=c.jacobian))
        mbs.SetPostStepUserFunction(self._post_step)
        mbs.Assemble()
        self.size = mbs.systemData.ODE2Size()
        self.block = len(self.trim_coordinates)
        self.offsets = [m.coordinate_offset for m in self.models]
        self.hub_index = mbs.GetNodeODE2Index(self.hub)
        # the coupling object's coordinate order must be the system's
        expected = [self.hub_index, self.hub_index + 1] + [
            mbs.GetNodeODE2Index(n) + j for m in self.models
            for n in m.nodes for j in range(6)]
        self._coupled = np.array(expected)
        self.absolute_tolerance = max(m.absolute_tolerance
                                      for m in self.models)
        self.set_state()
        self.record = None

    # State -------------------------------------------------------------
    def blade_slice(self, k):
        return slice(self.offsets[k], self.offsets[k] + self.block)

    def deflected(self, force):
        """The reference blade's coordinates under an in-plane tip force
        ``force`` [N] (lead positive) from the trim (a release test's
        start); the reference is back at its trim after."""
        ref = self.reference
        ref.set_tip_force([0.0, float(force), 0.0])
        try:
            ref.solve_static()
            out = np.array(ref.mbs.systemData.GetODE2Coordinates(
                configuration=exu.ConfigurationType.Initial))
        finally:
            ref.set_tip_force([0.0, 0.0, 0.0])
            ref.mbs.systemData.SetODE2Coordinates(
                self.trim_coordinates,
                configuration=exu.ConfigurationType.Initial)
        return out

    def set_state(self, blades=None, hub=(0.0, 0.0), hub_velocity=(0.0, 0.0),
                  blade_velocities=None):
        """The initial state: each blade's coordinates (a list of N blocks,
        default the trim), the hub's displacement [m] and velocity [m/s]
        (fixed frame) and optionally the blades' velocities."""
        q = np.zeros(self.size)
        v = np.zeros(self.size)
        for k in range(self.n_blades):
            q[self.blade_slice(k)] = (self.trim_coordinates if blades is None
                                      else blades[k])
            if blade_velocities is not None:
                v[self.blade_slice(k)] = blade_velocities[k]
        q[self.hub_index:self.hub_index + 2] = hub
        v[self.hub_index:self.hub_index + 2] = hub_velocity
        data = self.mbs.systemData
        for configuration in (exu.ConfigurationType.Initial,
                              exu.ConfigurationType.Current):
            data.SetODE2Coordinates(list(q), configuration=configuration)
            data.SetODE2Coordinates_t(list(v), configuration=configuration)

    def cyclic_lag_state(self, force, order_sin=False):
        """Blade coordinates of an initial cyclic lag: blade ``k``
        deflected by ``force cos psi_k`` (``sin`` with ``order_sin``) at
        t = 0 (the force's deflection scaled: small forces are linear)."""
        dq = self.deflected(force) - self.trim_coordinates
        base = self.phases()
        weights = np.sin(base) if order_sin else np.cos(base)
        return [self.trim_coordinates + w * dq for w in weights]

    def phases(self):
        return self.coupling.phases.copy()

    def joint_gradient(self, basis):
        """The joint angle per column of ``basis`` (full coordinates of
        the reference blade, e.g. a :class:`rotorlag.rotor.system.
        BladeLinear`'s), by central differences about the trim."""
        ref = self.reference
        data, current = ref.mbs.systemData, exu.ConfigurationType.Current
        saved = data.GetODE2Coordinates(configuration=current)
        step = 1e-7
        out = np.empty(basis.shape[1])
        try:
            for j, column in enumerate(basis.T):
                angles = []
                for sign in (1.0, -1.0):
                    data.SetODE2Coordinates(list(
                        self.trim_coordinates + sign * step * column),
                        configuration=current)
                    angles.append(ref.root.angle(ref))
                out[j] = (angles[0] - angles[1]) / (2 * step)
        finally:
            data.SetODE2Coordinates(saved, configuration=current)
        return out

    def set_whirl(self, system, mode, joint_amplitude):
        """The initial state of a whirl: ``mode`` (a :class:`rotorlag.
        rotor.stability.RotorMode` of the multiblade ``system`` of this
        rotor's blade, e.g. the map's, :func:`rotorlag.rotor.amplitude.
        whirl_run`)
        at t = 0, scaled so that each blade's joint moves with
        ``joint_amplitude`` [rad] at the whirl's rotating-frame frequency
        ``|Omega - w|``: with the cyclic shapes ``v_c``, ``v_s`` that
        component's complex amplitude is ``J (v_c + i v_s) / 2`` (``J``
        the joint angle per blade coordinate); the other, at ``Omega +
        w``, is smaller and comes with it."""
        blade = system.blades[0]
        if blade.basis is None or blade.basis.shape[0] != self.block:
            raise ValueError("the whirl's blade is not this rotor's blade "
                             "(its basis has another size)")
        n, v, s = system.n, np.asarray(mode.shape), mode.eigenvalue
        names = [name for name, _, _ in multiblade_harmonics(self.n_blades)]
        cos, sin = (v[names.index(h) * n:(names.index(h) + 1) * n]
                    for h in ("1c", "1s"))
        if s.imag < 0:
            v, s = v.conj(), s.conjugate()
        gradient = self.joint_gradient(blade.basis)
        primary = abs(gradient @ (cos + 1j * sin)) / 2
        v = v * (joint_amplitude / primary)
        q = system.transformation(0.0) @ v.real
        q_t = (system.transformation(0.0) @ (s * v).real
               + self.rotor_speed * system.transformation(0.0, 1) @ v.real)
        blades = [self.trim_coordinates + blade.basis @ q[k * n:(k + 1) * n]
                  for k in range(self.n_blades)]
        rates = [blade.basis @ q_t[k * n:(k + 1) * n]
                 for k in range(self.n_blades)]
        self.set_state(blades, hub=q[-2:], hub_velocity=q_t[-2:],
                       blade_velocities=rates)

    # Integration -------------------------------------------------------
    def _tip(self, q):
        """(N,) tip-node lag and flap displacements from the trim."""
        lag, flap = np.empty(self.n_blades), np.empty(self.n_blades)
        i = 6 * (len(self.models[0].nodes) - 1)
        for k, off in enumerate(self.offsets):
            lag[k] = q[off + i + 1] - self.trim_coordinates[i + 1]
            flap[k] = q[off + i + 2] - self.trim_coordinates[i + 2]
        return lag, flap

    def _store(self, t):
        data = self.mbs.systemData
        q = np.asarray(data.GetODE2Coordinates())
        v = np.asarray(data.GetODE2Coordinates_t())
        lag, flap = self._tip(q)
        h = self.hub_index
        self.record.append((t, q[h], q[h + 1], v[h], v[h + 1], *lag, *flap))

    def _post_step(self, mbs, t):
        go = True
        for model in self.models:
            for hook in model.post_step_hooks:
                if hook(model, t) is False:
                    go = False
        if self.record is not None and t > self.record[-1][0]:
            self._store(t)
        return go

    def settings(self, end_time, step, spectral_radius=0.9,
                 tolerance=DYNAMIC_TOLERANCE, sparse=True):
        ss = exu.SimulationSettings()
        ss.solution.file.write = False
        ss.solution.sensors.writePeriod = 0.0
        ss.show.computationTime = False
        ss.show.statistics = False
        ti = ss.timeIntegration
        ti.endTime = float(end_time)
        ti.numberOfSteps = max(1, int(round(end_time / step)))
        ti.startTime = 0.0
        ti.generalizedAlpha.spectralRadius = spectral_radius
        ti.newton.relativeTolerance = tolerance
        ti.newton.absoluteTolerance = self.absolute_tolerance
        ti.verboseMode = 0
        ti.adaptiveStep = False
        ti.newton.useModifiedNewton = True
        ss.linearSolver.ignoreSingularJacobian = False
        if sparse:
            ss.linearSolver.solverType = exu.LinearSolverType.EigenSparse
        return ss

    def simulate(self, end_time, step=None, steps_per_revolution=200,
                 spectral_radius=0.9, tolerance=DYNAMIC_TOLERANCE,
                 sparse=True, initial_accelerations=True):
        """Integrate from the state set by :meth:`set_state` for
        ``end_time`` [s] (``step`` [s], default a revolution over
        ``steps_per_revolution``); returns a :class:`TimeDomainResult`.

        ``initial_accelerations``: Exudyn's initial accelerations
        (generalized-alpha's ``computeInitialAccelerations``). From a
        start away from the equilibrium (blades deflected) Newton's first
        step then fails (measured: Lin in vacuo, a cyclic 10 N tip force's
        deflection, 35 steps a revolution; it converges at 400): start
        such states with False, the accelerations zero, an error of the
        first step alone that the integrator's damping removes."""
        if step is None:
            step = 2 * math.pi / self.rotor_speed / steps_per_revolution
        ss = self.settings(end_time, step, spectral_radius, tolerance,
                           sparse)
        ss.timeIntegration.generalizedAlpha.computeInitialAccelerations = \
            bool(initial_accelerations)
        self.record = []
        self._store(0.0)
        start = time.perf_counter()
        for model in self.models:
            model.integrating = True
        try:
            with contextlib.ExitStack() as stack:
                for model in self.models:
                    stack.enter_context(model.loads.reused_jacobian())
                self.mbs.SolveDynamic(ss, showHints=False,
                                      showCausingItems=False)
        except exu.SolverError as err:
            raise exu.SolverError(
                f"rotor time integration failed at t = "
                f"{self.mbs.systemData.GetTime():.4g} s of {end_time:.4g} s "
                f"({err}), step {step:.3g} s") from None
        finally:
            for model in self.models:
                model.integrating = False
        wall = time.perf_counter() - start
        data = np.array(self.record)
        self.record = None
        n = self.n_blades
        t = data[:, 0]
        lag = data[:, 5:5 + n]
        psi = self.rotor_speed * t[:, None] + self.coupling.phases[None, :]
        cyclic = (2.0 / n) * np.stack([np.sum(lag * np.cos(psi), 1),
                                       np.sum(lag * np.sin(psi), 1)], -1)
        return TimeDomainResult(
            time=t, hub=data[:, 1:3], hub_velocity=data[:, 3:5], lag=lag,
            flap=data[:, 5 + n:5 + 2 * n], cyclic_lag=cyclic,
            rotor_speed=self.rotor_speed, step=float(step), wall_time=wall,
            info={"steps": len(t) - 1, "calls": dict(self.coupling.calls)})


# Identification ----------------------------------------------------------
def growth_rate(t, x, frequency=None, order=8, start=0.0, decimate=1):
    """The real part [1/s] of the pole of ``x(t)`` (after ``start`` [s])
    with the largest real part among those carrying at least 1 % of the
    largest amplitude; near ``frequency`` [rad/s] if given (the pole
    closest to it). Returns (pole, all poles, amplitudes)."""
    t, x = np.asarray(t), np.asarray(x)
    keep = t >= start
    t, x = t[keep][::decimate], x[keep][::decimate]
    s, amps = signal_poles(t, x, order)
    upper = s.imag > 0
    s, amps = s[upper], amps[upper]
    significant = amps >= 0.01 * amps.max()
    cand, cand_amps = s[significant], amps[significant]
    if frequency is not None:
        pole = cand[np.argmin(np.abs(cand.imag - frequency))]
    else:
        pole = cand[np.argmax(cand.real)]
    return pole, s, amps


def sinusoid(t, x, frequency):
    """The least-squares sinusoid ``c + A sin(w t + phi)`` of ``x(t)``,
    ``w`` refined from ``frequency`` [rad/s] (Gauss-Newton on all four):
    (A, w)."""
    t, x = np.asarray(t, float), np.asarray(x, float)

    def residual(p):
        return p[0] + p[1] * np.sin(p[3] * t) + p[2] * np.cos(p[3] * t) - x

    basis = np.column_stack([np.ones_like(t), np.sin(frequency * t),
                             np.cos(frequency * t)])
    start = np.linalg.lstsq(basis, x, rcond=None)[0]
    fit = scipy.optimize.least_squares(residual, [*start, frequency],
                                       x_scale="jac")
    return float(math.hypot(fit.x[1], fit.x[2])), float(abs(fit.x[3]))


def envelope_rate(t, x, start=0.0):
    """The slope [1/s] of the log of the peaks of |x| after ``start``
    (least squares): an exponential envelope's rate."""
    t, x = np.asarray(t), np.asarray(x)
    keep = t >= start
    t, x = t[keep], np.abs(x[keep] - np.mean(x[keep]))
    peaks = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    if len(peaks) < 3:
        raise ValueError("fewer than 3 peaks to fit an envelope")
    return float(np.polyfit(t[peaks], np.log(x[peaks]), 1)[0])


def time_domain_check(blade, config, support, rotor_speed, duration,
                      collective=0.0, aero=None, dampers_off=(),
                      kick=0.01, n_elements=9, steps_per_revolution=100,
                      dampers=None):
    """The rotor's time domain at ``rotor_speed`` [rad/s]: the hub kicked
    sideways at ``kick`` [m/s] from the trim, integrated for ``duration``
    [s], and the growth rate of the hub's lateral motion after a third of
    the record (the matrix pencil, order 24: the least-damped pole that
    carries at least 1 % of the signal). Returns a dict: ``omega_rad_s``,
    ``growth_rate_per_s``, ``frequency_rad_s``, the records (``time_s``,
    ``hub_m`` (n, 2), ``cyclic_lag_m`` (n, 2)) and ``wall_time_s``."""
    rotor = RotorTimeDomain(blade, config, support, rotor_speed, collective,
                            n_elements, aero, dampers_off=dampers_off,
                            dampers=dampers)
    rotor.set_state(hub_velocity=(0.0, kick))
    res = rotor.simulate(duration, steps_per_revolution=steps_per_revolution)
    pole, _, _ = growth_rate(res.time, res.hub[:, 1], order=24,
                             start=duration / 3, decimate=4)
    return {"omega_rad_s": float(rotor_speed),
            "growth_rate_per_s": float(pole.real),
            "frequency_rad_s": float(abs(pole.imag)),
            "time_s": res.time.tolist(), "hub_m": res.hub.tolist(),
            "cyclic_lag_m": res.cyclic_lag.tolist(),
            "wall_time_s": res.wall_time}
