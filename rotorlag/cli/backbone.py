"""``rotorlag backbone``: lag frequency and damping over amplitude from
describing functions of the root."""
from __future__ import annotations

import math

import numpy as np

from rotorlag.cli.common import (configuration, model_arguments, parse_list,
                                 parse_sequence)
from rotorlag.inputs.blade_file import load_blade
from rotorlag.physics.linear import damping_text


def add_parser(sub):
    p = sub.add_parser("backbone", help="lag frequency and damping over "
                                        "amplitude from describing "
                                        "functions of the root")
    model_arguments(p, "Mod")
    p.add_argument("--collective", type=float, required=True,
                   help="collective pitch [deg]")
    p.add_argument("--amplitudes", metavar="LIST|START:STOP:COUNT",
                   help="tip lead amplitudes [m]: a list, or "
                        "START:STOP:COUNT (COUNT values, ends included; "
                        "default 20 from 0.002 to 0.2, geometric)")
    p.add_argument("--release", metavar="FORCE,...",
                   help="also run release tests at these tip forces [N] "
                        "until decay and overlay their per-cycle frequency "
                        "and damping")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE")
    return p


def run(args):
    from rotorlag.analysis.backbone import backbone, with_releases
    from rotorlag.analysis.release import check_force
    blade = load_blade(args.blade)
    config = configuration(args, blade)
    amplitudes = np.geomspace(0.002, 0.2, 20) if args.amplitudes is None \
        else parse_sequence(args.amplitudes, "--amplitudes", "m")
    forces = (parse_list(args.release, "--release") if args.release
              else [])
    for force in forces:
        check_force(force, "release")
    result = backbone(blade, config, math.radians(args.collective),
                      amplitudes, n_elements=args.elements)
    if forces:
        result = with_releases(result, blade, config, forces,
                               n_elements=args.elements)
    if args.plot:
        result.plot(args.plot)
    if args.json:
        print(result.to_json())
        return 0
    print(f"describing-function backbone of {config.name} ({blade.name}), "
          f"collective {args.collective:g} deg; linearized lag mode "
          f"{result.tangent['frequency_hz']:.4f} Hz, zeta "
          f"{damping_text(result.tangent['damping_ratio'])}")
    print("  tip lead [m]  frequency [Hz]  [/rev]  damping  joint [deg]  "
          "sticking")
    joint = result.joint_amplitude
    for i, a in enumerate(result.amplitude):
        j = "-" if joint is None else f"{math.degrees(joint[i]):.4f}"
        st = "-" if result.sticking is None else f"{result.sticking[i]:.3f}"
        print(f"  {a:12.5f}  {result.frequency_hz[i]:14.4f}  "
              f"{result.frequency_per_rev[i]:.4f}  "
              f"{damping_text(result.damping_ratio[i], '7.4f')}  "
              f"{j:>11s}  {st:>8s}")
    return 0
