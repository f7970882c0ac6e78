"""Amplitude-dependent ground resonance (rotorlag/rotor/amplitude.py): the
blades' joints replaced by their equivalent springs and dampers at the
whirl's joint amplitude, in the multiblade analysis (issue 24, item 2)."""
import dataclasses
import math

import numpy as np
import pytest

from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import stability_map
from rotorlag.rotor.resonance import rotor_resonance

THETA = math.radians(8.0)


@pytest.fixture(scope="module")
def support():
    return load_support("skid")


def test_linear_configuration_map_is_the_multiblade_analysis(
        blade, configs, support):
    """Lin has no joint: the map does not depend on the amplitude and is
    Coleman's largest real part at each speed (to round-off)."""
    speeds = [40.0, 46.0]
    m = stability_map(blade, configs["Lin"], support, speeds,
                      np.radians([0.05, 0.5]), THETA)
    coleman = rotor_resonance(blade, configs["Lin"], support, speeds, THETA)
    for i in range(2):
        assert m.max_real_part[i, 0] == m.max_real_part[i, 1]
        assert m.max_real_part[i, 0] == pytest.approx(
            coleman.max_real_part[i], rel=1e-9)


@pytest.fixture(scope="module")
def mod_map(blade, configs, support):
    return stability_map(blade, configs["Mod"], support, [36.0, 42.0],
                         np.radians([1e-4, 0.01, 0.03, 0.1, 0.3, 1.0]),
                         THETA)


def test_vanishing_amplitude_is_the_stuck_rotor(blade, configs, support,
                                                mod_map):
    """At 1e-4 deg every slider sticks (no friction damping, the stuck
    stiffness): the map is the multiblade analysis of Mod linearized with
    its sliders stuck (measured 0.24346 and 0.49715 /s: 1e-5)."""
    coleman = rotor_resonance(blade, configs["Mod"], support, [36.0, 42.0],
                              THETA)
    assert mod_map.max_real_part[:, 0] == pytest.approx(
        coleman.max_real_part, rel=1e-4)
    assert np.all(mod_map.damping[:, 0] == 0.0)
    assert mod_map.info["frequency_passes_max"] <= 5


def test_friction_makes_stability_amplitude_dependent(mod_map):
    """The default Mod on the skid gear at 8 deg (measured, a regression
    of the describing-function map; the time domain's checks are in
    tests/test_limit_cycle.py): at 36 rad/s unstable while the sliders
    stick, stable once they slide (a stable limit cycle at 0.01168 deg
    joint, 3.25 mm tip, in the body x mode), unstable again above
    0.05513 deg (body y: the slipping joint softens and tunes the lag to
    the body), bounded again at 0.2552 deg (the friction's loss
    stiffness rises once the spring's soft region is crossed) and
    unstable above 0.796 deg (it falls as 1/a). The cycles are the real
    part's roots, not the grid's interpolation (which put the first at
    0.0165 deg)."""
    cycles = mod_map.limit_cycles()
    at36 = [c for c in cycles if c["omega_rad_s"] == 36.0]
    assert [c["stable"] for c in at36] == [True, False, True, False]
    assert [c["mode"] for c in at36] == ["body x"] + ["body y"] * 3
    assert [c["joint_amplitude_deg"] for c in at36] == pytest.approx(
        [0.01168, 0.05513, 0.2552, 0.7958], rel=1e-3)
    assert at36[0]["amplitude_m"] == pytest.approx(0.003251, rel=1e-3)
    assert at36[0]["frequency_rad_s"] == pytest.approx(12.7616, rel=1e-4)
    at42 = [c for c in cycles if c["omega_rad_s"] == 42.0]
    assert [c["stable"] for c in at42] == [True]
    assert mod_map.to_dict()["limit_cycles"] == cycles


def test_limit_cycles_do_not_depend_on_the_grid(blade, configs, support,
                                                mod_map):
    """Another amplitude grid finds the same cycles (Brent's root to 1e-4
    of the log amplitude: 1e-3 is ample), and the map over tip amplitudes
    finds them at the same joint and tip amplitudes."""
    other = stability_map(blade, configs["Mod"], support, [36.0],
                          np.radians([0.004, 0.02, 0.05, 0.2]), THETA)
    first = [c for c in mod_map.limit_cycles() if c["omega_rad_s"] == 36.0]
    for a, b in zip(first, other.limit_cycles()):
        assert b["joint_amplitude_deg"] == pytest.approx(
            a["joint_amplitude_deg"], rel=1e-3)
    tips = stability_map(blade, configs["Mod"], support, [36.0], None, THETA,
                         tip_amplitudes=[0.002, 0.005, 0.01, 0.03])
    assert tips.by_tip and tips.to_dict()["amplitude_axis"] == "tip"
    for a, b in zip(first, tips.limit_cycles()):
        assert b["stable"] == a["stable"]
        assert b["joint_amplitude_deg"] == pytest.approx(
            a["joint_amplitude_deg"], rel=1e-3)
        assert b["amplitude_m"] == pytest.approx(a["amplitude_m"], rel=1e-3)


def test_limit_cycle_scales_with_the_friction(blade, configs, support):
    """Iwan sliders on a locally linear spring are homogeneous: slip
    torques times f give the same equivalent joint at f times the
    amplitude, so the stable cycle (in the spring's soft region) moves
    by f exactly (measured 1e-5; 1e-3 allows for the spring's centre
    shift)."""
    cycles = {}
    for f in (0.5, 2.0):
        config = configs["Mod"].friction_scaled(f)
        assert config.name == f"Mod friction x{f:g}"
        m = stability_map(blade, config, support, [36.0],
                          np.radians([0.002, 0.008, 0.03, 0.06]), THETA)
        cycles[f] = m.limit_cycles()[0]
    assert cycles[2.0]["joint_amplitude_deg"] == pytest.approx(
        4 * cycles[0.5]["joint_amplitude_deg"], rel=1e-3)
    assert cycles[2.0]["frequency_rad_s"] == pytest.approx(
        cycles[0.5]["frequency_rad_s"], rel=1e-4)
    with pytest.raises(Exception, match="no friction"):
        configs["Lin"].friction_scaled(2.0)


def test_equivalent_joint_is_the_rank_one_update(blade, configs):
    """The blade with the joint's spring k and damper c, as the rank-one
    update of the blade linearized at k = 0 (the map's), equals the blade
    relinearized with the joint's torque k phi + c phi': 1e-9 of the
    largest entry on the mass and stiffness (measured 1e-11); the damping
    and the airload parts hold numerically differentiated airload
    Jacobians, which differ by about 1e-7 between any two linearizations
    (measured 9e-8 on the damping): 1e-6."""
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.rotor.amplitude import _EquivalentBlade
    from rotorlag.rotor.blades import linearized_blade
    eq = _EquivalentBlade(blade, configs["Mod"], THETA, AeroSettings(), 9, 6)
    eq.at(40.0)
    k, c = 1.3e5, 850.0
    fast = eq.with_joint(k, c)
    lin = eq.linearizer
    roots = [lin.model.root, lin.vacuum.root]
    for r in roots:
        r.torque.damper += c
    try:
        with roots[0].linear_joint(k), roots[1].linear_joint(k):
            slow = linearized_blade(lin.model, lin.vacuum, lin.n_modes,
                                    eq.tangent)
    finally:
        for r in roots:
            r.torque.damper -= c
    for name, tol in (("stiffness", 1e-9), ("damping", 1e-6), ("mass", 1e-9),
                      ("force_stiffness", 1e-6), ("force_damping", 1e-6)):
        a, b = getattr(fast, name), getattr(slow, name)
        assert np.abs(a - b).max() <= tol * np.abs(b).max(), name


def test_reduced_blade_follows_a_slipping_joint(blade, configs):
    """The map's reduced blade (the stuck blade's basis and the static
    deflection under a joint torque) has the full model's lag eigenvalue (the joint
    receptance's, :class:`rotorlag.analysis.backbone.LagSystem`) at every
    joint stiffness from stuck to free (measured 3e-5 at most:
    1e-4); the stuck basis alone puts it 3 % high at 95 kN m/rad and 48 %
    at 0 (asserted > 1 %: the case this test exists for)."""
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.rotor.amplitude import _EquivalentBlade
    eq = _EquivalentBlade(blade, configs["Mod"], THETA, AeroSettings(), 9, 6)
    eq.at(36.0)
    stuck = eq.equivalent(1e-7, 20.0).k_eq
    s = complex(0.0, 23.0)
    for k in (stuck, 9.5e4, 3e4, 1.0):
        s = eq.lag.eigen(k, 0.0, s)[0]
        reduced = eq.with_joint(k, 0.0)
        assert abs(_nearest(reduced, s) - s) <= 1e-4 * abs(s)
        if k < 1e5:
            old = slice(0, reduced.mass.shape[0] - 1)
            alone = dataclasses.replace(
                reduced, mass=reduced.mass[old, old],
                damping=reduced.damping[old, old],
                stiffness=reduced.stiffness[old, old])
            assert abs(_nearest(alone, s) - s) > 1e-2 * abs(s)


def _nearest(blade_linear, s):
    """The eigenvalue of a single blade's ``M s^2 + D s + K`` nearest
    ``s``."""
    m, d, k = (blade_linear.mass, blade_linear.damping,
               blade_linear.stiffness)
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(m, k), -np.linalg.solve(m, d)]])
    values = np.linalg.eigvals(a)
    return values[np.argmin(np.abs(values - s))]


def test_resonance_command_map(capsys):
    """``rotorlag resonance --joint-amplitudes``: the map's JSON with the
    limit cycles (the same numbers as the library's at 36 rad/s), and the
    combinations it refuses."""
    import json

    from rotorlag.cli import main
    assert main(["resonance", "--support", "skid", "--config", "Mod",
                 "--omega", "36", "--joint-amplitudes",
                 "0.0001,0.01,0.03,0.1,0.3,1", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["max_real_part_per_s"][0]) == 6
    assert [c["stable"] for c in data["limit_cycles"]] == [True, False,
                                                           True, False]
    assert data["limit_cycles"][1]["joint_amplitude_deg"] == pytest.approx(
        0.05513, rel=1e-3)
    for bad, said in ((["--method", "floquet"], "isotropic"),
                      (["--amplitudes", "0.01"], "not both"),
                      (["--time-domain", "2"], "--disturbance"),
                      (["--disturbance", "0.01"], "--disturbance")):
        assert main(["resonance", "--support", "skid", "--config", "Mod",
                     "--omega", "36", "--joint-amplitudes", "0.1"]
                    + bad) == 2
        assert said in capsys.readouterr().err
    assert main(["resonance", "--support", "skid", "--omega", "36",
                 "--disturbance", "0.01"]) == 2
    assert "only with the map" in capsys.readouterr().err


def test_resonance_command_time_domain_in_tip_terms(capsys, tmp_path):
    """``--amplitudes`` with ``--disturbance`` in metres: the rotor starts
    with the given tip lead (the joint amplitude whose single-blade lag
    mode has it, to the conversion's 1e-4), the run is reported in tip
    and joint terms and drawn on the tip-axis figure; a joint-sized
    disturbance in metres is refused."""
    import json

    from rotorlag.cli import main
    figure = tmp_path / "map.png"
    assert main(["resonance", "--support", "skid", "--config", "Mod",
                 "--omega", "36", "--amplitudes", "0.002,0.005,0.01",
                 "--time-domain", "1", "--disturbance", "0.005", "--json",
                 "--plot", str(figure)]) == 0
    data = json.loads(capsys.readouterr().out)
    (run,) = data["time_domain"]
    assert run["start_amplitude_m"] == pytest.approx(0.005, rel=1e-3)
    column = data["amplitude_m"][0].index(0.005)
    assert run["start_joint_amplitude_deg"] == pytest.approx(
        data["joint_amplitude_deg"][0][column], rel=1e-3)
    assert len(run["amplitude_m"]) == len(run["joint_amplitude_deg"]) == 2
    assert figure.stat().st_size > 0
    assert main(["resonance", "--support", "skid", "--config", "Mod",
                 "--omega", "36", "--amplitudes", "0.005", "--time-domain",
                 "1", "--disturbance", "2"]) == 2
    assert "up to 0.5 m" in capsys.readouterr().err
