"""``rotorlag hysteresis``: quasi-static tip-force loops of a
configuration."""
from __future__ import annotations

import json
import math

from rotorlag.cli.common import configuration, model_arguments, parse_list
from rotorlag.inputs.blade_file import load_blade


def add_parser(sub):
    p = sub.add_parser("hysteresis", help="quasi-static tip-force loops of a "
                                          "configuration")
    model_arguments(p, "Mod")
    p.add_argument("--amplitudes", default="150,500,1000",
                   help="tip force amplitudes [N] (default 150,500,1000)")
    p.add_argument("--collective", type=float, default=14.0,
                   help="collective pitch [deg] (default 14)")
    p.add_argument("--axial-force", type=float, default=None,
                   help="non-rotating, with this axial tip force [N] "
                        "(default: rotating at nominal speed)")
    p.add_argument("--steps", type=int, default=20,
                   help="load steps per quarter cycle (default 20)")
    p.add_argument("--radius", type=float, default=None,
                   help="radius of the load and measuring point [m] "
                        "(default: the tip)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE")
    return p


def run(args):
    from rotorlag.analysis.quasistatic import hysteresis_loops
    from rotorlag.analysis.release import check_collective_deg
    blade = load_blade(args.blade)
    config = configuration(args, blade)
    amplitudes = parse_list(args.amplitudes, "--amplitudes")
    check_collective_deg(args.collective)
    loops = hysteresis_loops(blade, config, amplitudes,
                             math.radians(args.collective),
                             axial_force=args.axial_force,
                             steps_per_quarter=args.steps,
                             n_elements=args.elements,
                             load_radius=args.radius)
    result = {"config": config.name, "blade": blade.name,
              "collective_deg": args.collective,
              "axial_force_n": args.axial_force, "loops": loops}
    if args.plot:
        from rotorlag.plots import plot_hysteresis
        plot_hysteresis(loops, args.plot, title=f"{config.name}, "
                        f"{args.collective:g} deg")
    if args.json:
        print(json.dumps(result))
    else:
        print(f"hysteresis of {config.name} ({blade.name}), collective "
              f"{args.collective:g} deg")
        print("  amplitude [N]  tip travel [m]  loop area [J]  "
              "friction work [J]")
        for loop in loops:
            travel = max(loop["displacement_m"]) - min(loop["displacement_m"])
            print(f"  {loop['amplitude']:13.1f}  {travel:14.5f}  "
                  f"{loop['area_j']:13.5f}  {loop['friction_work_j']:17.5f}")
    return 0
