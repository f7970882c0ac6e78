"""Command line: ``rotorlag blade``, ``campbell``, ``trim``,
``hysteresis``, ``backbone``, ``release``, ``calibrate``, ``study`` and
``resonance``.

Degrees and per-rev appear only here, at the edge; the package works in SI.

- :mod:`.common`: what the commands share (model options, lists and
  ranges, the configuration, output checks);
- one module per command, named as the command: ``add_parser(sub)`` adds
  its parser (and returns it), ``run(args)`` runs it (and returns the exit
  status);
- here: :func:`build_parser`, :func:`main` and the case scripts'
  :func:`run_case`.
"""
from __future__ import annotations

import argparse
import importlib
import sys

from rotorlag.cli.blade import blade_summary
from rotorlag.cli.common import check_outputs, join_negative_values
from rotorlag.errors import InputError

#: The commands in the order of ``rotorlag --help``; a new command is a
#: module of this package and its name here.
COMMANDS = ("blade", "campbell", "trim", "hysteresis", "backbone", "release",
            "calibrate", "study", "resonance", "equivalent")

#: Function arguments whose command-line option is not ``--`` + the name.
OPTIONS = {"collectives_deg": "--collective", "forces_n": "--force",
           "n_elements": "--elements", "configs": "--config",
           "configurations_file": "--configs", "steps_per_quarter": "--steps",
           "load_radius": "--radius"}

__all__ = ["COMMANDS", "blade_summary", "build_parser", "main", "run_case"]


def build_parser():
    parser = argparse.ArgumentParser(
        prog="rotorlag",
        description="Lead-lag dynamics of hingeless rotor blades with a "
                    "frictional root attachment.")
    from rotorlag import __version__
    parser.add_argument("--version", action="version",
                        version=f"rotorlag {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        command = importlib.import_module(f"rotorlag.cli.{name}")
        command.add_parser(sub).set_defaults(func=command.run)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(join_negative_values(
        sys.argv[1:] if argv is None else argv))
    try:
        check_outputs(args)
        return args.func(args)
    except InputError as err:
        print(f"rotorlag: error: {err.for_command_line(OPTIONS)}",
              file=sys.stderr)
        return 2
    except RuntimeError as err:
        # a solver that gives up (exudyn.SolverError) on valid input: say
        # so, with Exudyn's reason, and exit 1
        if not type(err).__module__.startswith("exudyn"):
            raise
        print(f"rotorlag: the computation failed: {err}", file=sys.stderr)
        return 1


def run_case(configs, argv=None):
    """The case scripts (``cases/*.py``): ``rotorlag study --config
    CONFIGS`` (default ``--out out/<name>``) with the script's arguments
    ``argv`` (default ``sys.argv[1:]``; ``--fast`` stands for the grid
    :data:`rotorlag.study.grid.FAST`, in this process); returns the exit
    status."""
    from rotorlag.study.grid import FAST
    argv = list(sys.argv[1:] if argv is None else argv)
    name = configs[0].lower() if len(configs) == 1 else "compare"
    fast = "--fast" in argv
    argv = [a for a in argv if a != "--fast"]
    if "--out" not in argv:
        argv += ["--out", f"out/{name}"]
    if fast:
        argv += ["--collective", ",".join(map(str, FAST["collectives"])),
                 "--force", ",".join(map(str, FAST["forces"])),
                 "--periods", str(FAST["periods"]), "--steps-per-period",
                 str(FAST["steps_per_period"]), "--decay-periods",
                 str(FAST["decay_periods"]), "--workers", "1",
                 "--no-progress"]
    return main(["study", "--config", ",".join(configs), *argv])
