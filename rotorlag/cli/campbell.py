"""``rotorlag campbell``: Campbell diagram and mode shapes, in vacuo or
with airloads."""
from __future__ import annotations

import math
import sys
import time

import numpy as np

from rotorlag.cli.common import (UsageError, configuration, model_arguments,
                                 parse_omega)
from rotorlag.inputs.blade_file import load_blade
from rotorlag.physics.linear import damping_text

#: From this many elements a Campbell diagram reports each speed (one takes
#: about 0.3 s at 40 elements, 2 s at 100 and 11 s at 200).
PROGRESS_ELEMENTS = 60


def add_parser(sub):
    p = sub.add_parser("campbell", help="Campbell diagram and mode shapes, in "
                                        "vacuo or with airloads (--aero)")
    model_arguments(p, None,
                    "configuration name (default: the clamped blade); "
                    "joint configurations are linearized with the sliders "
                    "sticking")
    p.add_argument("--omega", metavar="LIST|START:STOP:COUNT",
                   help="rotor speeds [rad/s]: a list, or START:STOP:COUNT "
                        "(COUNT values, ends included; default 0 to 1.2 "
                        "nominal, 13 speeds)")
    p.add_argument("--collective", type=float, default=0.0,
                   help="collective pitch [deg]")
    p.add_argument("--modes", type=int, default=6, help="modes to report")
    p.add_argument("--json", action="store_true",
                   help="print one JSON object (schema in README)")
    p.add_argument("--plot", metavar="FILE", help="Campbell figure")
    p.add_argument("--table", metavar="FILE", help="CSV table")
    p.add_argument("--shapes", metavar="FILE",
                   help="mode shapes at the nominal speed (figure; with "
                        "--aero the aeroelastic modes)")
    p.add_argument("--shapes-table", metavar="FILE",
                   help="the same mode shapes as a table: .json, or CSV "
                        "(radius, then flap, lag and torsion per mode)")
    p.add_argument("--aero", action="store_true",
                   help="linearize about the hover trim with airloads; the "
                        "table then shows each mode's damping ratio too "
                        "(negative: unstable)")
    p.add_argument("--tip-loss", action="store_true",
                   help="Prandtl tip loss (with --aero or trim)")
    return p


def run(args):
    from rotorlag.analysis.modal import campbell
    from rotorlag.analysis.release import check_collective_deg
    blade = load_blade(args.blade)
    root = None
    config = configuration(args, blade)
    if config is not None:
        from rotorlag.model.build import root_strategy, softened_blade
        blade = softened_blade(blade, config)
        root = root_strategy(config, blade)
    omega = parse_omega(args.omega, blade.rotor_speed)
    _check_speeds(omega)
    check_collective_deg(args.collective)
    if args.modes < 1:
        raise UsageError.of("modes", args.modes, "expected at least 1")
    aero = None
    if args.aero:
        from rotorlag.physics.aero import AeroSettings
        aero = AeroSettings(tip_loss=args.tip_loss)
    result = campbell(blade, omega, math.radians(args.collective), args.modes,
                      args.elements, root, aero=aero,
                      progress=_speed_progress(len(omega), args.elements))
    if args.plot:
        result.plot(args.plot)
    if args.table:
        result.write_table(args.table)
    modes = result.reference
    if args.shapes:
        from rotorlag.plots import plot_mode_shapes
        plot_mode_shapes(modes, result.labels, args.shapes)
    if args.shapes_table:
        modes.write_shapes(args.shapes_table, result.labels)
    if args.json:
        print(result.to_json())
    else:
        print(f"Campbell diagram of {blade.name}, collective "
              f"{args.collective:g} deg, {args.elements} elements, "
              f"{'hover trim with airloads' if args.aero else 'in vacuo'}")
        print("omega [rad/s] " + " ".join(f"{lab:>10s}" for lab in
                                          result.labels) + "   [Hz]")
        for j, w in enumerate(result.omega):
            print(f"{w:13.3f} " + " ".join(f"{f:10.3f}" for f in
                                           result.frequency_hz[:, j]))
        if args.aero:
            _print_damping(result)
        for name, path in [("figure", args.plot), ("table", args.table),
                           ("mode shapes", args.shapes),
                           ("mode shape table", args.shapes_table)]:
            if path:
                print(f"{name}: {path}")
    return 0


def _check_speeds(omega):
    if np.any(omega < 0) or np.any(omega > 500):
        raise UsageError(f"--omega: speeds must lie in 0-500 rad/s, got "
                         f"{omega.min():g} to {omega.max():g} (rpm given?)")


def _print_damping(result):
    """The Campbell table's damping ratios (with airloads), negative ones
    marked unstable."""
    cells = [[damping_text(z) for z in result.damping_ratio[:, j]]
             for j in range(len(result.omega))]
    width = max([10] + [len(c) for row in cells for c in row])
    print("omega [rad/s] " + " ".join(f"{lab:>{width}s}" for lab in
                                      result.labels) + "   [damping ratio]")
    for w, row in zip(result.omega, cells):
        print(f"{w:13.3f} " + " ".join(f"{c:>{width}s}" for c in row))


def _speed_progress(n_speeds, n_elements):
    """A progress callback printing each speed's time and what is left on
    stderr, for diagrams large enough to wait for; None otherwise."""
    if n_elements < PROGRESS_ELEMENTS:
        return None
    start, done = time.perf_counter(), []

    def report(omega):
        done.append(omega)
        spent = time.perf_counter() - start
        left = spent / len(done) * (n_speeds - len(done))
        print(f"campbell: {omega:.3f} rad/s ({len(done)}/{n_speeds}), "
              f"{spent:.0f} s, about {left:.0f} s left", file=sys.stderr,
              flush=True)
    return report
