"""What the commands share: the options of the model, lists and ranges of
values, the configuration ``--config`` names, warnings on stderr and the
check of output paths before anything is computed."""
from __future__ import annotations

import math
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from rotorlag.errors import InputError
from rotorlag.inputs.blade import default_blade_path
from rotorlag.physics.friction import TRIM_STATES


class UsageError(InputError):
    """A command-line value that cannot be used."""


def blade_argument(p):
    """--blade, the shipped blade by default."""
    p.add_argument("--blade", default=str(default_blade_path()),
                   help="blade TOML, structural CSV or BModes .bmi deck "
                        "(default: the shipped "
                        "Bo105-class blade)")


def elements_argument(p):
    """--elements, 9 by default."""
    p.add_argument("--elements", type=int, default=9,
                   help="flexible beam elements (default 9)")


def model_arguments(p, config=None, config_help=None):
    """--blade, --config, --configs and --elements, shared by commands
    (no --config and --configs with ``config=False``)."""
    blade_argument(p)
    if config is not False:
        p.add_argument("--config", default=config,
                       help=config_help or "configuration name")
        p.add_argument("--configs", metavar="FILE",
                       help="configurations TOML, or a shipped set: "
                            "default (the root model tuned to the paper's "
                            "findings, the default), calibrated, broad, "
                            "wide or backlash")
    elements_argument(p)


def trim_state_argument(p):
    """--trim-state, relaxed by default."""
    p.add_argument("--trim-state", choices=TRIM_STATES, default="relaxed",
                   help="state of a frictional root at the trim: relaxed "
                        "(default: the frictionless trim, sliders "
                        "unstressed) or virgin (sliders loaded from zero "
                        "along the trim)")


def configuration(args, blade):
    """The configuration ``--config`` names in ``--configs`` (Lin2's factor
    resolved for ``blade`` and ``--elements``), or None without
    ``--config``; a ``--configs`` file is read (and checked) either way."""
    from rotorlag.analysis.lin2 import resolved
    from rotorlag.inputs.configurations import (get_configuration,
                                                load_configurations)
    if not args.config:
        if args.configs:
            load_configurations(args.configs)
        return None
    config = get_configuration(args.config, args.configs)
    warn_foreign_blade(blade, [config], args.configs)
    return resolved(blade, config, args.elements)


def warn_foreign_blade(blade, configs, configs_file):
    """Say on stderr when a shipped set's root model, tuned to the shipped
    Bo105-class rotor, is applied to another blade."""
    from rotorlag.inputs.configurations import foreign_blade_warning
    message = foreign_blade_warning(blade, configs, configs_file)
    if message:
        print(f"rotorlag: warning: {message}", file=sys.stderr, flush=True)


def print_warning(message, category, filename, lineno, file=None,
                  line=None):
    """A library warning as one line of the command's stderr (a
    ``warnings.showwarning``)."""
    print(f"rotorlag: warning: {message}", file=sys.stderr, flush=True)


def parse_sequence(text, option, unit):
    """Values from ``"a,b,c"`` or ``"START:STOP:COUNT"`` (``COUNT``
    equally spaced values, ends included: a whole number, not a step)."""
    usage = (f"{option} '{text}': expected a list 'a,b,c' or "
             f"'start:stop:count' (count values, ends included) [{unit}]")
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            values = [float(start), float(stop)]
            number = float(count)
        else:
            values = [float(v) for v in text.split(",")]
    except ValueError:
        raise UsageError(usage) from None
    if not all(math.isfinite(v) for v in values):
        raise UsageError(f"{option} '{text}': the values must be finite "
                         f"numbers [{unit}]")
    if ":" not in text:
        return np.array(values)
    if not (number >= 1 and number == int(number)):
        raise UsageError(f"{option} '{text}': in START:STOP:COUNT, COUNT "
                         f"= {count} must be a whole number of values (at "
                         f"least 1, ends included), not a step as in study "
                         f"--collective START:STOP:STEP [{unit}]")
    return np.linspace(values[0], values[1], int(number))


def parse_omega(text, nominal):
    """Rotor speeds [rad/s] from ``"a,b,c"`` or ``"start:stop:count"``.

    Without text: 13 speeds from 0 to 1.2 times the nominal speed.
    """
    if text is None:
        if not nominal:
            raise UsageError("the blade has no nominal rotor speed: give "
                             "--omega")
        return np.linspace(0.0, 1.2 * nominal, 13)
    return parse_sequence(text, "--omega", "rad/s")


def parse_list(text, option):
    """Numbers from ``"a,b,c"``."""
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise UsageError(f"{option} '{text}': expected numbers separated by "
                         f"commas") from None
    return values


#: Options that name files and directories the command writes.
FIGURES = ("plot", "shapes")
FILES = ("table", "shapes_table", "toml", "animate", "exudyn_solution")
DIRECTORIES = ("save", "export_bmodes", "out")


def writable(path, option, directory=False):
    """Refuse an output path before anything is computed."""
    path = Path(path)
    flag = "--" + option.replace("_", "-")
    target = path if path.exists() else path.parent
    if path.exists() and directory and not path.is_dir():
        raise UsageError(f"{flag} {path}: is a file, not a directory")
    if path.exists() and not directory and path.is_dir():
        raise UsageError(f"{flag} {path}: is a directory, not a file")
    if not target.exists() and not directory:
        raise UsageError(f"{flag} {path}: the directory {target} does not "
                         f"exist")
    while not target.exists():
        target = target.parent
    try:       # a real write: access() says yes to root on a read-only fs
        if target.is_dir():
            tempfile.TemporaryFile(dir=target).close()
        else:
            open(target, "ab").close()
    except OSError as err:
        raise UsageError(f"{flag} {path}: {target} is not writable "
                         f"({err.strerror})") from None


def check_outputs(args):
    """Every output path of the command is writable, every figure's suffix
    a format matplotlib writes: checked before computing."""
    for name in FIGURES + FILES + DIRECTORIES:
        value = getattr(args, name, None)
        if value is None:
            continue
        writable(value, name, directory=name in DIRECTORIES)
        if name in FIGURES:
            from matplotlib.figure import Figure
            formats = Figure().canvas.get_supported_filetypes()
            suffix = str(value).rsplit(".", 1)[-1].lower() \
                if "." in str(value) else ""
            if suffix not in formats:
                raise UsageError(f"--{name} {value}: not a figure format "
                                 f"(use one of {', '.join(sorted(formats))})")
    if getattr(args, "view", False) and sys.platform.startswith("linux") \
            and not (os.environ.get("DISPLAY")
                     or os.environ.get("WAYLAND_DISPLAY")):
        raise UsageError("--view: no display (DISPLAY is not set); write the "
                         "motion with --exudyn-solution FILE and replay it "
                         "where there is one (docs/release.md)")
    movie = getattr(args, "animate", None)
    if movie is not None:
        suffix = str(movie).rsplit(".", 1)[-1].lower()
        from matplotlib import animation
        if suffix not in ("gif", "mp4"):
            raise UsageError(f"--animate {movie}: not a movie format (use "
                             f".gif, or .mp4 with ffmpeg)")
        if suffix == "mp4" and not animation.writers.is_available("ffmpeg"):
            raise UsageError(f"--animate {movie}: .mp4 needs ffmpeg, which "
                             f"is not installed; use .gif")


def join_negative_values(argv):
    """``--omega -10,20`` as ``--omega=-10,20``: argparse would read a
    value starting with a minus sign as an option."""
    out = list(argv)
    for i in range(len(out) - 1):
        if out[i].startswith("--") and "=" not in out[i] and \
                len(out[i + 1]) > 1 and out[i + 1][0] == "-" and \
                (out[i + 1][1].isdigit() or out[i + 1][1] == "."):
            out[i:i + 2] = [f"{out[i]}={out[i + 1]}", ""]
    return [a for a in out if a != ""]
