"""The describing-function limit cycles of the frictional rotor against the
full nonlinear rotor in the time domain (issue 24): the default Mod on the
skid gear at 8 deg, the four blades with their root models (spring and
Iwan sliders) on the hub, started in the map's whirl
(:func:`rotorlag.rotor.amplitude.limit_cycle_run`, 35 steps a
revolution, about 3 s of computing a simulated second).

Tolerances: 15 % in amplitude and 3 % in frequency (issue 24). The
measured differences are in docs/resonance.md ("Amplitude-dependent
stability"): the time domain's stable cycles end 6.5 to 8 % below the
describing function's, their hub frequency within 0.2 %; from below the
unstable cycle at 36 rad/s the whirl decays, from above it grows.
"""
import math

import pytest

from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import limit_cycle_run, stability_map

THETA = math.radians(8.0)
#: Simulated seconds: a stable cycle is reached in 2 s from 1.5 times it
#: (docs/resonance.md's 6 s records), the unstable cycle's growth and
#: decay are clear after 3 to 4 s.
SETTLE, SEPARATE = 3.0, 4.0


@pytest.fixture(scope="module")
def support():
    return load_support("skid")


def cycle_of(blade, config, support, omega):
    """The map's stable limit cycle at ``omega``."""
    m = stability_map(blade, config, support, [omega],
                      [math.radians(a) for a in (0.002, 0.008, 0.03, 0.06)],
                      THETA)
    (cycle,) = [c for c in m.limit_cycles() if c["stable"]]
    return cycle


@pytest.mark.parametrize("omega, friction, start", [
    (36.0, 1.0, 1.5), (42.0, 1.0, 1.5),
    (36.0, 2.0, 1.5), (42.0, 2.0, 1.5)])
def test_time_domain_settles_on_the_describing_function_cycle(
        blade, configs, support, omega, friction, start):
    """Started at ``start`` times the map's stable cycle (above it: it
    decays), the rotor's joint amplitude ends within 15 % of the cycle's,
    the hub's frequency within 3 % of the mode's; the amplitude moved
    toward the cycle from the start."""
    config = configs["Mod"]
    if friction != 1.0:
        config = config.friction_scaled(friction)
    cycle = cycle_of(blade, config, support, omega)
    a = math.radians(cycle["joint_amplitude_deg"])
    run = limit_cycle_run(blade, config, support, omega, a, SETTLE, THETA,
                          start=start * a, windows=3)
    end = run["joint_amplitude_deg"][-1]
    assert end == pytest.approx(cycle["joint_amplitude_deg"], rel=0.15)
    assert run["hub_frequency_rad_s"] == pytest.approx(
        cycle["frequency_rad_s"], rel=0.03)
    assert run["joint_frequency_rad_s"] == pytest.approx(
        omega - cycle["frequency_rad_s"], rel=0.03)
    start_deg = run["start_joint_amplitude_deg"]
    assert abs(end - cycle["joint_amplitude_deg"]) < 0.5 * abs(
        start_deg - cycle["joint_amplitude_deg"])


@pytest.mark.parametrize("start", [0.7, 1.3])
def test_unstable_cycle_separates_decay_from_growth(blade, configs, support,
                                                    start):
    """At 36 rad/s the map's body y whirl is unstable above a cycle at
    0.0551 deg (the slipping joint tunes the lag to the body) and stable
    again at 0.255 deg. Started in it at 0.7 times the cycle the rotor's
    joint amplitude falls in the first second and ends below half the
    cycle (measured 0.0325, 0.0189, 0.0053, 0.0052 deg: the body y whirl
    dies and the body x one grows toward its own small cycle); at 1.3
    times it rises each second, to 1.5 times the cycle and more (measured
    0.084 to 0.129 deg, on to the large cycle)."""
    m = stability_map(blade, configs["Mod"], support, [36.0],
                      [math.radians(a) for a in (0.002, 0.008, 0.03, 0.1,
                                                 0.4)], THETA)
    (cycle,) = [c for c in m.limit_cycles() if not c["stable"]]
    assert cycle["mode"] == "body y"
    a = math.radians(cycle["joint_amplitude_deg"])
    run = limit_cycle_run(blade, configs["Mod"], support, 36.0, a, SEPARATE,
                          THETA, start=start * a, windows=4)
    amplitude = run["joint_amplitude_deg"]
    steps = [y - x for x, y in zip(amplitude, amplitude[1:])]
    if start < 1.0:
        assert steps[0] < 0.0
        assert amplitude[-1] < 0.5 * cycle["joint_amplitude_deg"]
    else:
        assert min(steps) > 0.0
        assert amplitude[-1] > 1.5 * cycle["joint_amplitude_deg"]
