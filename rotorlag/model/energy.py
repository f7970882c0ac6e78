"""Energy balance of a blade model in the rotating (hub) frame.

In a frame rotating at constant Omega the conserved quantity of the
undamped, unloaded blade is the Jacobi integral

    E = T + U + V + J

with ``T`` the kinetic energy relative to the hub frame, ``U`` the strain
energy of the beams, ``V = -1/2 int |Omega x p|^2 dm`` the centrifugal
potential, and ``J`` the energy stored in the root attachment (joint spring
and the springs of the Iwan sliders). Coriolis and gyroscopic loads do no
work. Then

    E(t) - E(0) = W_aero - W_damping - W_friction + residual

``W_aero`` the work of the airloads on the blade, ``W_damping`` the work
dissipated by the structural damping, ``W_friction`` by the sliders; the
residual is what the time integrator adds (negative: numerical
dissipation of generalized-alpha with spectral radius < 1) plus the
quadrature error of the work integrals (trapezoidal over the steps).

``W_aero`` is split into the work of the steady airloads of a reference
state (the trim), ``F0 . (q - q(0))``, a reversible exchange with the
centrifugal and strain energy as the blade swings about its equilibrium,
and the rest, the work of the airload perturbation (negative: the
aerodynamic damping).

Each part is computed from the state, not from Exudyn internals:

- ``T`` of each nodal rigid body: ``1/2 m v^2 + v . R (w x chi) + 1/2 w^T J w``
  (node velocity v, body angular velocity w, first moment chi, inertia J
  about the node);
- ``U`` of each beam element from its section forces and moments at the
  element centre (Exudyn's element is integrated at one point):
  ``1/2 L (N^T C^-1 N + M^T D^-1 M)``, exact for the diagonal sections;
  plus ``1/2 k (l - l0)^2`` of each tension-centre spring and ``1/2 k_p
  theta_p^2`` of the pitch link (its rotation theta_p);
- ``V`` of each body: ``-1/2 (m |Om x x|^2 + 2 (Om x x) . (Om x R chi) +
  W^T J W)``, ``W = R^T Omega``;
- ``J``: the spring's potential ``int M dphi`` plus ``1/2 k_i (phi - z_i)^2``.
"""
from __future__ import annotations

import numpy as np

import exudyn as exu

from rotorlag.physics.frames import tait_bryan_local_g, tait_bryan_to_matrix
from rotorlag.physics.rotating import apply, cross

#: Energies (state functions) and works (integrals) of a balance, in the
#: order of :meth:`EnergyBalance.arrays`.
ENERGIES = ("kinetic", "strain", "centrifugal", "joint")
WORKS = ("aero", "damping", "friction", "aero_steady", "aero_perturbation")


class EnergyBalance:
    """Records the energy balance of ``model`` along a time integration:
    call :meth:`record` after every accepted step (it is a post-step hook)
    and once before the first step.

    ``steady_state`` (ODE2 coordinates, default the current state) is the
    reference state of the steady airloads (at rest).
    """

    def __init__(self, model, steady_state=None):
        self.model = model
        mesh = model.mesh
        self.mass = np.asarray(mesh.mass, float)
        self.first_moment = np.asarray(mesh.first_moment, float)
        self.inertia = np.asarray(mesh.inertia, float)
        self.n = 6 * len(model.nodes)
        self.reference_positions = model.reference_positions
        self.reference_rotations = model.reference_rotations
        self.compliance = np.array([1.0 / np.diag(model.mbs.GetObjectParameter(
            beam, "sectionData").stiffnessMatrix) for beam in model.beams])
        self.lengths = np.asarray(mesh.lengths, float)
        q, _ = self._state()
        q0 = q if steady_state is None else np.asarray(steady_state)[:self.n]
        self.steady_airload = (model.airloads.forces(q0, np.zeros(self.n))
                               if model.airloads is not None
                               else np.zeros(self.n))
        self.history_start = model.root.history_length()
        self.rows = []

    def _state(self):
        data = self.model.mbs.systemData
        q = np.asarray(data.GetODE2Coordinates())[:self.n]
        q_t = np.asarray(data.GetODE2Coordinates_t())[:self.n]
        return q, q_t

    def energies(self, state=None):
        """Kinetic, strain, centrifugal and joint energy [J] now (``state``:
        the ODE2 coordinates and velocities, default read from Exudyn)."""
        q, q_t = self._state() if state is None else state
        kinetic, centrifugal = self.rigid_body_energies(q, q_t)
        return {"kinetic": float(kinetic), "strain": self.strain_energy(),
                "centrifugal": float(centrifugal),
                "joint": self.joint_energy()}

    def rigid_body_energies(self, q, q_t):
        """Kinetic energy and centrifugal potential [J] at states ``q,
        q_t`` of shape (..., 6 n)."""
        shape = q.shape[:-1]
        nodes = q.reshape(shape + (-1, 6))
        rates = q_t.reshape(shape + (-1, 6))
        angles = self.reference_rotations + nodes[..., 3:]
        rotation = tait_bryan_to_matrix(angles)
        omega = apply(tait_bryan_local_g(angles), rates[..., 3:])
        v = rates[..., :3]
        kinetic = np.sum(0.5 * self.mass * np.sum(v * v, -1)
                         + np.sum(v * apply(rotation, cross(
                             omega, self.first_moment)), -1)
                         + 0.5 * np.sum(omega * apply(self.inertia, omega),
                                        -1), -1)
        shaft = np.array([0.0, 0.0, self.model.rotor_speed])
        x = self.reference_positions + nodes[..., :3]
        om_x = cross(shaft, x)
        om_chi = cross(shaft, apply(rotation, self.first_moment))
        w = shaft @ rotation                     # rows: R^T Omega
        centrifugal = -0.5 * np.sum(
            self.mass * np.sum(om_x * om_x, -1)
            + 2 * np.sum(om_x * om_chi, -1)
            + np.sum(w * apply(self.inertia, w), -1), -1)
        return kinetic, centrifugal

    def strain_energy(self):
        """Strain energy of the beam elements and tension springs [J]
        now."""
        mbs, out = self.model.mbs, exu.OutputVariableType
        loads = np.array([
            [*mbs.GetObjectOutputBody(beam, out.ForceLocal, [0.0, 0.0, 0.0]),
             *mbs.GetObjectOutputBody(beam, out.TorqueLocal, [0.0, 0.0, 0.0])]
            for beam in self.model.beams])
        distance = np.array([mbs.GetObjectOutput(spring, out.Distance)
                             for spring, _, _ in self.model.tension_springs])
        pitch = np.array([self.model.pitch_link_angle()])
        return float(self._strain_energies(loads[None], distance[None],
                                           pitch)[0])

    def _strain_energies(self, loads, distance, pitch):
        """Strain energies [J] from section loads (n, beams, 6), spring
        lengths (n, springs) and pitch-link rotations (n,)."""
        beams = 0.5 * np.sum(loads**2 * self.compliance, axis=2) @ self.lengths
        for j, (_, k, length) in enumerate(self.model.tension_springs):
            beams = beams + 0.5 * k * (distance[:, j] - length)**2
        k_pitch = self.model.blade.pitch_link_stiffness
        if k_pitch is not None:
            beams = beams + 0.5 * k_pitch * pitch**2
        return beams

    def _recorded_strain(self, times):
        """Strain energies at ``times``, steps of the last time integration,
        from the model's strain sensors."""
        mbs, sensors = self.model.mbs, self.model.strain_sensors
        data = {kind: [np.asarray(mbs.GetSensorStoredData(s))
                       for s in numbers] for kind, numbers in sensors.items()}
        time = data["force"][0][:, 0]
        loads = np.stack([np.hstack([f[:, 1:], m[:, 1:]]) for f, m in
                          zip(data["force"], data["torque"])], axis=1)
        distance = np.array([d[:, 1] for d in data["distance"]]).T \
            .reshape(len(time), -1)
        pitch = (data["pitch_link"][0][:, 1] if data["pitch_link"]
                 else np.zeros(len(time)))
        return _at(times, time, self._strain_energies(loads, distance, pitch),
                   "strain")

    def _recorded_joint(self, times):
        """Joint energies at ``times``, from the root's committed states
        since this balance began (zero without a free joint)."""
        root = self.model.root
        if not root.free_joint:
            return np.zeros(len(times))
        rec = root.records(self.history_start)
        if not rec:                   # nothing committed: none recorded
            return _at(times, [], [], "joint")
        return _at(times, rec["time"],
                   root.joint_energies(rec["angle"], rec["sliders"]), "joint")

    def joint_energy(self):
        """Energy in the joint spring and the slider springs [J]."""
        return self.model.root.joint_energy(self.model)

    def friction_work(self):
        return float(self.model.root.friction_work().sum())

    def record(self, model=None, t=0.0):
        """Append the state now (a post-step hook; also once before the
        first step). :meth:`arrays` computes the energies and powers from
        the records, all steps at once. Inside a time integration
        (``model.integrating``) it also takes the strain and joint energies
        of the same steps from the model's strain sensors and the root's
        committed states (the same numbers, without Python calls into
        Exudyn per element and step); outside they are asked of Exudyn
        now."""
        q, q_t = self._state()
        airloads = self.model.airloads
        aero = (airloads.forces_at(q, q_t) if airloads is not None
                else np.zeros(self.n))
        if self.model.integrating:
            strain = joint = np.nan
        else:
            strain, joint = self.strain_energy(), self.joint_energy()
        self.rows.append((float(t), q, q_t, aero, self.friction_work(),
                          strain, joint))

    def _columns(self):
        """Time, ODE2 coordinates and velocities, airloads, friction work,
        strain and joint energy of the records as arrays (the energies left
        to the sensors filled in)."""
        t, q, q_t, aero, friction, strain, joint = (
            np.array(column) for column in zip(*self.rows))
        pending = np.isnan(strain)
        if pending.any():
            strain[pending] = self._recorded_strain(t[pending])
            joint[pending] = self._recorded_joint(t[pending])
            self.rows = [row[:5] + (u, j) for row, u, j in
                         zip(self.rows, strain, joint)]
        return t, q, q_t, aero, friction, strain, joint

    def arrays(self):
        """Time, energies, works (cumulative from the first record) and the
        residual, as a dict of arrays."""
        t, q, q_t, aero_force, friction, strain, joint = self._columns()
        kinetic, centrifugal = self.rigid_body_energies(q, q_t)
        out = {"time": t, "kinetic": kinetic, "strain": strain,
               "centrifugal": centrifugal, "joint": joint}
        aero = np.sum(aero_force * q_t, axis=1)
        damping = np.sum((q_t @ self.model.structural_damping) * q_t, axis=1)
        steady = q @ self.steady_airload
        for name, p in (("aero", aero), ("damping", damping)):
            out[name] = np.concatenate(
                [[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))])
        out["friction"] = friction - friction[0]
        out["aero_steady"] = steady - steady[0]
        out["aero_perturbation"] = out["aero"] - out["aero_steady"]
        total = sum(out[name] for name in ENERGIES)
        out["total"] = total
        out["residual"] = (total - total[0] - out["aero"] + out["damping"]
                           + out["friction"])
        return out

    def summary(self, reference=None, arrays=None):
        """Change of each energy and each work over the record [J]; the
        energy dissipated by friction, structural damping and airloads
        (minus the perturbation work) and the friction share of it; the
        residual at the end and its largest magnitude, and as shares of
        ``reference`` [J] (e.g. the energy put into the initial
        deflection). ``arrays``: those of :meth:`arrays`, if at hand."""
        a = self.arrays() if arrays is None else arrays
        out = {f"{name}_change_j": float(a[name][-1] - a[name][0])
               for name in ENERGIES}
        out.update({f"{name}_work_j": float(a[name][-1]) for name in WORKS})
        out["total_change_j"] = float(a["total"][-1] - a["total"][0])
        dissipated = {"friction": out["friction_work_j"],
                      "structural_damping": out["damping_work_j"],
                      "aerodynamic": -out["aero_perturbation_work_j"]}
        out["dissipated_j"] = dissipated
        total = sum(dissipated.values())
        out["friction_share_of_dissipation"] = (
            dissipated["friction"] / total if total > 0 else None)
        out["residual_j"] = float(a["residual"][-1])
        out["max_abs_residual_j"] = float(np.max(np.abs(a["residual"])))
        if reference:
            out["reference_j"] = float(reference)
            out["residual_share"] = out["residual_j"] / reference
            out["max_abs_residual_share"] = (out["max_abs_residual_j"]
                                             / reference)
        return out


def _at(times, source_times, values, name):
    """``values`` at ``times`` (exactly those of ``source_times``; the
    last entry where a time repeats)."""
    index = {t: i for i, t in enumerate(source_times)}
    missing = [t for t in times if t not in index]
    if missing:
        raise RuntimeError(
            f"energy balance: no {name} energy recorded at t = "
            f"{missing[0]:.6g} s ({len(missing)} steps): its rows come from "
            f"an earlier time integration (call arrays() after each)")
    return values[[index[t] for t in times]]
