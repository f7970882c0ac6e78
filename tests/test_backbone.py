"""The describing-function backbone of the lag mode (analysis/backbone.py)
against the ordinary linearization, closed forms and release tests.

Tolerances: the linear limits are identities of the construction (the
joint's stiffness split off and put back), held to round-off of the
finite-difference Jacobians (1e-6); the release comparison uses the issue's
acceptance band (2 % frequency, 20 % damping) on the cycles where the
describing function's assumptions hold (docs/backbone.md: the joint slides
over most of the cycle and its motion is nearly harmonic).
"""
import math

import numpy as np
import pytest

from rotorlag.analysis.backbone import backbone, check_amplitudes
from rotorlag.analysis.modal import lag_mode_of, modes_of
from rotorlag.analysis.release import release_test
from rotorlag.analysis.trim import hover_trim
from rotorlag.errors import InputError
from rotorlag.inputs.configurations import load_configurations
from rotorlag.model.build import build_model
from rotorlag.physics.aero import AeroSettings
from rotorlag.physics.describing import cycle_centre, spring_equivalent
from rotorlag.physics.friction import LinearSpring

THETA = math.radians(10.0)


def trimmed(blade, config):
    model = build_model(blade, config, None, THETA, 9, aero=AeroSettings())
    hover_trim(blade, THETA, model=model)
    return model


def test_linear_configuration_is_the_linearization(blade, configs):
    """Lin has no joint: every amplitude gives its lag mode exactly."""
    reference = lag_mode_of(trimmed(blade, configs["Lin"]))
    result = backbone(blade, configs["Lin"], THETA, [0.001, 0.05, 0.3])
    assert np.all(result.frequency_hz == reference["frequency_hz"])
    assert np.all(result.damping_ratio == reference["damping_ratio"])
    assert result.joint_amplitude is None and result.sticking is None


@pytest.mark.parametrize("name", ["Mod", "ModNoFrict", "ModLinStiff"])
def test_small_amplitude_is_the_tangent_linearization(blade, configs, name):
    """At an amplitude far below the first slip (and inside the soft
    region) the describing functions are the tangent stiffness without
    loss: the backbone is the ordinary linearization about the relaxed
    trim (sliders stuck), to the round-off of the split."""
    tangent = modes_of(trimmed(blade, configs[name]))
    lag = tangent.index("lag1")
    result = backbone(blade, configs[name], THETA, [1e-5])
    assert result.frequency_hz[0] == pytest.approx(
        tangent.frequency_hz[lag], rel=1e-6)
    assert result.damping_ratio[0] == pytest.approx(
        tangent.damping_ratio[lag], rel=1e-4)
    if configs[name].has_friction:
        assert result.sticking[0] == 1.0
        assert result.loss_stiffness[0] == 0.0
    else:
        assert result.sticking is None


def test_joint_amplitude_follows_the_mode_shape(blade, configs):
    """The fixed point: joint amplitude = (joint angle per tip lead of the
    converged mode) x tip amplitude; in the linear range that ratio is the
    tangent mode's, so the joint amplitude is proportional to the tip's."""
    result = backbone(blade, configs["ModNoFrict"], THETA, [1e-4, 2e-4])
    ratio = result.joint_amplitude / result.amplitude
    assert ratio[1] == pytest.approx(ratio[0], rel=1e-9)
    # a rigid lag rotation about the pivot moves the tip by (R - pivot)
    # per radian; the blade's own bending adds tip motion, so the joint
    # turns less than that: 0.16994 rad per m (REGRESSION PIN, measured at
    # 1e3359d; 1e-4: a ratio of a converged mode shape), 0.766 of the
    # rigid rotation's 0.22173
    pivot = configs["ModNoFrict"].rom.pivot
    assert ratio[0] < 1.0 / (blade.radius - pivot)
    assert ratio[0] == pytest.approx(0.16994, rel=1e-4)


def test_linear_spring_cycle_stays_centred():
    """A linear spring's mean torque is the torque at the centre: no
    shift; a stiffening spring biased to one side shifts away from its
    stiff side until the mean torque balances the static load."""
    spring = LinearSpring(4e4)
    assert cycle_centre(spring, 0.01, 0.003, 3e4) == 0.003
    nonlinear = load_configurations()["Mod"].attachment().spring
    bias, amplitude, k_c = math.radians(0.3), math.radians(0.6), 3.3e4
    centre = cycle_centre(nonlinear, amplitude, bias, k_c)
    assert centre < bias                      # away from the stiff side
    theta = 2 * math.pi * np.arange(512) / 512
    mean = np.mean(nonlinear.torque(centre + amplitude * np.sin(theta)))
    assert mean + k_c * (centre - bias) == pytest.approx(
        nonlinear.torque(bias), rel=1e-9, abs=1e-9)
    # and it lowers the equivalent stiffness (the soft side is used more)
    assert spring_equivalent(nonlinear, amplitude, centre).k_eq < \
        spring_equivalent(nonlinear, amplitude, bias).k_eq


@pytest.mark.parametrize("force, window, measured", [
    # tip amplitudes [m] of the cycles compared; docs/backbone.md
    (150.0, (0.008, 1.0), "f <= 0.7 %, zeta <= 11 %"),
    (1000.0, (0.06, 0.16), "f <= 1.6 %, zeta <= 16 %"),
])
@pytest.mark.validation(
    reference='release tests (time domain)',
    quantity='describing-function lag frequency and damping, Mod 10 deg, 150/1000 N',
    tolerance='2 % / 20 %',
    achieved='0.7 % / 11 % (150 N), 1.6 % / 16 % (1000 N)')
def test_mod_backbone_against_release(blade, configs, force, window,
                                      measured):
    """Mod at 10 deg: per-cycle frequency and damping of the release until
    decay against the backbone at the same amplitudes, on the cycles where
    the joint slides over most of the cycle (measured: see the table)."""
    release = release_test(blade, configs["Mod"], THETA, force,
                           decay_periods=12)
    cycles = [c for c in release.per_cycle()
              if window[0] <= c["amplitude_m"] <= window[1]]
    assert len(cycles) >= 4
    result = backbone(blade, configs["Mod"], THETA,
                      [c["amplitude_m"] for c in cycles])
    for c, f, z in zip(cycles, result.frequency_hz, result.damping_ratio):
        assert f == pytest.approx(c["frequency_hz"], rel=0.02), measured
        assert z == pytest.approx(c["damping_ratio"], rel=0.2), measured


def test_result_schema_and_plot(blade, configs, tmp_path):
    result = backbone(blade, configs["Mod"], THETA, [0.005, 0.05])
    d = result.to_dict()
    for key in ("config", "collective_deg", "amplitude_m", "frequency_hz",
                "damping_ratio", "joint_amplitude_deg"):
        assert key in d
    assert d["config"] == "Mod" and d["collective_deg"] == pytest.approx(10)
    assert len(d["frequency_hz"]) == 2
    # the joint slides more at the larger amplitude: all sliders stuck over
    # 0.594 and 0.121 of the cycle, at 4.0513 and 3.4382 Hz, zeta 0.02916
    # and 0.06877 (REGRESSION PINS, measured at 1e3359d; 1e-4 and 1e-3:
    # converged describing-function fixed points)
    assert d["sticking_fraction"] == pytest.approx([0.59399, 0.12114],
                                                   rel=1e-3)
    assert d["frequency_hz"] == pytest.approx([4.05126, 3.43821], rel=1e-4)
    assert d["damping_ratio"] == pytest.approx([0.029160, 0.068765],
                                               rel=1e-3)
    result.plot(tmp_path / "bb.png")
    assert (tmp_path / "bb.png").stat().st_size > 10_000


@pytest.mark.parametrize("amplitudes", [[], [0.0], [-0.01], [math.nan],
                                        [1.0]])
def test_bad_amplitudes_are_refused(amplitudes):
    with pytest.raises(InputError, match="amplitudes"):
        check_amplitudes(amplitudes, 4.91)


def test_map_over_collective_and_amplitude(blade, configs, tmp_path):
    """The study's map: every configuration x collective x amplitude row,
    Lin constant over amplitude, the friction model's frequency falling
    from its tangent value as the sliders slip, files written."""
    from rotorlag.study.backbone_map import backbone_map, write_backbone_map
    rows = backbone_map(blade, [configs["Lin"], configs["Mod"]], [8.0, 14.0],
                        [0.002, 0.02, 0.1], workers=1)
    assert len(rows) == 2 * 2 * 3 and all(r["status"] == "ok" for r in rows)
    lin = [r["frequency_hz"] for r in rows if r["config"] == "Lin"
           and r["collective_deg"] == 8.0]
    assert lin[0] == lin[1] == lin[2]
    mod = [r for r in rows if r["config"] == "Mod"
           and r["collective_deg"] == 14.0]
    # at 2 mm the sliders stick over the whole cycle: the backbone is the
    # tangent linearization (4.10770 Hz, test_small_amplitude_is_the_
    # tangent_linearization; measured 1e-10 apart); beyond, the frequency
    # falls as they slip: REGRESSION PINS (measured at 1e3359d; 1e-4, 1e-3
    # for the sticking share)
    assert [r["sticking_fraction"] for r in mod] == pytest.approx(
        [1.0, 0.21760, 0.084163], rel=1e-3)
    assert [r["frequency_hz"] for r in mod] == pytest.approx(
        [4.10770, 3.67899, 3.34395], rel=1e-4)
    paths = write_backbone_map(tmp_path, rows)
    assert paths["table"].read_text().count("\n") == 13
    assert paths["figure"].stat().st_size > 10_000


def test_failed_point_of_the_map_is_recorded(blade, configs):
    import dataclasses
    from rotorlag.study.backbone_map import backbone_map
    bad = dataclasses.replace(configs["Mod"], name="Broken", rom=None)
    rows = backbone_map(blade, [bad, configs["Lin"]], [10.0], [0.01],
                        workers=1)
    assert rows[0]["status"].startswith("failed") and \
        rows[1]["status"] == "ok"


def test_release_overlay(blade, configs, tmp_path):
    """``--release``: the release tests' per-cycle rows beside the
    backbone, keyed by force, in the JSON and the figure."""
    from rotorlag.analysis.backbone import with_releases
    result = backbone(blade, configs["ModLinStiff"], THETA, [0.005, 0.02])
    both = with_releases(result, blade, configs["ModLinStiff"], [150.0],
                         decay_periods=5)
    rows = both.to_dict()["releases"]["150"]
    # four cycles in 5 periods, amplitudes falling, frequencies rising as
    # the sliders stick more (REGRESSION PINS, measured at 1e3359d; 1e-3:
    # per-cycle peaks of a deterministic record)
    assert [r["amplitude_m"] for r in rows] == pytest.approx(
        [0.020774, 0.016628, 0.012880, 0.0096090], rel=1e-3)
    assert [r["frequency_hz"] for r in rows] == pytest.approx(
        [3.68145, 3.70773, 3.74905, 3.79264], rel=1e-3)
    assert not result.releases            # the original is left as it was
    both.plot(tmp_path / "overlay.png")
    assert (tmp_path / "overlay.png").exists()
