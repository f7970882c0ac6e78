"""The amplitude-dependent ground-resonance map and one time-domain
limit-cycle run (issue 24's aims: a 30 x 15 map in under 60 s, one limit
cycle of the 4-bladed rotor in under 5 minutes, on 2 cores).

    PYTHONPATH=. python3 benchmarks/bench_stability_map.py [--quick]

Prints the map's time (and its share of trims and linearizations against
the eigenproblems), the limit cycles' refinement, and the time-domain run
(6 s at 35 steps a revolution) with its wall time per simulated second.
"""
import argparse
import cProfile
import math
import pstats
import time

import numpy as np

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import limit_cycle_run, stability_map


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true",
                        help="a 6 x 15 map and a 2 s run")
    args = parser.parse_args()
    blade, support = default_blade(), load_support("skid")
    config = get_configuration("Mod")
    theta = math.radians(8.0)
    speeds = np.linspace(25.0, 55.0, 6 if args.quick else 30)
    amplitudes = np.radians(np.geomspace(0.002, 0.5, 15))
    profile = cProfile.Profile()
    start = time.perf_counter()
    profile.enable()
    m = stability_map(blade, config, support, speeds, amplitudes, theta)
    profile.disable()
    wall = time.perf_counter() - start
    stats = pstats.Stats(profile)
    parts = {name: 0.0 for name in ("at", "limit_cycle", "coleman_modes")}
    for (_, _, func), row in stats.stats.items():
        if func in parts:
            parts[func] += row[3]
    print(f"map {len(speeds)} x {len(amplitudes)}: {wall:.1f} s "
          f"(aim < 60 s for 30 x 15): trims and linearizations "
          f"{parts['at']:.1f} s, eigenproblems {parts['coleman_modes']:.1f} "
          f"s, limit-cycle roots {parts['limit_cycle']:.1f} s "
          f"({len(m.limit_cycles())} cycles), "
          f"{1e3 * wall / m.max_real_part.size:.0f} ms a point; passes "
          f"at most {m.info['frequency_passes_max']}")
    seconds = 2.0 if args.quick else 6.0
    start = time.perf_counter()
    run = limit_cycle_run(blade, config, support, 36.0,
                          math.radians(0.01168), seconds, theta,
                          start=math.radians(0.0175))
    total = time.perf_counter() - start
    print(f"time-domain limit cycle, 4 blades, {seconds:g} s at 35 steps a "
          f"revolution: {total:.1f} s in all (aim < 300 s), of which "
          f"integration {run['wall_time_s']:.1f} s "
          f"({run['wall_time_s'] / seconds:.2f} s a simulated second, "
          f"{seconds / run['wall_time_s']:.2f}x real time) and the map's "
          f"whirl and the setup {total - run['wall_time_s']:.1f} s; end "
          f"amplitude {run['joint_amplitude_deg'][-1]:.5f} deg")


if __name__ == "__main__":
    main()
