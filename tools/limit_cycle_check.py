"""The describing-function map's limit cycles against the full nonlinear
rotor (issue 24): the default rotor (4 blades, Mod, hover trim) on the
skid gear, started in the map's whirl at ``--factors`` times each cycle's
joint amplitude, integrated, and the joint amplitude printed per second.

    PYTHONPATH=. python3 tools/limit_cycle_check.py [--omega 36,42]
        [--friction 1,2] [--collective 8] [--factors 0.6,1.5]
        [--seconds 6] [--steps 35]

Measured (issue 24's note, docs/resonance.md; 6 s at 35 steps a
revolution, about 25 s of computing each): the stable cycles at 36 and 42
rad/s with the shipped slip torques and twice them end 6.6 to 7.8 % below
the describing function's, the hub frequency within 0.2 %; below the
unstable cycles at 36 rad/s (body y, 0.0551 deg; 0.113 deg with twice the
slip torques) the whirl decays, above them it grows.
"""
import argparse
import math

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import limit_cycle_run, stability_map


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--config", default="Mod")
    parser.add_argument("--omega", default="36,42")
    parser.add_argument("--friction", default="1,2",
                        help="slip torque factors")
    parser.add_argument("--collective", type=float, default=8.0)
    parser.add_argument("--factors", default="0.6,1.5",
                        help="starts, times each cycle's amplitude")
    parser.add_argument("--seconds", type=float, default=6.0)
    parser.add_argument("--steps", type=int, default=35,
                        help="steps a revolution")
    args = parser.parse_args()
    blade, support = default_blade(), load_support("skid")
    theta = math.radians(args.collective)
    for f in (float(v) for v in args.friction.split(",")):
        config = get_configuration(args.config)
        if f != 1.0:
            config = config.friction_scaled(f)
        for omega in (float(v) for v in args.omega.split(",")):
            m = stability_map(blade, config, support, [omega], [
                math.radians(a) for a in (0.002, 0.008, 0.03, 0.06, 0.12,
                                          0.3)], theta)
            for c in m.limit_cycles():
                a = math.radians(c["joint_amplitude_deg"])
                for factor in (float(v) for v in args.factors.split(",")):
                    run = limit_cycle_run(
                        blade, config, support, omega, a, args.seconds,
                        theta, start=factor * a,
                        steps_per_revolution=args.steps,
                        windows=max(2, int(args.seconds)))
                    print(f"{config.name} {omega:g} rad/s: "
                          f"{'stable' if c['stable'] else 'unstable'} cycle "
                          f"{c['joint_amplitude_deg']:.5f} deg, {c['mode']} "
                          f"{c['frequency_rad_s']:.3f} rad/s; from "
                          f"{factor:g}x: " + " ".join(
                              f"{v:.5f}" for v in run["joint_amplitude_deg"])
                          + f" deg, hub {run['hub_frequency_rad_s']:.3f} "
                          f"rad/s ({run['wall_time_s']:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
