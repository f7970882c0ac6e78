"""Named configurations: the shipped five, user files, Lin2 matching."""
import math
import textwrap

import numpy as np

import pytest

from rotorlag.blade import BladeDataError, default_blade
from rotorlag.configurations import (NAMES, get_configuration, lin2_factor,
                                     load_configurations)
from rotorlag.friction import LinearSpring, NonlinearSpring
from rotorlag.modal import modal_analysis


@pytest.fixture(scope="module")
def configs():
    return load_configurations()


def test_shipped_configurations(configs):
    assert set(NAMES) <= set(configs)
    assert configs["Lin"].attachment() is None
    mod = configs["Mod"].attachment()
    assert isinstance(mod.spring, NonlinearSpring) and mod.friction.n == 2
    nofrict = configs["ModNoFrict"].attachment()
    assert nofrict.friction is None and nofrict.spring == mod.spring
    linstiff = configs["ModLinStiff"].attachment()
    assert linstiff.spring == LinearSpring(mod.spring.k_soft)
    assert linstiff.friction == mod.friction
    # slip torques mu N lever at the 123.9 kN centrifugal force at the pivot:
    # the calibrated 146 and 268 N m (rom_reference.csv)
    assert mod.slip_torques(123868.0) == pytest.approx([146.1, 268.5],
                                                       rel=2e-3)


def test_lin2_matches_mod_release_frequency(configs):
    blade = default_blade()
    lin2 = configs["Lin2"]
    factor = lin2_factor(lin2, blade)
    assert 0 < factor < 1
    collective = lin2.match_collective
    assert math.degrees(collective) == pytest.approx(14.0)
    # Lin2's linearized lag frequency about the trim equals the frequency
    # identified from Mod's release test at 14 deg and 150 N
    from rotorlag.configurations import lag_mode, lin2_target
    assert lin2.match_force == 150.0
    f2 = lag_mode(lin2, blade, collective)["frequency_hz"]
    assert f2 == pytest.approx(lin2_target(lin2, blade), rel=1e-3)
    # the softening is confined to the root: outboard unchanged
    soft = lin2.prepare_blade(blade).structure
    outboard = soft.r > 0.75
    assert (soft.edge_stiffness[outboard]
            == blade.structure.edge_stiffness[outboard]).all()


def test_joint_configurations_order_lag_frequency(configs):
    # about the hover trim at 14 deg (joint in its soft regime): the locked
    # joint ~ the clamped blade; the free joint with its sliders sticking
    # (the linearization's tangent) is stiffer than the spring alone
    from rotorlag.configurations import lag_mode
    blade = default_blade()
    f = {name: lag_mode(configs[name], blade, math.radians(14))["frequency_hz"]
         for name in ["Lin", "ModLocked", "Mod", "ModNoFrict"]}
    assert f["ModLocked"] == pytest.approx(f["Lin"], rel=0.01)
    assert f["Lin"] > f["Mod"] > f["ModNoFrict"]


def test_user_configuration_file(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(textwrap.dedent("""
        [attachment.stiff]
        pivot_m = 0.40
        root_end_m = 0.75
        spring = { k_soft = 1e5, k_stiff = 2e6, transition_deg = 0.3 }
        friction = { k = [1e5], slip_nm = [50.0] }
        [config.Mine]
        root = "joint"
        attachment = "stiff"
        spring = "linear_soft"
    """))
    mine = get_configuration("Mine", path)
    att = mine.attachment()
    assert att.spring == LinearSpring(1e5)
    assert att.slip_torques(1e5) == pytest.approx([50.0])
    with pytest.raises(BladeDataError, match="no configuration 'Nope'"):
        get_configuration("Nope", path)


@pytest.mark.parametrize("text, words", [
    ('[config.A]\nroot = "hinged"\n', ["config.A", "root", "hinged"]),
    ('[config.A]\nroot = "joint"\nattachment = "x"\n',
     ["attachment 'x' is not defined"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = -1.0, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["attachment.default", "k_soft", "-1.0"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [-5.0] }\n',
     ["slip[0]", "-5.0"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.0 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["transition", "positive"]),
    ('[config.A]\nroot = "clamped"\nroot_lag_factor = 2.0\n'
     '[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["root_lag_factor", "2.0"]),
])
def test_bad_configuration_files(tmp_path, text, words):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(BladeDataError) as err:
        load_configurations(path)
    assert str(path) in str(err.value)
    for word in words:
        assert word in str(err.value)


def test_trimmed_sweep_angle_against_table_1():
    # paper Table 1: static sweep angle of the joint in hover trim with the
    # nonlinear spring and no friction. The spring's soft stiffness and the
    # pivot offset were tuned to the 8 and 20 deg values (and the spring then
    # re-derived through the calibration, 0.9 % off), so those hold to
    # 0.02 deg; 14 deg is a prediction: the zero crossing lies between 12
    # and 15 deg, the paper's soft-regime window.
    from rotorlag.trim import hover_trim
    blade = default_blade()
    config = load_configurations()["ModNoFrict"]
    sweep = {c: hover_trim(blade, math.radians(c), config).joint_angle_deg
             for c in (8, 12, 14, 15, 20)}
    assert sweep[8] == pytest.approx(0.5089, abs=0.02)
    assert sweep[20] == pytest.approx(-0.5152, abs=0.02)
    assert sweep[14] == pytest.approx(0.0456, abs=0.1)
    assert sweep[12] > 0 > sweep[15]


def test_joint_locked_at_the_trim_angle_keeps_the_trim_state():
    # paper Fig. 16 b: the joint locked after the frictionless trim. Locked
    # at ModNoFrict's trim angle, the locked model's trim is the same state
    # (the lock carries the spring torque); locked at zero it is not
    from rotorlag.aero import AeroSettings
    from rotorlag.trim import hover_trim
    blade, configs = default_blade(), load_configurations()
    collective = math.radians(8)
    free = configs["ModNoFrict"].model(blade, None, collective,
                                       aero=AeroSettings())
    hover_trim(blade, collective, model=free)
    angle = free.root.angle(free)
    assert math.degrees(angle) == pytest.approx(0.509, abs=0.02)
    tips = []
    for lock in (angle, 0.0):
        locked = configs["ModLocked"].model(blade, None, collective,
                                            aero=AeroSettings(),
                                            lock_angle=lock)
        hover_trim(blade, collective, model=locked)
        assert locked.root.angle(locked) == lock
        tips.append(locked.tip_displacement())
    assert np.allclose(tips[0], free.tip_displacement(), atol=1e-7)
    # 0.5 deg of sweep at the pivot moves the tip ~4 cm in lag
    assert abs(tips[1][1] - tips[0][1]) > 0.02
