"""The energy balance (rotorlag.model.energy): each energy against an independent
expression, conservation of the undamped blade, and the residual of a
release test."""
import dataclasses
import math

import numpy as np
import pytest

import exudyn as exu

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import load_configurations
from rotorlag.model.dynamics import simulate
from rotorlag.model.energy import ENERGIES, EnergyBalance
from rotorlag.physics.friction import LinearSpring, NonlinearSpring
from rotorlag.model.blade_model import BladeModel
from rotorlag.analysis.release import release_test
from rotorlag.model.build import build_model

CURRENT = exu.ConfigurationType.Current
INITIAL = exu.ConfigurationType.Initial


@pytest.fixture(scope="module")
def undamped():
    blade = default_blade()
    return blade.replace(damping=dataclasses.replace(blade.damping,
                                                     ratio=0.0))


@pytest.mark.parametrize("spring", [NonlinearSpring(2.8e4, 1.5e6, 0.0105,
                                                    0.0039),
                                    NonlinearSpring(2.8e4, 1.5e6, 0.0105),
                                    LinearSpring(2.8e4)])
def test_spring_energy_is_the_torque_integral(spring):
    # dE/dphi = M(phi) (central differences, exact for the piecewise
    # polynomials up to round-off; the grid steps over the stiffness jumps
    # of width 0)
    phi = np.linspace(-0.03, 0.03, 600)
    h = 1e-8
    slope = (spring.energy(phi + h) - spring.energy(phi - h)) / (2 * h)
    assert np.allclose(slope, spring.torque(phi), rtol=1e-6, atol=1e-3)
    assert spring.energy(0.0) == 0.0


@pytest.mark.validation(
    reference='Clapeyron, U = F d / 2',
    quantity='strain energy of the default blade',
    tolerance='1e-4')
def test_strain_energy_is_half_force_times_displacement():
    # Clapeyron: a linear elastic structure under a load F stores
    # U = F . d / 2; 1 N at the tip keeps the cantilever linear (1e-5)
    model = BladeModel(default_blade(), rotor_speed=0.0)
    model.set_tip_force([0.0, 1.0, 1.0])
    model.solve_static()
    d = model.tip_displacement()
    u = EnergyBalance(model).strain_energy()
    assert u == pytest.approx(0.5 * (d[1] + d[2]), rel=1e-4)


@pytest.mark.validation(
    reference='Clapeyron, U = F d / 2',
    quantity='strain energy of a blade on a pitch link, twisted',
    tolerance='1e-4',
    achieved='3e-7')
def test_strain_energy_with_a_pitch_link_is_half_force_times_displacement():
    # Clapeyron on a blade with a soft pitch link (1000 N m/rad): 1 N of
    # flap force applied 0.5 m off the blade axis (the load marker moved
    # chordwise) also twists the blade and turns the pitch housing; the
    # work F . d / 2 of the load point equals the stored energy only with
    # the pitch link's 1/2 k theta^2 in it (8 % of it here; measured
    # 3e-7)
    k = 1000.0
    model = BladeModel(default_blade().replace(pitch_link_stiffness=k),
                       rotor_speed=0.0)
    model.mbs.SetMarkerParameter(model.tip_marker, "localPosition",
                                 [0.21, 0.5, 0.0])
    model.mbs.Assemble()
    start = model.tip_position(exu.ConfigurationType.Reference)
    model.set_tip_force([0.0, 0.0, 1.0])
    model.solve_static()
    d = model.tip_position() - start
    u = EnergyBalance(model).strain_energy()
    link = 0.5 * k * model.pitch_link_angle()**2
    assert link > 0.05 * u
    assert u == pytest.approx(0.5 * d[2], rel=1e-4)


def _set_state(model, q, q_t):
    for config in (CURRENT, INITIAL):
        model.mbs.systemData.SetODE2Coordinates(q, configuration=config)
        model.mbs.systemData.SetODE2Coordinates_t(q_t, configuration=config)


def test_kinetic_energy_against_exudyn_mass_matrix():
    # T = 1/2 q_t^T M(q) q_t with Exudyn's own mass matrix of the rigid
    # bodies, at a bent and twisted state with random velocities
    model = BladeModel(default_blade(), collective=math.radians(10))
    model.solve_static()
    rng = np.random.default_rng(1)
    n = 6 * len(model.nodes)
    q = np.array(model.mbs.systemData.GetODE2Coordinates())
    q[:n] += 0.05 * rng.standard_normal(n)
    q_t = np.zeros_like(q)
    q_t[:n] = rng.standard_normal(n)
    _set_state(model, q, q_t)
    mass = model.jacobians()[0]
    expected = 0.5 * q_t[:n] @ mass @ q_t[:n]
    assert EnergyBalance(model).energies()["kinetic"] == pytest.approx(
        expected, rel=1e-10)


def test_centrifugal_potential_gradient_is_the_rotating_frame_force():
    # -dV/dq equals the generalized rotating-frame force at rest (the
    # constant centrifugal force and stiffness plus the rotation-dependent
    # user-function part), by central differences at a perturbed state
    model = BladeModel(default_blade(), collective=math.radians(10))
    model.solve_static()
    n = 6 * len(model.nodes)
    rng = np.random.default_rng(2)
    q0 = np.array(model.mbs.systemData.GetODE2Coordinates())
    q0[:n] += 0.05 * rng.standard_normal(n)
    stiffness, _, force = model._rotating_frame_matrices(model.rotor_speed)
    expected = (force - stiffness @ q0[:n]
                + model.rotating_loads.forces(q0[:n], np.zeros(n)))
    balance = EnergyBalance(model)
    h = 1e-6
    gradient = np.zeros(n)
    for j in range(n):
        values = []
        for sign in (1, -1):
            q = q0.copy()
            q[j] += sign * h
            _set_state(model, q, np.zeros_like(q))
            values.append(balance.energies()["centrifugal"])
        gradient[j] = (values[0] - values[1]) / (2 * h)
    # differences of V ~ 2e5 J: round-off 1e-10 * 2e5 / 1e-6 ~ 0.02 N
    assert np.allclose(-gradient, expected, rtol=1e-5, atol=0.1)


@pytest.mark.parametrize("name", ["Lin", "ModNoFrict", "Mod"])
@pytest.mark.validation(
    reference='Jacobi integral of the rotating frame',
    quantity='energy drift over a release (Lin, ModNoFrict, Mod)',
    tolerance='1e-3',
    achieved='7e-6 to 9e-5')
def test_undamped_blade_conserves_the_jacobi_integral(undamped, name):
    # No airloads, no structural damping, spectral radius 1 (no numerical
    # dissipation): the energy lost is the friction work only; residual
    # measured 7e-6 (Lin) and 9e-5 (Mod, ModNoFrict) of the largest kinetic
    # energy at 300 steps a lag period; bound 1e-3
    model = build_model(undamped, load_configurations()[name], None,
                                              math.radians(10), 9)
    model.solve_static()
    model.set_tip_force([0.0, 300.0, 0.0])
    model.solve_static()
    model.set_tip_force([0.0, 0.0, 0.0])
    balance = EnergyBalance(model)
    balance.record()
    model.post_step_hooks.append(balance.record)
    simulate(model, 0.5, 0.25 / 300, spectral_radius=1.0, tolerance=1e-8)
    a = balance.arrays()
    assert a["kinetic"].max() > 1.0                     # it moved
    assert np.max(np.abs(a["residual"])) < 1e-3 * a["kinetic"].max()
    if name == "Mod":
        assert a["friction"][-1] > 0.1 * a["kinetic"].max()
    else:
        assert a["friction"][-1] == 0.0


def test_release_energy_residual_is_small_and_second_order():
    # With airloads, structural damping, friction and spectral radius 0.9
    # the residual is the integrator's dissipation plus the trapezoidal
    # error of the work integrals: measured 0.08 % of the initial energy
    # at 200 steps a period (Mod 14 deg, 150 N), falling ~4x per halving
    config = load_configurations()["Mod"]
    runs = [release_test(default_blade(), config, math.radians(14), 150.0,
                         periods=1.5, steps_per_period=n) for n in (100, 200)]
    coarse, fine = (r.energy_balance for r in runs)
    assert abs(fine["residual_share"]) < 0.005
    assert abs(fine["residual_j"]) < abs(coarse["residual_j"]) / 2.5
    d = fine["dissipated_j"]
    assert d["friction"] > 0 and d["structural_damping"] > 0
    assert d["aerodynamic"] > 0                          # lag damping
    # the share is friction over all three (REGRESSION PIN of the numbers,
    # measured at 1e3359d: 1.6247, 0.11356, 0.19951 J, share 0.83844; 1e-3:
    # rounding moves friction results by 1e-4)
    assert fine["friction_share_of_dissipation"] == pytest.approx(
        d["friction"] / sum(d.values()), rel=1e-12)
    assert fine["friction_share_of_dissipation"] == pytest.approx(
        0.83844, rel=1e-3)
    assert d["friction"] == pytest.approx(1.6247, rel=1e-3)
    # the balance's friction work is the one the release test reports
    assert d["friction"] == pytest.approx(runs[1].friction_work[-1],
                                          rel=1e-9)


def test_energies_of_the_records_equal_the_direct_ones(undamped):
    # along a time integration the balance keeps the states and computes
    # the energies after the run, all steps at once, the strain energy
    # from Exudyn's sensors and the joint energy from the root's committed
    # states: the same numbers as asking at each step (up to the order of
    # the sums); blade with a tension-centre offset and a pitch link, so the
    # axial springs and the pitch link are in it
    t = undamped.structure
    blade = undamped.replace(structure=dataclasses.replace(
        t, tc_offset=np.full_like(t.r, 0.005)), pitch_link_stiffness=11145.0)
    model = build_model(blade, load_configurations()["Mod"], None,
                        math.radians(10), 9)
    assert model.tension_springs and model.pitch_link is not None
    model.solve_static()
    model.set_tip_force([0.0, 300.0, 0.0])
    model.solve_static()
    model.set_tip_force([0.0, 0.0, 0.0])
    balance = EnergyBalance(model)
    direct = []

    def both(model, t):
        balance.record(model, t)
        direct.append(balance.energies())
    balance.record()
    direct.append(balance.energies())
    model.post_step_hooks.append(both)
    simulate(model, 0.1, 0.25 / 100)
    a = balance.arrays()
    assert len(a["time"]) == len(direct) > 30
    assert np.ptp(a["joint"]) > 0 and np.ptp(a["kinetic"]) > 0
    for name in ENERGIES:
        expected = np.array([d[name] for d in direct])
        assert np.allclose(a[name], expected, rtol=1e-12, atol=0), name
