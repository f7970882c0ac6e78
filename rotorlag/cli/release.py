"""``rotorlag release``: release test: hold an in-plane tip force, release
it, identify."""
from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path

from rotorlag.analysis.defaults import DECAY_PERIODS
from rotorlag.cli.common import (configuration, model_arguments,
                                 trim_state_argument)
from rotorlag.inputs.blade_file import load_blade
from rotorlag.physics.linear import damping_text


def add_parser(sub):
    p = sub.add_parser("release", help="release test: hold an in-plane tip "
                                       "force, release it, identify")
    model_arguments(p, "Mod")
    p.add_argument("--collective", type=float, required=True,
                   help="collective pitch [deg]")
    p.add_argument("--force", type=float, required=True,
                   help="in-plane tip force [N]")
    p.add_argument("--periods", type=float, default=3.0,
                   help="identification window in periods of the motion "
                        "(default 3)")
    p.add_argument("--decay", action="store_true",
                   help="continue the record until decay (a half swing "
                        "below 10 %% of the first, or the sliders stuck for "
                        f"2 periods), at most {DECAY_PERIODS:g} periods")
    p.add_argument("--decay-periods", type=float, default=None,
                   metavar="P", help="until decay, at most P periods "
                                     "(implies --decay)")
    trim_state_argument(p)
    p.add_argument("--step", type=float, default=None,
                   help="time step [s] (default: period / 200)")
    p.add_argument("--dynamic-inflow", action="store_true",
                   help="Pitt-Peters uniform inflow (default frozen)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE")
    p.add_argument("--save", metavar="DIR",
                   help="write release.json and signals.csv")
    p.add_argument("--animate", metavar="FILE",
                   help="the blade in motion, top and side view, deflection "
                        "scaled (.gif; .mp4 with ffmpeg)")
    p.add_argument("--exudyn-solution", metavar="FILE",
                   help="write Exudyn's coordinates of every step of the "
                        "free motion (its text solution file)")
    p.add_argument("--view", action="store_true",
                   help="replay the free motion in Exudyn's renderer "
                        "(needs a display)")
    return p


def run(args):
    from rotorlag.analysis.release import release_test
    blade = load_blade(args.blade)
    config = configuration(args, blade)
    decay = args.decay_periods
    if args.decay and decay is None:
        decay = DECAY_PERIODS
    solution = args.exudyn_solution
    if args.view and solution is None:
        solution = Path(tempfile.mkdtemp()) / "release_solution.txt"
    result = release_test(blade, config, math.radians(args.collective),
                          args.force, periods=args.periods,
                          step=args.step, n_elements=args.elements,
                          dynamic_inflow=args.dynamic_inflow,
                          decay_periods=decay, trim_state=args.trim_state,
                          record_shape=bool(args.animate),
                          solution_file=solution)
    if args.view:
        from rotorlag.analysis.release import view_in_exudyn
        view_in_exudyn(result.model, solution)
    data = result.to_dict()
    if args.plot:
        result.plot(args.plot)
    if args.animate:
        from rotorlag.plots import animate_release
        animate_release(result, args.animate)
    if args.save:
        result.save(args.save)
    if args.json:
        print(json.dumps(data))
        return 0
    fit, lin = data["fit"], data["linearized"]
    print(f"release test of {config.name} ({blade.name}), collective "
          f"{args.collective:g} deg, tip force {args.force:g} N")
    print(f"  FFT + log decrement: {data['frequency_hz']:.4f} Hz "
          f"({data['frequency_per_rev']:.4f}/rev), zeta "
          f"{damping_text(data['damping_ratio'])}")
    print(f"  damped-sine fit:     {fit['frequency_hz']:.4f} Hz, zeta "
          f"{damping_text(fit['damping_ratio'])}")
    print(f"  linearized (locked): {lin['frequency_hz']:.4f} Hz, zeta "
          f"{damping_text(lin['damping_ratio'])}")
    e = data["energy_balance"]
    d = e["dissipated_j"]
    print(f"  initial energy {data['potential_energy_j']:.3f} J; dissipated: "
          f"friction {d['friction']:.3f} J, airloads {d['aerodynamic']:.3f} "
          f"J, structural damping {d['structural_damping']:.3f} J; balance "
          f"residual {e['residual_j']:.2g} J")
    if data["decay"]:
        dec = data["decay"]
        decay = (f" ({data['friction_work_ratio_decay']:.3f} until decay: "
                 f"{dec['periods']:.1f} periods, ended by {dec['stop']}; "
                 f"{data['friction_work_ratio_decay_stored']:.3f} of the "
                 f"stored {data['stored_energy_j']:.3f} J)")
    else:
        decay = ""
    print(f"  friction work / initial energy {data['friction_work_ratio']:.3f}"
          f" over {args.periods:g} periods{decay}; "
          f"{data['simulated_time_s']:.3f} s simulated in "
          f"{data['wall_time_s']:.2f} s")
    for caution in data["cautions"]:
        print(f"  caution: {caution}")
    return 0
