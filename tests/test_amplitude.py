"""Amplitude-dependent ground resonance (rotorlag/rotor/amplitude.py): the
blades' joints replaced by their equivalent springs and dampers at the
whirl's joint amplitude, in the multiblade analysis (issue 24, item 2)."""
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
    of the describing-function map; the time domain's check is the next
    step): unstable while the sliders stick, stable once they slide (a
    stable limit cycle near 0.0165 deg joint, 3.9 mm tip), unstable again
    above about 0.105 deg at 36 rad/s (an unstable limit cycle: the
    friction's loss stiffness falls as 1/a while the joint softens)."""
    cycles = mod_map.limit_cycles()
    at36 = [c for c in cycles if c["omega_rad_s"] == 36.0]
    assert [c["stable"] for c in at36] == [True, False]
    assert at36[0]["joint_amplitude_deg"] == pytest.approx(0.0165, rel=0.02)
    assert at36[1]["joint_amplitude_deg"] == pytest.approx(0.105, rel=0.02)
    assert at36[0]["amplitude_m"] == pytest.approx(0.0039, rel=0.02)
    at42 = [c for c in cycles if c["omega_rad_s"] == 42.0]
    assert [c["stable"] for c in at42] == [True]
    assert mod_map.to_dict()["limit_cycles"] == cycles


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
    assert [c["stable"] for c in data["limit_cycles"]] == [True, False]
    assert data["limit_cycles"][1]["joint_amplitude_deg"] == pytest.approx(
        0.105, rel=0.02)
    assert main(["resonance", "--support", "skid", "--config", "Mod",
                 "--omega", "36", "--joint-amplitudes", "0.1",
                 "--method", "floquet"]) == 2
    assert "isotropic" in capsys.readouterr().err
