"""``rotorlag study``: release tests of configurations over collectives and
forces, in parallel, resumable (docs/study.md)."""
from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

from rotorlag.analysis.defaults import DECAY_PERIODS
from rotorlag.cli.common import (UsageError, blade_argument,
                                 elements_argument, parse_sequence,
                                 print_warning, trim_state_argument,
                                 warn_foreign_blade)
from rotorlag.inputs.blade_file import load_blade


def add_parser(sub):
    p = sub.add_parser("study", help="release tests of configurations over "
                                     "collectives and forces, in parallel, "
                                     "resumable (docs/study.md)")
    blade_argument(p)
    p.add_argument("--config", metavar="NAMES",
                   help="configuration names, comma-separated (default "
                        "Lin,Lin2,Mod,ModNoFrict,ModLinStiff)")
    p.add_argument("--configs", "--configs-file", dest="configs",
                   metavar="FILE",
                   help="configurations TOML, or a shipped set: default "
                        "(the default), calibrated, broad, wide or "
                        "backlash")
    p.add_argument("--collective", metavar="LIST|START:STOP:STEP",
                   help="collectives [deg]: a list, or START:STOP:STEP "
                        "(values STEP apart, STOP included when on the "
                        "grid; default 8:20:1)")
    p.add_argument("--force", metavar="LIST",
                   help="in-plane tip forces [N] (default 150,1000)")
    p.add_argument("--force-sweep", action=argparse.BooleanOptionalAction,
                   default=None,
                   help="add the forces 150,300,500,700,1000 N at 9, 13, 17 "
                        "deg (the amplitude trends of the mechanism "
                        "findings; default: with the full default grid "
                        "only, 45 more points)")
    p.add_argument("--out", default="study", metavar="DIR",
                   help="output directory (default study/)")
    p.add_argument("--workers", type=int, default=None,
                   help="local worker processes (default: the CPU count; 1 "
                        "runs in this process)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="run on a Dask cluster, e.g. tcp://host:8786 "
                        "(pip install rotorlag[dask])")
    p.add_argument("--quick", action="store_true",
                   help="reduced grid: collective 8,14,20, 100 steps a "
                        "period (about 14 s on 2 cores)")
    p.add_argument("--steps-per-period", type=int, default=None,
                   help="time steps per lag period (default 200, --quick "
                        "100)")
    p.add_argument("--periods", type=float, default=None,
                   help="record length in lag periods (default 3)")
    elements_argument(p)
    p.add_argument("--decay-periods", type=float, default=DECAY_PERIODS,
                   metavar="P",
                   help="the records of the friction configurations go on "
                        "until decay, at most P periods (default %(default)g)")
    p.add_argument("--no-decay", action="store_true",
                   help="no records until decay (window only)")
    trim_state_argument(p)
    p.add_argument("--restart", action="store_true",
                   help="discard the points of an earlier study in DIR")
    p.add_argument("--dynamic-inflow", action="store_true",
                   help="Pitt-Peters uniform inflow in the release tests "
                        "(default frozen at the trim)")
    p.add_argument("--backbone", action="store_true",
                   help="also map lag frequency and damping over collective "
                        "x amplitude from describing functions "
                        "(backbone.csv, backbone_map.png; seconds)")
    p.add_argument("--backbone-only", action="store_true",
                   help="the describing-function map without the release "
                        "tests")
    p.add_argument("--amplitudes", metavar="LIST|START:STOP:COUNT",
                   help="tip lead amplitudes of the map [m], with "
                        "--backbone or --backbone-only: a list, or "
                        "START:STOP:COUNT (COUNT values, ends included; "
                        "default 12 from 0.002 to 0.2, geometric)")
    p.add_argument("--no-report", action="store_true",
                   help="skip the figures, Table 1 and comparison.md")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bar or per-point lines")
    return p


def run(args):
    from rotorlag.inputs.configurations import (NAMES, configurations_path,
                                                load_configurations,
                                                load_provenance)
    from rotorlag.study import (StudyInterrupted, parse_values, point_name,
                                run_study)
    configs_file = args.configs
    if configs_file is not None and not configurations_path(
            configs_file).exists() and \
            all(c in load_configurations() for c in configs_file.split(",")):
        raise UsageError(f"--configs '{configs_file}' is the configurations "
                         f"TOML file, as in the other commands; choose "
                         f"configurations with --config {configs_file}")
    available = load_configurations(configs_file)
    names = list(NAMES) if args.config is None else \
        [c.strip() for c in args.config.split(",")]
    collectives = None if args.collective is None else \
        parse_values(args.collective, "--collective", "deg")
    forces = None if args.force is None else \
        parse_values(args.force, "--force", "N")
    decay = None if args.no_decay else args.decay_periods
    amplitudes = None
    if args.amplitudes is not None and not (args.backbone
                                            or args.backbone_only):
        raise UsageError(f"--amplitudes {args.amplitudes}: the amplitudes "
                         f"of the describing-function map, used only with "
                         f"--backbone or --backbone-only")
    if args.backbone or args.backbone_only:
        from rotorlag.analysis.backbone import check_amplitudes
        from rotorlag.study.backbone_map import AMPLITUDES
        amplitudes = AMPLITUDES if args.amplitudes is None else \
            parse_sequence(args.amplitudes, "--amplitudes", "m")
        check_amplitudes(amplitudes, load_blade(args.blade).radius)
    warn_foreign_blade(load_blade(args.blade),
                        [available[n] for n in names if n in available],
                        configs_file)
    if args.backbone_only:
        return _study_backbone(args, names, available, collectives,
                               amplitudes, {})
    start = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.showwarning = print_warning
            records = run_study(
                args.out, names, collectives, forces, workers=args.workers,
                scheduler=args.scheduler, blade=args.blade,
                configurations_file=configs_file,
                steps_per_period=args.steps_per_period, periods=args.periods,
                n_elements=args.elements, dynamic_inflow=args.dynamic_inflow,
                trim_state=args.trim_state, decay_periods=decay,
                quick=args.quick, force_sweep=args.force_sweep,
                progress=not args.no_progress, restart=args.restart)
    except StudyInterrupted as err:
        print(f"rotorlag: {err}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print(f"rotorlag: interrupted before any point ran; rerun the same "
              f"command to resume (nothing of {args.out} is lost)",
              file=sys.stderr)
        return 130
    wall = time.perf_counter() - start
    failed = records.failed
    runner = records.runner
    s = records.settings
    factors = "".join(f", {k} root lag factor {v:.4f}"
                      for k, v in s["root_lag_factors"].items())
    runner = f" {runner}" if runner else ""
    print(f"study {args.out}: {len(records)} points ({records.computed} run "
          f"now{runner}, {records.reused} kept from an earlier run) in "
          f"{wall:.1f} s; {s['steps_per_period']} steps a period, "
          f"{s['periods']:g} periods{factors}"
          + (" (--quick grid)" if args.quick else ""))
    print(f"  ok {len(records) - len(failed)}, failed {len(failed)}")
    for rec in failed:
        inp = rec["inputs"]
        name = point_name(inp["config"], inp["collective_deg"], inp["force_n"])
        print(f"  FAILED {name}: {(rec['error'] or '').splitlines()[0]} "
              f"({Path(args.out) / 'points' / (name + '.json')})")
    if failed:
        print("  rerun the same command to retry the failed points")
    print(f"  summary: {Path(args.out) / 'summary.csv'}")
    if not args.no_report:
        from rotorlag.report import write_report
        from rotorlag.study import summary_rows
        paths = write_report(args.out, summary_rows(records),
                             load_blade(args.blade), available,
                             records.settings, load_provenance(configs_file))
        print(f"  report: {', '.join(p.name for p in paths.values())} "
              f"(the paper's findings against ours: "
              f"{paths['comparison']})")
    if args.backbone:
        _study_backbone(args, names, available, collectives, amplitudes,
                        s["root_lag_factors"])
    return 1 if failed else 0


def _study_backbone(args, names, available, collectives, amplitudes,
                    factors):
    """The describing-function map of the study's configurations and
    collectives (Lin2's factor from the study, else matched here)."""
    import dataclasses
    from rotorlag.analysis.lin2 import resolved
    from rotorlag.study.backbone_map import backbone_map, write_backbone_map
    from rotorlag.study.grid import DEFAULT_COLLECTIVES, QUICK
    blade = load_blade(args.blade)
    if collectives is None:
        collectives = QUICK["collectives"] if args.quick \
            else DEFAULT_COLLECTIVES
    configs = []
    for name in names:
        config = available[name]
        if name in factors:
            config = dataclasses.replace(config,
                                         root_lag_factor=factors[name])
        configs.append(resolved(blade, config, args.elements))
    start = time.perf_counter()
    rows = backbone_map(blade, configs, collectives, amplitudes,
                        args.elements, args.workers)
    paths = write_backbone_map(args.out, rows)
    failed = sum(r["status"] != "ok" for r in rows)
    print(f"backbone map {Path(args.out)}: {len(configs)} configurations x "
          f"{len(collectives)} collectives x {len(amplitudes)} amplitudes "
          f"in {time.perf_counter() - start:.1f} s ({failed} failed): "
          f"{paths['table']}, {paths['figure']}")
    return 1 if failed else 0
