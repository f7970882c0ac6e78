"""Exudyn model of the rotating elastic blade in the hub frame.

The blade is a chain of two-node geometrically exact 3D beams
(``ObjectBeamGeometricallyExact`` on ``NodeRigidBodyRxyz`` nodes: xyz
Tait-Bryan angles, the first one the pitch about the span axis, so the
parametrization is singular only at 90 deg of bending slope; additive
coordinates keep the numerical Jacobians of user functions exact, which
Lie-group nodes do not: see docs/exudyn-notes.md) that
carry the stiffness of :mod:`rotorlag.physics.discretize`; its inertia is lumped in
``ObjectRigidBody`` items on the nodes. One ``ObjectGenericODE2`` adds the
inertial loads of the rotating hub frame (:mod:`rotorlag.physics.rotating`): the
linear centrifugal force, centrifugal stiffness and Coriolis damping of the
nodal masses as constant matrices, and the rotation-dependent terms
(propeller moment, gyroscopic and offset-mass loads) through a force user
function; with airloads, the same user function adds them (one Exudyn
call per residual). The same item carries the structural damping
``beta K0``, K0 the bending and torsion stiffness of the unloaded beams
(Exudyn 1.13.6 ignores the beam section's damping matrix).

Node ``i`` has the reference position ``(r_i, 0, 0)`` and the reference
rotation ``collective + twist(r_i)`` about x: collective is applied at the
pitch bearing, and the whole modelled blade, root flexure included, lies
outboard of it, so its principal axes pitch with the blade.

The root is a separate strategy object (:class:`ClampedRoot` here; the root
attachment model adds its own) so it can be swapped. It is held by the
model's *mount*: the ground, or, where the blade has a pitch-link
stiffness, a pitch housing that turns about the pitch axis at the pitch
bearing against the control system's torsional spring.
"""
from __future__ import annotations

import numpy as np

import exudyn as exu
from exudyn.itemInterface import (LoadForceVector, MarkerBodyPosition,
                                  MarkerBodyRigid, NodeRigidBodyRxyz,
                                  ObjectBeamGeometricallyExact,
                                  ObjectConnectorSpringDamper,
                                  ObjectConnectorTorsionalSpringDamper,
                                  ObjectGenericODE2, ObjectGround,
                                  ObjectJointRevoluteZ, ObjectRigidBody,
                                  SensorBody, SensorObject)

from userfunctions import RotatingFrameLoads
from userfunctions.aero import AeroLoads
from userfunctions.batched import SummedLoads

from rotorlag.errors import BladeDataError, InputError
from rotorlag.inputs.airfoil import make_segments
from rotorlag.model.roots import ClampedRoot
from rotorlag.physics.aero import prandtl_tip_loss
from rotorlag.physics.frames import (blade_axis, matrix_to_tait_bryan,
                                    section_angle, section_frame)
from rotorlag.physics.rotating import (point_mass_matrices,
                                       second_moment_from_inertia)

exu.config.printToConsole = False

#: Newton tolerance of static solves (relative); see docs/convergence.md.
STATIC_TOLERANCE = 1e-6
#: Share of an element's axial stiffness its beam keeps where the tension
#: centre is off the beam line (the rest is the tension-centre spring).
TENSION_RESIDUAL = 1e-6
#: Mass [kg] and inertia [kg m^2] of the pitch housing (the mount with a
#: pitch link): small against the blade's (pitch inertia about 0.1 kg m^2),
#: enough for a regular mass matrix.
HOUSING_MASS = 1e-3
HOUSING_INERTIA = 1e-5

#: The most flexible elements a model takes.
MAX_ELEMENTS = 200


def check_elements(n_elements, option="n_elements"):
    """1 to :data:`MAX_ELEMENTS` flexible elements."""
    if not (isinstance(n_elements, int) and not isinstance(n_elements, bool)
            and 1 <= n_elements <= MAX_ELEMENTS):
        raise InputError.of(option, n_elements,
                            f"expected 1 to {MAX_ELEMENTS} flexible elements "
                            f"(the linearization's dense eigenproblem grows "
                            f"as (6 n)^3: 40 elements take about 0.3 s a "
                            f"speed, 200 about 11 s)")


def residual_floor(mesh):
    """The Newton residual's round-off floor [N], and so the absolute
    tolerance of every solve (at least 1e-6 N).

    Each beam element's forces carry a relative round-off of machine
    epsilon times its stiffest term, the axial or shear stiffness ``S``;
    over ``n`` elements the residual cannot be brought below about
    ``eps S n``. The default blade (EA 2e9 N) sits far below 1e-6 N, which
    is converged against its loads of 1e2-1e5 N; decks with near-rigid
    directions (ElastoDyn-derived BModes decks write EA ~ 1e16 N) sit at
    1-100 N, where an absolute 1e-6 N could never be met, at rest least of
    all (no load to be relative to). Measured floors of the NREL 5MW and
    IEA 3.4 MW decks: 0.2-0.7 and up to 49 ``eps S`` (80 elements, at
    speed); docs/convergence.md.
    """
    stiffest = max(float(np.max(mesh.sections[name])) for name in
                   ("axial_stiffness", "shear_flap_stiffness",
                    "shear_edge_stiffness"))
    return max(1e-6, np.finfo(float).eps * stiffest * mesh.n_elements)


#: Largest node rotation [rad] and displacement [share of the radius] of
#: an accepted static solution (:meth:`BladeModel.try_static`).
MAX_STATIC_ROTATION = 1.0
MAX_STATIC_DISPLACEMENT = 0.5


def _simulation_settings(absolute_tolerance, tolerance=STATIC_TOLERANCE):
    ss = exu.SimulationSettings()
    ss.solution.file.write = False
    ss.solution.sensors.writePeriod = 0.0      # every step (strain sensors)
    ss.show.computationTime = False
    ss.show.statistics = False
    ss.staticSolver.verboseMode = 0
    ss.staticSolver.newton.relativeTolerance = tolerance
    ss.staticSolver.newton.absoluteTolerance = absolute_tolerance
    ss.staticSolver.newton.maxIterations = 60   # stick-slip switches need more
    ss.staticSolver.adaptiveStep = False
    ss.linearSolver.ignoreSingularJacobian = False
    return ss


class BladeModel:
    """The blade assembled in Exudyn at one rotor speed and collective.

    Parameters
    ----------
    blade : rotorlag.inputs.blade.Blade
    rotor_speed : float
        Omega [rad/s]; default the blade's nominal speed.
    collective : float
        Collective pitch at the pitch bearing [rad].
    n_elements : int
        Number of flexible beam elements (default 9, as the paper).
    root : root strategy
        Default :class:`ClampedRoot`.
    aero : rotorlag.physics.aero.AeroSettings, optional
        Blade-element airloads (uniform inflow, see :meth:`set_inflow`);
        default none (in vacuo).
    load_radius : float, optional
        Radius [m] of the point where :meth:`set_tip_force` applies its
        force (a mesh node is put there); default the blade tip.
    mbs : exudyn MainSystem, optional
        Build the blade into this system (shared with other blades, as
        the rotor of :mod:`rotorlag.rotor.time_domain` does) instead of
        one of its own; its coordinates are then a block starting at
        :attr:`coordinate_offset`. The owner of a shared system sets its
        post-step function (calling each model's ``_post_step``) and
        solves it; ``solve_static`` of one model would solve them all.

    Attributes
    ----------
    mbs : exudyn MainSystem
    nodes : list of node indices, root first
    mesh : rotorlag.physics.discretize.Discretization
    """

    def __init__(self, blade, rotor_speed=None, collective=0.0, n_elements=9,
                 root=None, load_radius=None, aero=None, mbs=None):
        if rotor_speed is None:
            rotor_speed = blade.rotor_speed if blade.rotor_speed else 0.0
        end = blade.tip.start if blade.tip is not None else blade.radius
        if load_radius is not None and not blade.root < load_radius <= end:
            raise InputError(f"load_radius = {load_radius:g} m: must lie on "
                             f"the flexible blade ({blade.root:g} to {end:g} "
                             f"m)", "load_radius")
        check_elements(n_elements)
        if load_radius is not None and load_radius < end:
            blade = blade.replace(mesh_stations=blade.mesh_stations
                                  + (float(load_radius),))
        self.load_radius = load_radius
        self.blade = blade
        self.rotor_speed = float(rotor_speed)
        self.collective = float(collective)
        self.root = root if root is not None else ClampedRoot()
        self.mesh = self.root.discretize(blade, n_elements)
        self.section_angles = section_angle(collective, self.mesh.twist)
        if mbs is None:
            self.system_container = exu.SystemContainer()
            self.mbs = self.system_container.AddSystem()
        else:
            self.system_container, self.mbs = None, mbs
        self.absolute_tolerance = residual_floor(self.mesh)
        self.settings = _simulation_settings(self.absolute_tolerance)
        self._add_nodes_and_beams()
        self._add_bodies()
        self._add_tension_springs()
        self._add_strain_sensors()
        self._add_tip_load()
        self.post_step_hooks = []
        self.integrating = False        # inside a time integration
        self.mbs.SetPostStepUserFunction(self._post_step)
        self.mount = self._add_mount()
        self.root_joint = self.root.attach(self)
        self.mbs.Assemble()
        self._add_rotating_frame()
        self.aero = aero
        self.airloads = None
        if aero is not None:
            self._add_airloads(aero)
        self.mbs.Assemble()
        self.solved = False

    # Assembly --------------------------------------------------------
    @property
    def coordinate_offset(self):
        """Index of the blade's first ODE2 coordinate in its (assembled)
        system: 0 unless the system is shared."""
        return self.mbs.GetNodeODE2Index(self.nodes[0])

    def _own(self, vector):
        """The blade nodes' ``6 n`` entries of a system vector."""
        start = self.coordinate_offset
        return np.asarray(vector)[start:start + 6 * len(self.nodes)]

    @property
    def reference_positions(self):
        """Node reference positions in the hub frame (n, 3) [m]: along the
        (preconed) blade axis, on the elastic axis where it is offset
        (``mesh.axis_offset``, chordwise in each section frame)."""
        axis = self.mesh.radii[:, None] * blade_axis(self.blade.precone)
        e = self.mesh.axis_offset
        if e is None or not np.any(e):
            return axis
        frames = section_frame(self.blade.precone, self.section_angles)
        return axis + frames[:, :, 1] * e[:, None]

    def axis_offset(self, i):
        """Chordwise offset of node ``i`` from the reference axis [m]."""
        e = self.mesh.axis_offset
        return 0.0 if e is None else float(e[i])

    def section_frame(self, i):
        """Reference section frame of node ``i`` in the hub frame."""
        return section_frame(self.blade.precone, self.section_angles[i])

    @property
    def reference_rotations(self):
        """Node reference Tait-Bryan angles (n, 3) [rad]."""
        return matrix_to_tait_bryan(section_frame(self.blade.precone,
                                                  self.section_angles))

    def _add_nodes_and_beams(self):
        mbs, mesh = self.mbs, self.mesh
        self.nodes = [mbs.AddNode(NodeRigidBodyRxyz(
            referenceCoordinates=list(p) + list(v)))
            for p, v in zip(self.reference_positions,
                            self.reference_rotations)]
        s = mesh.sections
        self.beams = []
        arm = self.tension_arm
        for e, length in enumerate(mesh.lengths):
            axial, edge = s["axial_stiffness"][e], s["edge_stiffness"][e]
            if arm[e] != 0.0:
                # the axial stiffness acts at the tension centre (a spring,
                # _add_tension_springs); about the shear centre it adds
                # EA d^2 to the edgewise stiffness, which the table's holds
                if edge <= axial * arm[e]**2:
                    a, b = mesh.radii[e], mesh.radii[e + 1]
                    raise BladeDataError(
                        f"{self.blade.source}: column 'edge_stff' = "
                        f"{edge:g} N m^2 (r = {a:g}-{b:g} m) is not more "
                        f"than axial_stff * (tc_offst - sc_offst)^2 = "
                        f"{axial:g} * {arm[e]:g}^2 = {axial * arm[e]**2:g}"
                        f" N m^2: the edgewise stiffness about the shear "
                        f"centre includes the tension centre's share")
                edge = edge - axial * arm[e]**2
                axial = TENSION_RESIDUAL * axial
            section = exu.BeamSection()
            section.stiffnessMatrix = np.diag([
                axial, s["shear_edge_stiffness"][e],
                s["shear_flap_stiffness"][e], s["torsion_stiffness"][e],
                s["flap_stiffness"][e], edge])
            section.massPerLength = 0.0        # inertia is lumped at nodes
            section.inertia = np.zeros((3, 3))
            self.beams.append(mbs.AddObject(ObjectBeamGeometricallyExact(
                nodeNumbers=[self.nodes[e], self.nodes[e + 1]],
                length=float(length), sectionData=section)))

    @property
    def tension_arm(self):
        """(n_elements,) chordwise distance of the tension centre ahead of
        the shear centre (the beam line) of each element [m]."""
        s = self.mesh.sections
        return np.asarray(s["tc_offset"]) - np.asarray(s["sc_offset"])

    def _add_tension_springs(self):
        """Where the tension centre lies off the beam line, the element's
        axial stiffness EA is an axial spring ``EA / L`` between the
        tension-centre points of its two nodal bodies: its tension acts
        there (the extension-bending coupling, geometrically exact), and a
        rotation of the sections stretches it by the arm (the ``EA d^2``
        bending stiffness about the shear centre)."""
        self.tension_springs = []
        arm = self.tension_arm
        for e in np.flatnonzero(arm):
            markers, points = [], []
            for i in (e, e + 1):
                local = [0.0, float(arm[e]), 0.0]
                markers.append(self.mbs.AddMarker(MarkerBodyPosition(
                    bodyNumber=self.bodies[i], localPosition=local)))
                points.append(self.reference_positions[i]
                              + self.section_frame(i) @ local)
            length = float(np.linalg.norm(points[1] - points[0]))
            stiffness = float(self.mesh.sections["axial_stiffness"][e]
                              * (1 - TENSION_RESIDUAL) / length)
            self.tension_springs.append((self.mbs.AddObject(
                ObjectConnectorSpringDamper(
                    markerNumbers=markers, referenceLength=length,
                    stiffness=stiffness, damping=0.0)), stiffness, length))

    def _add_strain_sensors(self):
        """Sensors of the section force and moment of every beam (at its
        centre, where Exudyn's element is integrated) and of the length of
        every tension spring, stored inside Exudyn at every step (sensor
        write period 0): the strain energy along a time integration without
        a Python call per element and step
        (:meth:`rotorlag.model.energy.EnergyBalance.arrays`)."""
        out = exu.OutputVariableType
        stored = {"writeToFile": False, "storeInternal": True}

        def beam_sensor(beam, kind):
            return self.mbs.AddSensor(SensorBody(
                bodyNumber=beam, localPosition=[0.0, 0.0, 0.0],
                outputVariableType=kind, **stored))
        self.strain_sensors = {
            "force": [beam_sensor(b, out.ForceLocal) for b in self.beams],
            "torque": [beam_sensor(b, out.TorqueLocal) for b in self.beams],
            "distance": [self.mbs.AddSensor(SensorObject(
                objectNumber=spring, outputVariableType=out.Distance,
                **stored)) for spring, _, _ in self.tension_springs],
            "pitch_link": []}

    def _add_mount(self):
        """The body the root is held by (its frame is the hub frame at
        rest): the ground, or with a pitch-link stiffness k a pitch housing
        on a revolute joint about the pitch axis at the pitch bearing and a
        torsional spring k about it (zero at the commanded collective), the
        control system's compliance in series with the blade's torsion."""
        mbs = self.mbs
        ground = mbs.AddObject(ObjectGround(referencePosition=[0, 0, 0]))
        self.pitch_link = None
        k = self.blade.pitch_link_stiffness
        if k is None:
            return ground
        node = mbs.AddNode(NodeRigidBodyRxyz(referenceCoordinates=[0.0] * 6))
        housing = mbs.AddObject(ObjectRigidBody(
            nodeNumber=node, mass=HOUSING_MASS,
            inertia=[HOUSING_INERTIA] * 3 + [0.0] * 3))
        # z along the pitch (preconed blade) axis
        axis_z = section_frame(self.blade.precone, 0.0) @ np.array(
            [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        bearing = self.blade.pitch_bearing * blade_axis(self.blade.precone)
        markers = [mbs.AddMarker(MarkerBodyRigid(
            bodyNumber=body, localHT=exu.HT(rotation=axis_z,
                                            translation=bearing)))
            for body in (ground, housing)]
        mbs.AddObject(ObjectJointRevoluteZ(markerNumbers=markers))
        self.pitch_link = mbs.AddObject(ObjectConnectorTorsionalSpringDamper(
            markerNumbers=markers, stiffness=float(k), damping=0.0))
        self.strain_sensors["pitch_link"] = [mbs.AddSensor(SensorObject(
            objectNumber=self.pitch_link,
            outputVariableType=exu.OutputVariableType.Rotation,
            writeToFile=False, storeInternal=True))]
        return housing

    def pitch_link_angle(self):
        """Rotation of the pitch housing against the pitch link [rad]
        (nose up positive), 0 without a pitch link."""
        if self.pitch_link is None:
            return 0.0
        return float(self.mbs.GetObjectOutput(
            self.pitch_link, exu.OutputVariableType.Rotation))

    def _add_bodies(self):
        mesh = self.mesh
        self.bodies = []
        for node, m, chi, j in zip(self.nodes, mesh.mass, mesh.first_moment,
                                   mesh.inertia):
            com = chi / m if m > 0 else np.zeros(3)
            self.bodies.append(self.mbs.AddObject(ObjectRigidBody(
                nodeNumber=node, mass=float(m), centerOfMass=list(com),
                inertia=[j[0, 0], j[1, 1], j[2, 2], j[1, 2], j[0, 2],
                         j[0, 1]])))

    def _add_tip_load(self):
        """A force at the blade tip (on the rigid tip body), or at the node
        at ``load_radius``; zero until set."""
        if self.load_radius is None:
            i, arm = -1, self.blade.radius - self.mesh.radii[-1]
            self.load_point = self.blade.radius
        else:
            i = int(np.argmin(np.abs(self.mesh.radii - self.load_radius)))
            arm = 0.0
            self.load_point = float(self.mesh.radii[i])
        # the load point on the reference axis (the node is on the elastic
        # axis)
        self.tip_marker = self.mbs.AddMarker(MarkerBodyPosition(
            bodyNumber=self.bodies[i],
            localPosition=[arm, -self.axis_offset(i), 0.0]))
        self.tip_load = self.mbs.AddLoad(LoadForceVector(
            markerNumber=self.tip_marker, loadVector=[0.0, 0.0, 0.0]))
        self.tip_force = np.zeros(3)

    def set_tip_force(self, force):
        """Force at the load point (the tip unless ``load_radius`` was
        given) in hub coordinates (x, y lead, z flap) [N]."""
        self.tip_force = np.array([float(f) for f in force])
        self.mbs.SetLoadParameter(self.tip_load, "loadVector",
                                  list(self.tip_force))
        self.root.loads_changed(self)

    def tip_position(self, configuration=exu.ConfigurationType.Current):
        """Position of the load point (the tip by default) in the hub frame
        [m]."""
        return np.asarray(self.mbs.GetMarkerOutput(
            self.tip_marker, exu.OutputVariableType.Position,
            configuration=configuration))

    def tip_displacement(self, configuration=exu.ConfigurationType.Current):
        """Displacement of the load point (the tip by default) from the
        undeformed (preconed) blade [m]."""
        return self.tip_position(configuration) - self.load_point * \
            blade_axis(self.blade.precone)

    def _bending_torsion_stiffness(self):
        """Bending and torsion stiffness of the unloaded beams on the node
        coordinates, the basis of the structural damping.

        Axial and shear stiffness are left out: they are penalty-like (EA,
        GA ~ 1e9 N) and a damping matrix fixed in the reference orientation
        would turn them into huge spurious damping as soon as the blade
        twists or bends statically.
        """
        sections = []
        for beam in self.beams:
            section = self.mbs.GetObjectParameter(beam, "sectionData")
            sections.append(section)
            soft = exu.BeamSection()
            soft.SetDictionary(section.GetDictionary())
            k = np.array(section.stiffnessMatrix)
            k[0, 0] = k[1, 1] = k[2, 2] = 1.0
            soft.stiffnessMatrix = k
            self.mbs.SetObjectParameter(beam, "sectionData", soft)
        for spring, _, _ in self.tension_springs:     # axial: left out too
            self.mbs.SetObjectParameter(spring, "stiffness", 0.0)
        self.mbs.Assemble()
        stiffness = self.jacobians()[1]
        for beam, section in zip(self.beams, sections):
            self.mbs.SetObjectParameter(beam, "sectionData", section)
        for spring, k, _ in self.tension_springs:
            self.mbs.SetObjectParameter(spring, "stiffness", k)
        self.mbs.Assemble()
        own = slice(self.coordinate_offset,
                    self.coordinate_offset + 6 * len(self.nodes))
        return stiffness[own, own]

    def _rotating_frame_matrices(self, rotor_speed):
        """Constant stiffness, damping and force of the hub-frame terms of
        the nodal masses, with the structural damping added."""
        n = 6 * len(self.nodes)
        stiffness = np.zeros((n, n))
        damping = self.structural_damping.copy()
        force = np.zeros(n)
        k3, d3, f3 = point_mass_matrices(self.mesh.mass,
                                         self.reference_positions, rotor_speed)
        translation = np.concatenate([np.arange(6 * i, 6 * i + 3)
                                      for i in range(len(self.nodes))])
        stiffness[np.ix_(translation, translation)] = k3
        damping[np.ix_(translation, translation)] += d3
        force[translation] = f3
        return stiffness, damping, force

    def _add_rotating_frame(self):
        n = 6 * len(self.nodes)
        beta = self.blade.damping.beta
        self.structural_damping = (beta * self._bending_torsion_stiffness()
                                   if beta > 0 else np.zeros((n, n)))
        stiffness, damping, force = self._rotating_frame_matrices(
            self.rotor_speed)
        self.rotating_loads = RotatingFrameLoads(
            self.reference_positions, self.reference_rotations,
            self.mesh.first_moment,
            second_moment_from_inertia(self.mesh.inertia), self.rotor_speed)
        self.rotating_frame = self.mbs.AddObject(ObjectGenericODE2(
            nodeNumbers=self.nodes, stiffnessMatrix=stiffness,
            dampingMatrix=damping, forceVector=force, forceUserFunction=self.rotating_loads,
            jacobianUserFunction=self.rotating_loads.jacobian))
        #: the user function of the rotating frame's ObjectGenericODE2
        self.loads = self.rotating_loads

    def _add_airloads(self, settings):
        segments = make_segments(self.blade, settings)
        radii = self.mesh.radii
        last = len(radii) - 1
        on_tip = segments.r > radii[-1]
        element = np.clip(np.searchsorted(radii, segments.r) - 1, 0, last - 1)
        xi = (segments.r - radii[element]) / (radii[element + 1]
                                              - radii[element])
        node_a = np.where(on_tip, last, element)
        node_b = np.where(on_tip, last, element + 1)
        xi = np.where(on_tip, 0.0, xi)
        offset = np.zeros((len(segments.r), 3))
        offset[on_tip, 0] = segments.r[on_tip] - radii[-1]
        if self.mesh.axis_offset is not None:
            # the segments' reference points lie on the reference axis, the
            # nodes on the elastic axis
            e = self.mesh.axis_offset
            offset[:, 1] = -np.where(on_tip, e[-1], (1 - xi) * e[element]
                                     + xi * e[np.minimum(element + 1, last)])
        angles = self.section_angles
        reference = np.where(on_tip, angles[-1],
                             (1 - xi) * angles[element]
                             + xi * angles[np.minimum(element + 1, last)])
        chord_angle = self.collective + segments.twist - reference
        self.segments = segments
        self.airloads = AeroLoads(
            self.reference_positions, self.reference_rotations, segments,
            node_a, node_b, xi, offset, chord_angle, self.rotor_speed,
            settings.density)
        # one user function for the rotating-frame loads and the airloads
        self.loads = loads = SummedLoads(self.rotating_loads, self.airloads)
        self.mbs.SetObjectParameter(self.rotating_frame, "forceUserFunction",
                                    loads)
        self.mbs.SetObjectParameter(self.rotating_frame,
                                    "jacobianUserFunction", loads.jacobian)
        self.set_inflow(0.0)

    def set_inflow(self, inflow_ratio):
        """Uniform induced inflow ratio lambda = v_i / (Omega R) [-] (down
        positive); also sets the Prandtl tip loss if it is on."""
        self.inflow_ratio = float(inflow_ratio)
        if self.airloads is None:
            return
        self.airloads.inflow = (self.inflow_ratio * self.rotor_speed
                                * self.blade.radius)
        if self.aero.tip_loss:
            self.airloads.lift_factor = prandtl_tip_loss(
                self.segments.r, self.blade.radius,
                self.blade.number_of_blades, self.inflow_ratio)

    def rotor_airloads(self):
        """Airloads at the current state: per-segment forces (hub frame)
        and positions, and the thrust [N] and shaft torque [N m] of one
        blade (the torque the rotor needs: drag opposes rotation)."""
        q = self._own(self.mbs.systemData.GetODE2Coordinates())
        q_t = self._own(self.mbs.systemData.GetODE2Coordinates_t())
        force, moment, position = self.airloads.segment_loads(q, q_t)
        torque = -np.sum(position[:, 0] * force[:, 1]
                         - position[:, 1] * force[:, 0])
        return {"force": force, "moment": moment, "position": position,
                "thrust": float(force[:, 2].sum()), "torque": float(torque)}

    def set_rotor_speed(self, rotor_speed):
        """Change Omega [rad/s] of the assembled model (state is kept)."""
        stiffness, damping, force = self._rotating_frame_matrices(rotor_speed)
        for name, value in [("stiffnessMatrix", stiffness),
                            ("dampingMatrix", damping),
                            ("forceVector", force)]:
            self.mbs.SetObjectParameter(self.rotating_frame, name, value)
        self.rotating_loads.rotor_speed = float(rotor_speed)
        self.rotor_speed = float(rotor_speed)
        if self.airloads is not None:
            self.airloads.rotor_speed = float(rotor_speed)
            self.set_inflow(self.inflow_ratio)
        self.root.loads_changed(self)

    def _post_step(self, mbs, t):
        """Exudyn's post-step function: after every converged static or time
        step, the hooks (friction commit, inflow update, recorders) run in
        order. A hook that returns False ends the time integration after
        this step (Exudyn stops when the post-step function returns False)."""
        go = True
        for hook in self.post_step_hooks:
            if hook(self, t) is False:
                go = False
        return go

    # Solution ----------------------------------------------------------
    def solve_static(self, first_step=0.25, min_step=1.0 / 256):
        """Static equilibrium; becomes the initial state (for linearizing).

        From the unstretched blade Newton's tangent lacks the tension
        stiffening, so a soft in-plane blade looks unstable in lag and
        Newton wanders. The first solve therefore ramps Omega^2 up in steps
        (``first_step`` of the final value, halved on failure down to
        ``min_step``), each starting from the last equilibrium; later solves
        (after :meth:`set_rotor_speed` or a load change) start from the
        current equilibrium and ramp only if that fails.
        """
        target = self.rotor_speed
        done, step = 0.0, first_step
        if self.solved or target == 0.0:
            done = 1.0 if self.try_static() else 0.0
        try:
            while done < 1.0:
                trial = min(1.0, done + step)
                self.set_rotor_speed(target * np.sqrt(trial))
                if self.try_static():
                    done = trial
                else:
                    step *= 0.5
                    if step < min_step:
                        newton = self.settings.staticSolver.newton
                        raise exu.SolverError(
                            f"static equilibrium not found at "
                            f"{target * np.sqrt(trial):.4g} rad/s (reached "
                            f"{target * np.sqrt(done):.4g} rad/s; Newton "
                            f"relative tolerance {newton.relativeTolerance:g}"
                            f", {newton.maxIterations} iterations: a "
                            f"tolerance below round-off also ends here)")
        finally:
            if self.rotor_speed != target:
                self.set_rotor_speed(target)
        self.solved = True

    def try_static(self):
        """One Newton solve from the current state; restores it on failure.

        A converged solution with a node turned by more than
        :data:`MAX_STATIC_ROTATION` from its reference, or moved by more
        than :data:`MAX_STATIC_DISPLACEMENT` of the blade radius, is a
        failure too: a branch Newton jumped to from a far start (measured:
        a blade of 5.5 m with GJ 4.5e3 N m^2, trimmed at 10 deg from
        rest, converged folded back by 4 m with the tip twisted by -122
        deg), not the equilibrium of a rotor blade."""
        saved = self.mbs.systemData.GetODE2Coordinates(
            configuration=exu.ConfigurationType.Initial)
        root_state = self.root.state()
        try:
            with self.loads.reused_jacobian("solve"):
                self.mbs.SolveStatic(self.settings, updateInitialValues=True,
                                     showHints=False, showCausingItems=False)
            q = self.node_coordinates()
            if not (np.abs(q[:, 3:]).max() > MAX_STATIC_ROTATION
                    or np.linalg.norm(q[:, :3], axis=1).max()
                    > MAX_STATIC_DISPLACEMENT * self.blade.radius):
                return True
        except exu.SolverError:
            pass
        # Newton failed or jumped: back to where it started (the root's
        # commit of a rejected solution undone too)
        for configuration in (exu.ConfigurationType.Initial,
                              exu.ConfigurationType.Current):
            self.mbs.systemData.SetODE2Coordinates(
                saved, configuration=configuration)
        self.root.restore(root_state)
        return False

    def jacobians(self):
        """Mass, stiffness, damping and constraint Jacobian at the current
        initial state: ``M q'' + D q' + K q + C^T lambda = ...``.

        Load derivatives and velocity derivatives are included
        (``computeLoadsJacobian=2``).
        """
        solver = exu.MainSolverStatic()
        solver.InitializeSolver(self.mbs, self.settings)
        n2 = solver.GetODE2size()
        nae = solver.GetAEsize()
        solver.ComputeMassMatrix(self.mbs)
        mass = solver.GetSystemMassMatrix()[:n2, :n2].copy()
        solver.ComputeJacobianODE2RHS(self.mbs, scalarFactor_ODE2=-1.0,
                                      scalarFactor_ODE2_t=0.0,
                                      scalarFactor_ODE1=0.0,
                                      computeLoadsJacobian=2)
        stiffness = solver.GetSystemJacobian()[:n2, :n2].copy()
        solver.ComputeJacobianODE2RHS(self.mbs, scalarFactor_ODE2=0.0,
                                      scalarFactor_ODE2_t=-1.0,
                                      scalarFactor_ODE1=0.0,
                                      computeLoadsJacobian=2)
        damping = solver.GetSystemJacobian()[:n2, :n2].copy()
        solver.ComputeJacobianAE(self.mbs, scalarFactor_ODE2=1.0,
                                 scalarFactor_ODE2_t=0.0,
                                 scalarFactor_ODE1=0.0, velocityLevel=False)
        constraints = solver.GetSystemJacobian()[n2:n2 + nae, :n2].copy()
        return mass, stiffness, damping, constraints

    def node_coordinates(self, configuration=exu.ConfigurationType.Initial):
        """Node coordinates (n, 6) of the initial state (the last static
        solution; ``configuration`` another): displacement [m] and
        Tait-Bryan angles relative to the reference [rad]."""
        q = self.mbs.systemData.GetODE2Coordinates(
            configuration=configuration)
        return self._own(q).reshape(-1, 6)
