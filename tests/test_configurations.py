"""Named configurations: the shipped five, user files, Lin2 matching."""
import math
import textwrap

import numpy as np

import pytest

from rotorlag.errors import BladeDataError, InputError
from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import (NAMES, get_configuration,
                                            load_configurations)
from rotorlag.analysis.lin2 import lin2_factor
from rotorlag.physics.friction import LinearSpring, NonlinearSpring
from rotorlag.model.build import build_model, softened_blade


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
    # slip torques mu N lever, with mu and the lever as the file gives them,
    # at the centrifugal force N at the pivot: N from the model's nodal
    # masses is Omega^2 int m r dr of the blade outboard of the pivot to 1 %
    # (measured 0.5 %: the masses lumped at 13 nodes)
    import tomllib
    from rotorlag.inputs.configurations import default_configurations_path
    friction = tomllib.loads(default_configurations_path().read_text())[
        "attachment"]["default"]["friction"]
    blade = default_blade()
    model = build_model(blade, configs["Mod"])
    axial = model.root.axial_force(model)
    outboard = blade.replace(root=0.40)
    assert axial == pytest.approx(outboard.centrifugal_force(), rel=1e-2)
    assert mod.slip_torques(axial) == pytest.approx(
        [m * axial * friction["lever_m"] for m in friction["mu"]],
        rel=1e-12)
    calibrated = load_configurations("calibrated")["Mod"].attachment()
    assert calibrated.spring != mod.spring


def test_lin2_matches_mod_release_frequency(configs):
    blade = default_blade()
    lin2 = configs["Lin2"]
    factor = lin2_factor(blade, lin2)
    # REGRESSION PIN (measured at 1e3359d: 0.19499; brentq's xtol 1e-4 in
    # log factor, so 2e-4): the root softened to a fifth
    assert factor == pytest.approx(0.19499, rel=2e-4)
    collective = lin2.match_collective
    # Lin2's linearized lag frequency about the trim equals the frequency
    # identified from Mod's release test at the match point (8 deg, 150 N:
    # outside the soft window)
    from rotorlag.analysis.lin2 import lag_mode, lin2_target
    assert lin2.match_force == 150.0
    f2 = lag_mode(blade, lin2, collective)["frequency_hz"]
    assert f2 == pytest.approx(lin2_target(blade, lin2), rel=1e-3)
    # the softening is confined to the root: outboard unchanged
    soft = softened_blade(blade, lin2, factor).structure
    outboard = soft.r > 0.75
    assert (soft.edge_stiffness[outboard]
            == blade.structure.edge_stiffness[outboard]).all()


def test_joint_configurations_order_lag_frequency(configs):
    # about the hover trim at 14 deg (joint in its soft regime): the locked
    # joint ~ the clamped blade; the free joint with its sliders sticking
    # (the linearization's tangent) is stiffer than the spring alone
    from rotorlag.analysis.lin2 import lag_mode
    blade = default_blade()
    f = {name: lag_mode(blade, configs[name], math.radians(14))["frequency_hz"]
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
    with pytest.raises(InputError, match="no configuration .Nope."):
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
     ["slip_nm[0]", "-5.0", "attachment.default.friction"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5, 2e5], mu = [0.01, -0.02], lever_m = 0.04 }\n',
     ["field 'mu[1]'", "-0.02"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3,'
     ' width_deg = 0.8 }\nfriction = { k = [1e5], slip_nm = [5.0] }\n',
     ["field 'width_deg'", "0.8", "[0, 0.6)"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3,'
     ' width_deg = 0.2, center_deg = 0.25 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["field 'center_deg'", "0.25", "soft regime", "0.2"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3,'
     ' centre_deg = 0.05 }\nfriction = { k = [1e5], slip_nm = [5.0] }\n',
     ["unknown field 'centre_deg'", "center_deg"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'n_root_elements = 2.5\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["field 'n_root_elements'", "2.5", "an integer"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.0 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["transition", "positive"]),
    ('[config.A]\nroot = "clamped"\nroot_lag_factor = 2.0\n'
     '[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["root_lag_factor", "2.0"]),
    # issue 22: a misspelt key is refused, not ignored, in every table
    ('[config.Mod]\nroot = "joint"\nfricton = false\n',
     ["config.Mod", "unknown field 'fricton'", "friction", "root_lag_factor"]),
    ('[config.Mod]\nroot = "joint"\nsprng = "linear_soft"\n',
     ["config.Mod", "unknown field 'sprng'", "spring"]),
    ('[config.Mod]\nroot = "joint"\nfriction = "false"\n',
     ["config.Mod", "field 'friction'", "'false'", "true or false"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'n_root_elemnts = 3\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0] }\n',
     ["attachment.default", "unknown field 'n_root_elemnts'",
      "n_root_elements"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0], lever = 0.04 }\n',
     ["attachment.default.friction", "unknown field 'lever'", "lever_m"]),
    ('[attachment.default]\npivot_m = 0.4\nroot_end_m = 0.7\n'
     'spring = { k_soft = 1e4, k_stiff = 2e6, transition_deg = 0.3 }\n'
     'friction = { k = [1e5], slip_nm = [5.0], mu = [0.01], lever_m = 0.04 }'
     '\n', ["attachment.default.friction", "slip_nm", "mu", "not both"]),
    ('[configs.Mod]\nroot = "joint"\n',
     ["unknown table 'configs'", "attachment, config, provenance"]),
    ('[config]\nroot = "joint"\n', ["config.root", "a table"]),
])
def test_bad_configuration_files(tmp_path, text, words):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(BladeDataError) as err:
        load_configurations(path)
    assert str(path) in str(err.value)
    for word in words:
        assert word in str(err.value)


@pytest.mark.parametrize("name", ["default", "calibrated", "broad", "wide",
                                  "backlash"])
def test_every_shipped_set_loads(name):
    from rotorlag.inputs.configurations import SHIPPED, load_provenance
    assert name in SHIPPED
    configs = load_configurations(name)
    assert set(NAMES) <= set(configs)
    assert load_provenance(name)["candidates"] >= 1


def test_trimmed_sweep_angle_against_table_1():
    # paper Table 1: static sweep angle of the joint in hover trim with the
    # nonlinear spring and no friction. REGRESSION PINS, not validation:
    # the spring's soft stiffness, the pivot offset and the centre of its
    # soft region are solved from all three values (tools/tune_rom.py), so
    # they hold to the rounding of the shipped parameters (measured
    # 0.50862 / 0.04526 / -0.51543 deg: 3e-4 deg). Table 1 validates nothing
    # here; what it shows: the sign change between 14 and 16 deg, where the
    # paper has it between 14 and 20 deg.
    from rotorlag.analysis.trim import hover_trim
    blade = default_blade()
    config = load_configurations()["ModNoFrict"]
    sweep = {c: hover_trim(blade, math.radians(c), config).joint_angle_deg
             for c in (8, 14, 16, 20)}
    assert sweep[8] == pytest.approx(0.5089, abs=1e-3)
    assert sweep[14] == pytest.approx(0.0456, abs=1e-3)
    assert sweep[20] == pytest.approx(-0.5152, abs=1e-3)
    assert sweep[14] > 0 > sweep[16]


def test_the_wide_set_has_table_1_and_lower_frequencies_at_large_amplitude():
    # the shipped set "wide" (docs/attachment.md, the second search): a soft
    # region -0.25 +- 1.0 deg; its three sweep angles are within 0.04 deg of
    # Table 1 (measured -0.023, +0.038, -0.016), where the broad set misses
    # 14 deg by 0.058; and Mod oscillates lower at 1000 N than at 150 N at
    # 14 deg (measured -2.5 %, the paper's finding), where the broad set's
    # joint reaches its stiff regime (+3.6 %)
    from rotorlag.analysis.release import release_test
    from rotorlag.analysis.trim import hover_trim
    blade = default_blade()
    wide = load_configurations("wide")
    spring = wide["Mod"].attachment().spring
    assert np.degrees(spring.soft_region) == pytest.approx(
        [-1.250829, 0.749171])
    for deg, paper in ((8, 0.5089), (14, 0.0456), (20, -0.5152)):
        angle = hover_trim(blade, math.radians(deg),
                           wide["ModNoFrict"]).joint_angle_deg
        assert angle == pytest.approx(paper, abs=0.04)
    ratio = {}
    for name, configs in (("wide", wide), ("broad",
                                           load_configurations("broad"))):
        f = [release_test(blade, configs["Mod"], math.radians(14), force,
                          steps_per_period=100).to_dict()["fit"]
             ["frequency_hz"] for force in (150.0, 1000.0)]
        ratio[name] = f[1] / f[0]
    # REGRESSION PINS (measured at 1e3359d: 0.97451 and 1.03584); the
    # numpy kernels (ROTORLAG_COMPILED=0) move the wide set's ratio by
    # 9e-5 (its sliders' stick-slip events), so 1e-3
    assert ratio["wide"] == pytest.approx(0.97451, abs=1e-3)
    assert ratio["broad"] == pytest.approx(1.03584, abs=1e-3)


def test_the_backlash_set_is_physical_and_its_joint_lags_the_tip():
    # the held-out search's winner (docs/attachment.md): its constraints
    # (a stiff side at least ten times the soft one, section 3.2's
    # "backlash"; slip torques mu N lever with PTFE's mu 0.02-0.06 on a
    # 20-50 mm lever: a total mu lever of 4e-4 to 3e-3 m), Table 1 (its
    # three angles were solved for, to 1e-4 deg), and the mechanism the
    # paper gives in section 5.3, held out of the search at 14 deg: from
    # 150 to 1000 N the joint's peak-to-peak rotation grows by about half
    # the tip's factor (measured 2.29 against 4.86: 0.47, 100 steps), where
    # the default's grows as fast as the tip's (7.95 against 7.49: 1.06)
    from rotorlag.analysis.release import release_test
    from rotorlag.analysis.trim import hover_trim
    blade = default_blade()
    backlash = load_configurations("backlash")
    rom = backlash["Mod"].attachment()
    assert rom.spring.k_stiff >= 10 * rom.spring.k_soft
    assert 4e-4 <= sum(backlash["Mod"].rom.friction_coefficients) \
        * backlash["Mod"].rom.lever <= 3e-3
    for deg, paper in ((8, 0.5089), (14, 0.0456), (20, -0.5152)):
        angle = hover_trim(blade, math.radians(deg),
                           backlash["ModNoFrict"]).joint_angle_deg
        assert angle == pytest.approx(paper, abs=1e-3)
    growth = {}
    for name, configs in (("backlash", backlash),
                          ("default", load_configurations())):
        runs = [release_test(blade, configs["Mod"], math.radians(14), force,
                             steps_per_period=100).to_dict()
                for force in (150.0, 1000.0)]
        growth[name] = (runs[1]["joint_range_deg"] / runs[0]["joint_range_deg"]
                        / (runs[1]["tip_lead_range_m"]
                           / runs[0]["tip_lead_range_m"]))
    # REGRESSION PINS (measured at 1e3359d, 0.47179 and 1.06183; rounding
    # moves them by 1e-10): 1e-3
    assert growth["backlash"] == pytest.approx(0.47179, abs=1e-3), growth
    assert growth["default"] == pytest.approx(1.06183, abs=1e-3), growth


def test_joint_locked_at_the_trim_angle_keeps_the_trim_state():
    # paper Fig. 16 b: the joint locked after the frictionless trim. Locked
    # at ModNoFrict's trim angle, the locked model's trim is the same state
    # (the lock carries the spring torque); locked at zero it is not
    from rotorlag.physics.aero import AeroSettings
    from rotorlag.analysis.trim import hover_trim
    blade, configs = default_blade(), load_configurations()
    collective = math.radians(8)
    free = build_model(blade, configs["ModNoFrict"], None, collective,
                                       aero=AeroSettings())
    hover_trim(blade, collective, model=free)
    angle = free.root.angle(free)
    assert math.degrees(angle) == pytest.approx(0.509, abs=0.02)
    tips = []
    for lock in (angle, 0.0):
        locked = build_model(blade, configs["ModLocked"], None, collective,
                                            aero=AeroSettings(),
                                            lock_angle=lock)
        hover_trim(blade, collective, model=locked)
        assert locked.root.angle(locked) == lock
        tips.append(locked.tip_displacement())
    assert np.allclose(tips[0], free.tip_displacement(), atol=1e-7)
    # 0.5 deg of sweep at the pivot moves the tip ~4 cm in lag
    assert abs(tips[1][1] - tips[0][1]) > 0.02
