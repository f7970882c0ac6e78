"""The elastic blade of a configuration, linearized about its hover trim
(or its static equilibrium in vacuo) and reduced to a few modes, as the
:class:`rotorlag.rotor.system.BladeLinear` of the rotor on its support.

The blade's linearization (:meth:`rotorlag.model.blade_model.BladeModel.
jacobians`) is on its full coordinates ``q`` with constraints ``C q = 0``.
The hub coupling needs, in those coordinates,

- ``T`` (``q`` per unit in-plane translation of the blade frame): every
  rigid-body node moved by it, so ``T^T M T`` is the blade's mass and
  ``T^T M`` the first moment per coordinate;
- the airload Jacobians alone, ``K_a = K - K_vac`` and ``D_a = D - D_vac``,
  with ``K_vac``, ``D_vac`` of the same model without airloads at the same
  state: the hub's velocity changes the air velocity of every section
  as a rigid translation does (``D_a T``), and the airload perturbation's
  in-plane resultant ``T^T (K_a q + D_a q')`` acts on the hub.

The blade is projected on its lowest undamped modes at that state (their
names, lag1, flap1, ..., are those of the single-blade analyses) plus one
Krylov vector per mode, ``K^-1 D phi``, that the Coriolis, structural and
aerodynamic damping move them by (:meth:`rotorlag.physics.linear.
LinearSystem.reduced`), orthogonalized against the modes in the mass
metric and named ``residual``.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import scipy.linalg

import exudyn as exu

from rotorlag.analysis.trim import hover_trim
from rotorlag.errors import InputError
from rotorlag.model.build import build_model
from rotorlag.physics.linear import classify, label_modes, motion_shares
from rotorlag.rotor.system import BladeLinear

#: Blade modes kept by default (lag1, flap1, flap2, lag2, torsion1 and the
#: next, on the default blade).
N_MODES = 6


def linearized_blade(model, vacuum=None, n_modes=N_MODES, like=None):
    """The :class:`BladeLinear` of an assembled, trimmed (or statically
    solved) model; ``vacuum``: the same model without airloads (for the
    airload Jacobians; None: the model has none). ``like``: another
    blade's :class:`BladeLinear` whose basis (and names) to project on,
    so that blades which differ in their damping only (an inoperative
    damper) have the same coordinates."""
    m, k, d, c = model.jacobians()
    size = m.shape[0]
    t = translation_of(model, size)
    if vacuum is not None:
        initial = exu.ConfigurationType.Initial
        vacuum.mbs.systemData.SetODE2Coordinates(
            model.mbs.systemData.GetODE2Coordinates(configuration=initial),
            configuration=initial)
        _, k_vac, d_vac, _ = vacuum.jacobians()
        k_a, d_a = k - k_vac, d - d_vac
    else:
        k_a = d_a = np.zeros_like(k)
    if like is not None:
        full, names = like.basis, like.names
    else:
        full, names = _basis(model, m, k, d, c, n_modes)
    return BladeLinear(
        mass=full.T @ m @ full, damping=full.T @ d @ full,
        stiffness=full.T @ k @ full,
        first_moment=t.T @ m @ full,
        blade_mass=float((t.T @ m @ t)[0, 0]),
        names=names, kinds=[n.rstrip("0123456789") for n in names],
        hub_velocity_load=full.T @ d_a @ t,
        force_stiffness=t.T @ k_a @ full,
        force_damping=t.T @ d_a @ full,
        force_hub_velocity=t.T @ d_a @ t, basis=full)


def _basis(model, m, k, d, c, n_modes):
    """The reduction basis (full coordinates) and the names of its
    columns: the lowest ``n_modes`` undamped modes on the independent
    coordinates and one Krylov vector each (module docstring)."""
    null = scipy.linalg.null_space(c) if c.size else np.eye(m.shape[0])
    mz, kz, dz = (null.T @ x @ null for x in (m, k, d))
    sym_m = 0.5 * (mz + mz.T)
    _, phi = scipy.linalg.eigh(0.5 * (kz + kz.T), sym_m,
                               subset_by_index=[0, n_modes - 1])
    n_node = 6 * len(model.nodes)
    names = label_modes(classify(motion_shares(
        (null @ phi)[:n_node], model.mesh.mass, model.mesh.inertia,
        len(model.nodes))))
    krylov = np.linalg.solve(kz, dz @ phi)
    krylov -= phi @ (phi.T @ sym_m @ krylov)
    krylov, _ = np.linalg.qr(krylov)
    names = names + [f"residual{i + 1}" for i in range(n_modes)]
    return null @ np.hstack([phi, krylov]), names


def translation_of(model, size):
    """``T`` (``size`` coordinates, 2): the in-plane translation (x
    radial, y lead) of every rigid-body node."""
    mbs = model.mbs
    t = np.zeros((size, 2))
    for i in range(mbs.systemData.NumberOfNodes()):
        if mbs.GetNode(i)["nodeType"] == "RigidBodyRxyz":
            j = mbs.GetNodeODE2Index(i)
            t[j, 0] = t[j + 1, 1] = 1.0
    return t


class Linearizer:
    """The :class:`BladeLinear` of ``config`` on ``blade`` at
    ``collective`` [rad] at any rotor speed (:meth:`at`), trimmed in hover
    with ``aero`` (:class:`rotorlag.physics.aero.AeroSettings`; None: in
    vacuo, about the static equilibrium). One model (and one without
    airloads) serves every speed: :meth:`at` sets the speed and trims from
    the last speed's state."""

    def __init__(self, blade, config, collective, aero=None, n_elements=9,
                 n_modes=N_MODES):
        self.blade, self.collective, self.n_modes = blade, collective, n_modes
        self.aero = aero
        self.model = build_model(blade, config, None, collective, n_elements,
                                 aero=aero)
        self.vacuum = (build_model(blade, config, None, collective,
                                   n_elements) if aero is not None else None)

    def at(self, rotor_speed, like=None):
        """The blade at ``rotor_speed`` [rad/s] (``like``: the basis of
        another blade, :func:`linearized_blade`)."""
        model = self.model
        model.set_rotor_speed(rotor_speed)
        if self.vacuum is not None:
            self.vacuum.set_rotor_speed(rotor_speed)
        if self.aero is None:
            model.solve_static()
        else:
            hover_trim(self.blade, self.collective, model=model)
        return linearized_blade(model, self.vacuum, self.n_modes, like)


def elastic_blade(blade, config, rotor_speed, collective, aero=None,
                  n_elements=9, n_modes=N_MODES):
    """The :class:`BladeLinear` of ``config`` on ``blade`` at
    ``rotor_speed`` [rad/s] and ``collective`` [rad] (:class:`Linearizer`
    at one speed)."""
    return Linearizer(blade, config, collective, aero, n_elements,
                      n_modes).at(rotor_speed)


def blade_configurations(config, n_blades, dampers_off=(), dampers=None):
    """The configuration of each of ``n_blades`` blades: ``config``, with
    the lag damper off on the blades numbered (1..N) in ``dampers_off``,
    or each blade's damper [N m s/rad] from ``dampers`` (N values; a joint
    configuration's attachment), for rotors whose blades differ."""
    off = tuple(int(k) for k in dampers_off)
    for k in off:
        if not 1 <= k <= n_blades:
            raise InputError.of("dampers_off", k, f"blade numbers run from "
                                f"1 to {n_blades}")
    if off and dampers is not None:
        raise InputError.of("dampers", list(dampers), "give dampers_off or "
                            "dampers, not both")
    if off and not (config.has_joint and config.rom.damper > 0):
        raise InputError.of("dampers_off", list(off),
                            f"configuration '{config.name}' has no lag "
                            f"damper to switch off")
    if dampers is None:
        return [dataclasses.replace(config, damper=False) if k + 1 in off
                else config for k in range(n_blades)]
    values = [float(c) for c in dampers]
    if len(values) != n_blades or not all(c >= 0 for c in values):
        raise InputError.of("dampers", values, f"needs {n_blades} values, "
                            f"zero or positive [N m s/rad]")
    if not config.has_joint:
        raise InputError.of("dampers", values, f"configuration "
                            f"'{config.name}' has no lag joint")
    return [dataclasses.replace(config, damper=True, rom=dataclasses.replace(
        config.rom, damper=c)) for c in values]
