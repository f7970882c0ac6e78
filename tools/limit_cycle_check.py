"""The time domain against the describing-function map (issue 24): the
default rotor (4 blades, a configuration, hover trim) on the skid gear at a
rotor speed, the hub kicked sideways at each speed given, integrated, and
blade 1's joint half range printed in windows: where it settles is the
time domain's limit cycle, to compare with
:func:`rotorlag.rotor.amplitude.stability_map`'s.

    PYTHONPATH=. python3 tools/limit_cycle_check.py [--config Mod]
        [--omega 36] [--collective 8] [--kicks 0.005,0.04,0.1]
        [--seconds 12] [--steps 35]

Measured (issue 24's note): Mod at 36 rad/s and 8 deg settles at 0.0114
deg from 0.005 and 0.04 m/s kicks (the map's stable limit cycle: 0.0165
deg) and grows from 0.1 m/s (0.118 deg, above the map's unstable cycle).
"""
import argparse
import math

import numpy as np

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.physics.aero import AeroSettings
from rotorlag.rotor.time_domain import RotorTimeDomain


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", default="Mod")
    parser.add_argument("--omega", type=float, default=36.0)
    parser.add_argument("--collective", type=float, default=8.0)
    parser.add_argument("--kicks", default="0.005,0.04,0.1",
                        help="hub velocities [m/s]")
    parser.add_argument("--seconds", type=float, default=12.0)
    parser.add_argument("--steps", type=int, default=35,
                        help="steps a revolution")
    args = parser.parse_args()
    blade, config = default_blade(), get_configuration(args.config)
    for kick in (float(k) for k in args.kicks.split(",")):
        rotor = RotorTimeDomain(blade, config, load_support("skid"),
                                args.omega, math.radians(args.collective),
                                aero=AeroSettings())
        start = len(rotor.models[0].root.history)
        rotor.set_state(hub_velocity=(0.0, kick))
        res = rotor.simulate(args.seconds, steps_per_revolution=args.steps)
        history = rotor.models[0].root.history[start:]
        t = np.array([h[0] for h in history if h[0] is not None])
        angle = np.array([h[1] for h in history if h[0] is not None])
        angle = angle - np.median(angle)
        print(f"kick {kick:g} m/s ({res.wall_time:.1f} s of computing):")
        width = args.seconds / 8
        for t1 in np.arange(0.0, args.seconds - 1e-9, width):
            sel = (t >= t1) & (t < t1 + width)
            hub = np.abs(res.hub[(res.time >= t1)
                                 & (res.time < t1 + width)]).max()
            print(f"  {t1:5.2f}-{t1 + width:5.2f} s: joint half range "
                  f"{math.degrees(0.5 * np.ptp(angle[sel])):.4f} deg, hub "
                  f"{1e3 * hub:.2f} mm")


if __name__ == "__main__":
    main()
