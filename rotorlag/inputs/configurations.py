"""Named blade configurations (paper section 5): Lin, Lin2, Mod, ModNoFrict,
ModLinStiff (and ModLocked), read from a TOML file.

- Lin: clamped blade, nominal stiffness.
- Lin2: clamped, the root's edgewise (lag) stiffness scaled by
  ``root_lag_factor``; ``"auto"`` picks the factor so that Lin2's lag
  frequency equals that of ``match_config`` at ``match_collective_deg``.
  The matched frequency is that of the release test of ``match_config``
  at ``match_collective_deg`` and ``match_force_n`` (the paper compares
  Lin2 with Mod at the small force); without ``match_force_n``, the
  linearization of ``match_config`` about the trim with its sliders sliding.
- Mod: the full root model (joint, nonlinear spring, Iwan friction).
- ModNoFrict: joint with the nonlinear spring only.
- ModLinStiff: joint with a linear spring equal to the soft regime, plus
  friction.
- ModLocked: the joint locked at its trim angle (paper Fig. 16 b).

The shipped sets are ``rotorlag/data/configurations.toml`` (``default``)
and ``configurations_calibrated.toml`` (``calibrated``); the header of each
documents the format and the provenance of its root model. This module
reads them (data only); :func:`rotorlag.model.build.build_model` builds a
configuration's model and :mod:`rotorlag.analysis.lin2` resolves Lin2's
``"auto"`` factor.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

from rotorlag.errors import BladeDataError, InputError
from rotorlag.inputs.files import DATA, read_text, read_toml
from rotorlag.physics.friction import Attachment, Iwan, NonlinearSpring

NAMES = ("Lin", "Lin2", "Mod", "ModNoFrict", "ModLinStiff")

#: The keys a configurations file may hold, by table (anything else is
#: refused, naming the key and these).
TABLES = ("attachment", "config", "provenance")
ATTACHMENT_FIELDS = ("pivot_m", "root_end_m", "n_root_elements",
                     "pivot_offset_m", "spring", "friction", "damper")
DAMPER_FIELDS = ("c_nms_per_rad",)
SPRING_FIELDS = ("k_soft", "k_stiff", "transition_deg", "width_deg",
                 "center_deg")
FRICTION_FIELDS = ("k", "slip_nm", "mu", "lever_m")
CONFIG_FIELDS = ("root", "spring", "friction", "root_lag_factor",
                 "match_config", "match_collective_deg", "match_force_n",
                 "attachment")


#: Configuration sets shipped with the package, by name: ``default`` (the
#: root model tuned to the paper's findings), ``calibrated`` (the root
#: model calibrated from the shipped reference moment-angle data),
#: ``broad`` (the default before the third search), ``wide`` (a wide soft
#: region off centre, the other side of a trade-off) and ``backlash`` (the
#: held-out search's winner, a stiff side 31.5 times the soft one:
#: docs/attachment.md).
#: ``--configs NAME`` selects one.
SHIPPED = {"default": "configurations.toml",
           "calibrated": "configurations_calibrated.toml",
           "broad": "configurations_broad.toml",
           "wide": "configurations_wide.toml",
           "backlash": "configurations_backlash.toml"}


def default_configurations_path():
    return DATA / SHIPPED["default"]


def configurations_path(path=None):
    """The configurations file ``path``: a file, the name of a shipped set
    (:data:`SHIPPED`) or None (the default set)."""
    if path is None:
        return default_configurations_path()
    if str(path) in SHIPPED and not Path(path).exists():
        return DATA / SHIPPED[str(path)]
    return Path(path)


@dataclass(frozen=True)
class RootModel:
    """ROM geometry and laws from an ``[attachment.NAME]`` table.

    ``pivot`` [m] is the table's optional ``pivot_m``, None without it: the
    lag pivot only for a blade whose file gives no ``pivot_m`` (the blade's
    takes precedence; :func:`rotorlag.model.build.pivot_of` decides)."""

    pivot: float | None
    root_end: float
    n_root: int
    pivot_offset: float
    spring: NonlinearSpring
    friction: Iwan
    friction_coefficients: tuple | None
    lever: float
    name: str = "default"
    damper: float = 0.0


@dataclass(frozen=True)
class Configuration:
    """A named configuration (:func:`rotorlag.model.build.build_model`
    builds it for a blade)."""

    name: str
    root: str
    rom: RootModel | None = None
    spring: str = "nonlinear"
    friction: bool = True
    root_lag_factor: float | str = 1.0
    damper: bool = True
    match_config: str | None = None
    match_collective: float = 0.0
    match_force: float | None = None
    source: str = "<configurations>"

    @property
    def has_joint(self):
        return self.root in ("joint", "locked")

    @property
    def has_friction(self):
        """A free joint with friction (Mod, ModLinStiff)."""
        return self.root == "joint" and self.friction

    def attachment(self):
        """The :class:`Attachment` of a joint configuration (None if
        clamped)."""
        if not self.has_joint:
            return None
        rom = self.rom
        where = f"{self.source}: config.{self.name}"
        if self.spring != "none" and rom.spring is None:
            raise BladeDataError(
                f"{where}: spring = {self.spring!r} but attachment."
                f"{rom.name} has no [spring] table (spring = 'none' for a "
                f"hinge without one)")
        if self.friction and rom.friction is None:
            raise BladeDataError(
                f"{where}: friction = true but attachment.{rom.name} has no "
                f"[friction] table (friction = false)")
        spring = {"nonlinear": rom.spring,
                  "linear_soft": (rom.spring.linear_soft()
                                  if rom.spring is not None else None),
                  "none": None}[self.spring]
        friction = rom.friction if self.friction else None
        return Attachment(
            spring=spring, friction=friction,
            friction_coefficients=(rom.friction_coefficients
                                   if self.friction else None),
            lever=rom.lever, locked=self.root == "locked",
            damper=rom.damper if self.damper else 0.0)

    def sliding(self):
        """The same configuration with friction removed (sliding tangent)."""
        return dataclasses.replace(self, friction=False)

    def friction_scaled(self, factor):
        """The same configuration with every slip torque times ``factor``
        (its friction coefficients, or its constant slip torques), named
        ``"<name> friction x<factor>"``: the friction-torque variations
        of a study."""
        rom = self.rom
        if not self.has_friction or rom is None or rom.friction is None:
            raise BladeDataError(f"{self.source}: config.{self.name} has no "
                                 f"friction to scale")
        if not factor > 0:
            raise BladeDataError(f"friction factor {factor}: must be "
                                 f"positive")
        if rom.friction_coefficients is not None:
            rom = dataclasses.replace(rom, friction_coefficients=tuple(
                factor * mu for mu in rom.friction_coefficients))
        else:
            rom = dataclasses.replace(rom, friction=Iwan(
                rom.friction.k, [factor * t for t in rom.friction.slip]))
        return dataclasses.replace(
            self, rom=rom, name=f"{self.name} friction x{factor:g}")


def _number(table, key, where, default=None):
    value = table.get(key, default)
    if value is None or isinstance(value, bool) or \
            not isinstance(value, (int, float)):
        raise BladeDataError(f"{where}: field '{key}' = {value!r} should be "
                             f"a number")
    return float(value)


def _numbers(table, key, where):
    value = table.get(key)
    if not isinstance(value, list) or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool)
            for v in value):
        raise BladeDataError(f"{where}: field '{key}' = {value!r} should be "
                             f"a list of numbers")
    return [float(v) for v in value]


def _integer(table, key, where, default):
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int):
        raise BladeDataError(f"{where}: field '{key}' = {value!r} should be "
                             f"an integer")
    return value


def _known(table, known, where, kind="field"):
    """Refuse a key of ``table`` outside ``known`` (a misspelt key would
    otherwise leave its value at the default without a word)."""
    unknown = [key for key in table if key not in known]
    if unknown:
        raise BladeDataError(f"{where}: unknown {kind} '{unknown[0]}' (known: "
                             f"{', '.join(known)})")


def _tables(doc, key, where):
    """The ``[key.NAME]`` tables of a configurations file, each a table."""
    tables = doc.get(key, {})
    for name, table in tables.items():
        if not isinstance(table, dict):
            raise BladeDataError(f"{where}: {key}.{name} = {table!r} should "
                                 f"be a table [{key}.{name}]")
    return tables


def _check(ok, where, key, value, rule):
    if not ok:
        raise BladeDataError(f"{where}: field '{key}' = {value} {rule}")


def _spring(s, where):
    """The spring table, checked with the file's names and units."""
    where += ".spring"
    _known(s, SPRING_FIELDS, where)
    k_soft, k_stiff = _number(s, "k_soft", where), _number(s, "k_stiff",
                                                           where)
    transition = _number(s, "transition_deg", where)
    width = _number(s, "width_deg", where, 0.0)
    center = _number(s, "center_deg", where, 0.0)
    _check(k_soft > 0, where, "k_soft", k_soft, "must be positive [N m/rad]")
    _check(k_stiff > 0, where, "k_stiff", k_stiff,
           "must be positive [N m/rad]")
    _check(transition > 0, where, "transition_deg", transition,
           "must be positive [deg]")
    _check(0 <= width < 2 * transition, where, "width_deg", width,
           f"must lie in [0, 2 transition_deg) = [0, {2 * transition:g}) "
           f"[deg]")
    _check(abs(center) < transition - 0.5 * width, where, "center_deg",
           center, f"must lie inside the soft regime, |center_deg| < "
           f"transition_deg - width_deg / 2 = {transition - 0.5 * width:g} "
           f"[deg]")
    return NonlinearSpring(k_soft, k_stiff, math.radians(transition),
                           math.radians(width), math.radians(center))


def _friction(f, where):
    """(Iwan model, friction coefficients or None, lever [m]) of the friction
    table, checked with the file's names and units."""
    where += ".friction"
    _known(f, FRICTION_FIELDS, where)
    if "mu" in f and "slip_nm" in f:
        raise BladeDataError(f"{where}: fields 'slip_nm' and 'mu' give the "
                             f"slip torques twice: give one, not both")
    k = _numbers(f, "k", where)
    for i, v in enumerate(k):
        _check(v > 0, where, f"k[{i}]", v, "must be positive [N m/rad]")
    if "mu" in f:
        mu = _numbers(f, "mu", where)
        lever = _number(f, "lever_m", where)
        _check(len(mu) == len(k), where, "mu", mu,
               f"needs one entry per slider ({len(k)} in 'k')")
        for i, v in enumerate(mu):
            _check(v >= 0, where, f"mu[{i}]", v, "must not be negative")
        _check(lever > 0, where, "lever_m", lever, "must be positive [m]")
        return Iwan(k, [0.0] * len(k)), tuple(mu), lever
    slip = _numbers(f, "slip_nm", where)
    _check(len(slip) == len(k), where, "slip_nm", slip,
           f"needs one entry per slider ({len(k)} in 'k')")
    for i, v in enumerate(slip):
        _check(v >= 0, where, f"slip_nm[{i}]", v, "must not be negative [N m]")
    return Iwan(k, slip), None, 0.0


def _root_model(table, where, rom_name="default"):
    _known(table, ATTACHMENT_FIELDS, where)
    for name in ("spring", "friction", "damper"):
        if name in table and not isinstance(table[name], dict):
            raise BladeDataError(f"{where}: field '{name}' = "
                                 f"{table[name]!r} should be a table")
    spring = _spring(table["spring"], where) if "spring" in table else None
    friction, mu, lever = (_friction(table["friction"], where)
                           if "friction" in table else (None, None, 0.0))
    damper = 0.0
    if "damper" in table:
        d = table["damper"]
        _known(d, DAMPER_FIELDS, where + ".damper")
        damper = _number(d, "c_nms_per_rad", where + ".damper")
        _check(damper >= 0 and math.isfinite(damper), where + ".damper",
               "c_nms_per_rad", damper, "must be zero or positive [N m s/rad]")
    pivot = (_number(table, "pivot_m", where) if "pivot_m" in table
             else None)
    rom = RootModel(pivot=pivot,
                    root_end=_number(table, "root_end_m", where),
                    n_root=_integer(table, "n_root_elements", where, 4),
                    pivot_offset=_number(table, "pivot_offset_m", where, 0.0),
                    spring=spring, friction=friction,
                    friction_coefficients=mu, lever=lever, name=rom_name,
                    damper=damper)
    _check(rom.root_end > 0, where, "root_end_m", rom.root_end,
           "must be positive [m]")
    if rom.pivot is not None:
        _check(rom.pivot > 0, where, "pivot_m", rom.pivot,
               "must be positive [m]")
        _check(rom.root_end > rom.pivot, where, "root_end_m", rom.root_end,
               f"must lie outboard of pivot_m = {rom.pivot}")
    _check(rom.n_root >= 1, where, "n_root_elements", rom.n_root,
           "must be at least 1")
    return rom


def is_shipped(path=None):
    """Whether ``path`` (as :func:`configurations_path` takes it) is one of
    the shipped sets (:data:`SHIPPED`), whose root models are tuned to the
    shipped Bo105-class rotor."""
    try:
        resolved = configurations_path(path).resolve()
    except OSError:
        return False
    return any(resolved == (DATA / f).resolve() for f in SHIPPED.values())


def foreign_blade_warning(blade, configs, path=None):
    """The warning for a shipped set's root model (:func:`is_shipped`)
    applied to a blade other than the shipped one (by name), or None: the
    spring, friction, pivot offset and Lin2's matched factor were tuned to
    the Bo105-class rotor's published outcomes, not to this blade.
    ``configs``: the configurations used (those with a joint or a softened
    root carry the tuned root model)."""
    from rotorlag.inputs.blade import default_blade_name
    tuned = [c.name for c in configs
             if c.has_joint or c.root_lag_factor != 1.0]
    if not tuned or not is_shipped(path) or \
            blade.name == default_blade_name():
        return None
    return (f"the root model of {', '.join(tuned)} "
            f"({configurations_path(path).name}, a shipped set) was tuned to "
            f"the shipped {default_blade_name()} rotor, not to blade "
            f"'{blade.name}' ({blade.source}): its spring, friction, pivot "
            f"offset and root lag factor are the Bo105-class rotor's; give "
            f"your attachment's own with --configs FILE (docs/formats.md)")


def load_configurations(path=None):
    """All configurations of a TOML file or shipped set.

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A configurations TOML or the name of a shipped set (``default``,
        ``calibrated``); default the shipped default set
        (:func:`configurations_path`).

    Returns
    -------
    dict
        Name -> :class:`Configuration`, in the file's order.
    """
    path = configurations_path(path)
    doc = read_toml(path)
    _known(doc, TABLES, str(path), "table")
    roms = {name: _root_model(table, f"{path}: attachment.{name}", name)
            for name, table in _tables(doc, "attachment", path).items()}
    configs = {}
    for name, table in _tables(doc, "config", path).items():
        where = f"{path}: config.{name}"
        _known(table, CONFIG_FIELDS, where)
        root = table.get("root", "clamped")
        if root not in ("clamped", "joint", "locked"):
            raise BladeDataError(f"{where}: field 'root' = {root!r} should be "
                                 f"'clamped', 'joint' or 'locked'")
        friction = table.get("friction", root == "joint")
        if not isinstance(friction, bool):
            raise BladeDataError(f"{where}: field 'friction' = {friction!r} "
                                 f"should be true or false")
        rom_name = table.get("attachment", "default")
        if rom_name not in roms and (root != "clamped" or
                                     table.get("root_lag_factor", 1.0) != 1.0):
            raise BladeDataError(f"{where}: attachment '{rom_name}' is not "
                                 f"defined (have: {', '.join(roms)})")
        spring = table.get("spring", "nonlinear")
        if spring not in ("nonlinear", "linear_soft", "none"):
            raise BladeDataError(f"{where}: field 'spring' = {spring!r} should "
                                 f"be 'nonlinear', 'linear_soft' or 'none'")
        factor = table.get("root_lag_factor", 1.0)
        if factor != "auto":
            factor = _number(table, "root_lag_factor", where, 1.0)
            if not 0 < factor <= 1:
                raise BladeDataError(f"{where}: field 'root_lag_factor' = "
                                     f"{factor} must lie in (0, 1] or be "
                                     f"'auto'")
        elif table.get("match_config") not in doc.get("config", {}):
            raise BladeDataError(f"{where}: root_lag_factor = 'auto' needs "
                                 f"match_config naming a configuration, got "
                                 f"{table.get('match_config')!r}")
        configs[name] = Configuration(
            name=name, root=root, rom=roms.get(rom_name), spring=spring,
            friction=friction,
            root_lag_factor=factor, match_config=table.get("match_config"),
            match_collective=math.radians(_number(
                table, "match_collective_deg", where, 0.0)),
            match_force=(_number(table, "match_force_n", where)
                         if "match_force_n" in table else None),
            source=str(path))
        if configs[name].has_joint:
            configs[name].attachment()        # validate the combination
    return configs


#: The fields of a configurations file's ``[provenance]`` table.
PROVENANCE_FIELDS = {"summary": str, "candidates": int, "fitted": list,
                     "in_sample": list}


def load_provenance(path=None):
    """The ``[provenance]`` table of a configurations file or shipped set
    (what its root model was tuned to: ``summary``, the number of
    ``candidates`` the search judged, the findings ``fitted`` (a
    parameter solved for them) and ``in_sample`` (judged by the search:
    finding keys or group names of :mod:`rotorlag.report.findings`)), or
    None when the file states none."""
    path = configurations_path(path)
    table = read_toml(path).get("provenance")
    if table is None:
        return None
    where = f"{path}: provenance"
    if not isinstance(table, dict):
        raise BladeDataError(f"{where}: expected a table")
    for key, value in table.items():
        kind = PROVENANCE_FIELDS.get(key)
        if kind is None:
            raise BladeDataError(f"{where}: unknown field '{key}' (known: "
                                 f"{', '.join(PROVENANCE_FIELDS)})")
        if not isinstance(value, kind) or isinstance(value, bool) or (
                kind is list and not all(isinstance(v, str) for v in value)):
            raise BladeDataError(f"{where}: field '{key}' = {value!r} should "
                                 f"be {'a list of names' if kind is list else kind.__name__}")
    return table


def get_configuration(name, path=None):
    """The configuration called ``name``.

    Parameters
    ----------
    name : str
        Configuration name (case-sensitive), e.g. ``"Mod"``.
    path : str or pathlib.Path, optional
        As for :func:`load_configurations`.

    Returns
    -------
    Configuration
    """
    configs = load_configurations(path)
    if name not in configs:
        raise InputError.of("config", name, f"no configuration '{name}' "
                            f"in {configurations_path(path)} (have: "
                            f"{', '.join(configs)})")
    return configs[name]


def write_configurations(path, spring, iwan, friction_coefficients=None,
                         lever=None, note=""):
    """Write a configurations TOML that ``--configs`` takes: the shipped
    default set with its ``[attachment.default]`` laws replaced by
    ``spring`` and ``iwan`` (slip torques as given, or as
    ``friction_coefficients`` on ``lever`` [m]); the geometry (pivot, root
    elements, pivot offset) stays the shipped one. ``note`` goes into the
    header. Returns the path."""
    text = read_text(default_configurations_path())
    start = text.index("[attachment.default]")
    end = text.index("\n[", start + 1)
    rom = load_configurations()["Mod"].rom
    if friction_coefficients is None:
        friction = (f"k = [{', '.join(f'{k:.6g}' for k in iwan.k)}], "
                    f"slip_nm = [{', '.join(f'{t:.6g}' for t in iwan.slip)}]")
    else:
        friction = (f"k = [{', '.join(f'{k:.6g}' for k in iwan.k)}], "
                    f"mu = [{', '.join(f'{m:.6g}' for m in friction_coefficients)}], "
                    f"lever_m = {lever:g}")
    table = "\n".join([
        "[attachment.default]",
        f"pivot_m = {rom.pivot:g}",
        f"pivot_offset_m = {rom.pivot_offset:g}",
        f"root_end_m = {rom.root_end:g}",
        f"n_root_elements = {rom.n_root}",
        f"spring = {{ k_soft = {spring.k_soft:.6g}, k_stiff = "
        f"{spring.k_stiff:.6g}, transition_deg = "
        f"{math.degrees(spring.transition):.6g}, width_deg = "
        f"{math.degrees(spring.width):.6g}, center_deg = "
        f"{math.degrees(spring.center):.6g} }}",
        f"friction = {{ {friction} }}", ""])
    header = "".join(f"# {line}\n" for line in note.splitlines())
    Path(path).write_text(header + "#\n" + text[:start] + table
                          + text[end:])
    return Path(path)
