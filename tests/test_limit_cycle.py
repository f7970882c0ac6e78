"""The describing-function limit cycles of the frictional rotor against the
full nonlinear rotor in the time domain (issue 24): the default Mod on the
skid gear at 8 deg, the four blades with their root models (spring and
Iwan sliders) on the hub, started in the map's whirl
(:func:`rotorlag.rotor.amplitude.limit_cycle_run`, 35 steps a
revolution, about 3 s of computing a simulated second).

Tolerances: 15 % in amplitude and 3 % in frequency (issue 24). Measured
at 36 and 42 rad/s with the shipped slip torques and twice them: the time
domain's cycle is 7.7 to 8.5 % below the describing function's (not
identified; a candidate is the joint motion's second, off-resonant
component at Omega + w_f in the anisotropic gear's elliptic whirl, which
the single-harmonic balance leaves out), its hub frequency 0.05 to 0.3 %
below. The unstable cycles
of the map (the body y branch) are not confirmed: docs/resonance.md."""
import math

import pytest

from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import limit_cycle_run, stability_map

THETA = math.radians(8.0)
SECONDS = 4.0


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
    (36.0, 1.0, 1.5), (36.0, 1.0, 0.6), (42.0, 1.0, 1.5),
    (36.0, 2.0, 1.5), (42.0, 2.0, 1.5)])
def test_time_domain_settles_on_the_describing_function_cycle(
        blade, configs, support, omega, friction, start):
    """Started at ``start`` times the map's stable cycle (above: it
    decays; 0.6, in the sticking range, where the rotor is unstable: it
    grows), the rotor's joint amplitude ends within 15 % of the cycle's,
    the hub's frequency within 3 % of the mode's; the amplitude moved
    toward the cycle from the start."""
    config = configs["Mod"]
    if friction != 1.0:
        config = config.friction_scaled(friction)
    cycle = cycle_of(blade, config, support, omega)
    a = math.radians(cycle["joint_amplitude_deg"])
    run = limit_cycle_run(blade, config, support, omega, a, SECONDS, THETA,
                          start=start * a, windows=4)
    end = run["joint_amplitude_deg"][-1]
    assert end == pytest.approx(cycle["joint_amplitude_deg"], rel=0.15)
    assert run["hub_frequency_rad_s"] == pytest.approx(
        cycle["frequency_rad_s"], rel=0.03)
    assert run["joint_frequency_rad_s"] == pytest.approx(
        omega - cycle["frequency_rad_s"], rel=0.03)
    start_deg = run["start_joint_amplitude_deg"]
    assert abs(end - cycle["joint_amplitude_deg"]) < 0.5 * abs(
        start_deg - cycle["joint_amplitude_deg"])
