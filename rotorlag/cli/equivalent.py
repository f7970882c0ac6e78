"""``rotorlag equivalent``: the attachment's equivalent spring and damper
over amplitude, as a table for other rotor codes."""
from __future__ import annotations

import json
import math

import numpy as np

from rotorlag.cli.common import (UsageError, configuration, model_arguments,
                                 parse_list, parse_sequence, writable)
from rotorlag.inputs.blade_file import load_blade


def add_parser(sub):
    p = sub.add_parser("equivalent", help="the root attachment's equivalent "
                       "spring and damper over amplitude (describing "
                       "functions), as JSON or CSV")
    model_arguments(p, "Mod")
    p.add_argument("--collective", required=True, metavar="DEG,...",
                   help="collective pitch [deg]; several: a table over "
                        "collective and rotor speed")
    p.add_argument("--omega", metavar="W,...",
                   help="rotor speed [rad/s] (default the blade's); "
                        "several: as --collective")
    p.add_argument("--amplitudes", metavar="LIST|START:STOP:COUNT",
                   help="tip lead amplitudes [m]: a list, or "
                        "START:STOP:COUNT (COUNT values, ends included; "
                        "default 15 from 0.002 to 0.1, geometric)")
    p.add_argument("--joint-amplitudes", metavar="DEG,...",
                   help="joint amplitudes [deg] instead of tip amplitudes")
    p.add_argument("--json", action="store_true")
    p.add_argument("--csv", metavar="FILE",
                   help="write the table as CSV ('-': to stdout)")
    return p


def run(args):
    from rotorlag.analysis.equivalent import equivalent_map, table_csv
    if args.csv and args.csv != "-":
        writable(args.csv, "csv")
    blade = load_blade(args.blade)
    config = configuration(args, blade)
    collectives = parse_list(args.collective, "--collective")
    speeds = ([None] if args.omega is None
              else parse_list(args.omega, "--omega"))
    for w in speeds:
        if w is not None and not (math.isfinite(w) and w > 0):
            raise UsageError(f"--omega {w:g}: the rotor speed must be "
                             f"positive [rad/s]")
    if args.amplitudes and args.joint_amplitudes:
        raise UsageError("--amplitudes and --joint-amplitudes: give one")
    joint = (np.radians(parse_list(args.joint_amplitudes,
                                   "--joint-amplitudes"))
             if args.joint_amplitudes else None)
    amplitudes = None
    if joint is None:
        amplitudes = (np.geomspace(0.002, 0.1, 15) if args.amplitudes is None
                      else parse_sequence(args.amplitudes, "--amplitudes",
                                          "m"))
    results = equivalent_map(blade, config, np.radians(collectives), speeds,
                             amplitudes, joint, n_elements=args.elements)
    if args.csv:
        text = table_csv(results)
        if args.csv == "-":
            print(text, end="")
        else:
            with open(args.csv, "w") as f:
                f.write(text)
    if args.json:
        print(json.dumps(results[0].to_dict() if len(results) == 1 else
                         [r.to_dict() for r in results]))
        return 0
    if args.csv == "-":
        return 0
    for result in results:
        _print_table(config, blade, result)
    return 0


def _print_table(config, blade, result):
    print(f"equivalent damper of {config.name} ({blade.name}), collective "
          f"{math.degrees(result.collective):g} deg, {result.rotor_speed:g} "
          f"rad/s (lead positive; k in phase, k_loss = D / (pi a^2), c = "
          f"k_loss / w)")
    print("  joint [deg]  tip [m]  k [N m/rad]  k_loss [N m/rad]  "
          "c [N m s/rad]  lag [Hz]  zeta")
    for row in zip(*result.columns().values()):
        a, tip, k, loss, c, f, zeta, _ = row
        print(f"  {a:11.4f}  {tip:7.4f}  {k:11.4g}  {loss:16.4g}  "
              f"{c:13.4g}  {f:8.4f}  {zeta:.4f}")
