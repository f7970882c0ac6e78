"""Ground resonance speed (issue 23's aims): the Coleman sweep of the
default rotor (4 elastic blades, Lin, hover trim at 8 deg) on the shipped
skid gear over 50 speeds (aim < 5 s), and Floquet at one speed (aim
< 10 s), with where the time goes: per speed the blade's trim and
linearization against the multiblade eigenproblem.

    PYTHONPATH=. python3 benchmarks/bench_resonance.py [--repeat 3]
"""
import argparse
import math
import time

import numpy as np

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.physics.aero import AeroSettings
from rotorlag.rotor.blades import Linearizer
from rotorlag.rotor.resonance import modes_at, rotor_resonance
from rotorlag.rotor.system import RotorSystem
from timing import best


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    blade, config = default_blade(), get_configuration("Lin")
    support = load_support("skid")
    theta = math.radians(8.0)
    speeds = np.linspace(20.0, 55.0, 50)
    sweep = best(lambda: rotor_resonance(blade, config, support, speeds,
                                         theta), args.repeat)
    print(f"Coleman sweep, 50 speeds: {sweep:.2f} s (aim < 5 s: "
          f"{sweep / 5:.2f}x)")
    linearizer = Linearizer(blade, config, theta, AeroSettings())
    start = time.perf_counter()
    blades = [linearizer.at(w) for w in speeds]
    trims = time.perf_counter() - start
    systems = [RotorSystem([b] * 4, *support.matrices(), w)
               for b, w in zip(blades, speeds)]
    start = time.perf_counter()
    for system in systems:
        modes_at(system, "coleman")
    eigen = time.perf_counter() - start
    print(f"  of which the blade trims and linearizations {trims:.2f} s "
          f"({trims / 50 * 1e3:.0f} ms a speed), the multiblade "
          f"eigenproblems {eigen:.2f} s ({eigen / 50 * 1e3:.1f} ms a speed; "
          f"{systems[0].size} degrees of freedom)")
    floquet = best(lambda: modes_at(systems[35], "floquet"), args.repeat)
    print(f"Floquet at one speed: {floquet:.2f} s (aim < 10 s: "
          f"{floquet / 10:.2f}x; 256 Magnus steps, 64 samples)")


if __name__ == "__main__":
    main()
