"""The rotor's support for ground resonance: the fuselage on its landing
gear seen at the hub, as effective masses, stiffnesses and dampers of the
hub's translation in the rotor plane (x longitudinal, y lateral), read
from a TOML file::

    [support]
    name = "representative skid gear"     # optional
    mass_kg = [2500.0, 1200.0]            # x, y: effective mass, rotor excluded
    stiffness_n_per_m = [6.0e5, 3.0e5]
    damping_n_s_per_m = [1.5e4, 8.0e3]

The masses exclude the rotor: the rotor model adds its blades' mass. A
support given as fuselage roll and pitch modes on the gear maps to these
as ``I / h^2``, ``K / h^2`` and ``C / h^2`` for a hub at height ``h``
above the axis of rotation (the hub moves ``h`` times the angle); that
conversion is the user's (one translational degree of freedom per
direction is modelled, not a fuselage with both).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from rotorlag.errors import BladeDataError
from rotorlag.inputs.files import DATA, read_toml

FIELDS = ("name", "mass_kg", "stiffness_n_per_m", "damping_n_s_per_m")

#: Supports shipped with the package, by name (``--support skid``).
SHIPPED = {"skid": "support_skid.toml"}


@dataclass(frozen=True)
class Support:
    """Hub translation on the support: x, y effective mass [kg] (rotor
    excluded), stiffness [N/m] and viscous damping [N s/m]."""

    mass: tuple
    stiffness: tuple
    damping: tuple = (0.0, 0.0)
    name: str = "support"
    source: str = field(default="", compare=False)

    def __post_init__(self):
        where = self.source or "support"
        for key, values, positive in (("mass_kg", self.mass, True),
                                      ("stiffness_n_per_m", self.stiffness,
                                       False),
                                      ("damping_n_s_per_m", self.damping,
                                       False)):
            if len(values) != 2:
                raise BladeDataError(f"{where}: field '{key}' = "
                                     f"{list(values)} should hold 2 numbers "
                                     f"(x, y)")
            for v in values:
                if not math.isfinite(v) or v < 0 or (positive and v <= 0):
                    rule = "positive" if positive else "zero or positive"
                    raise BladeDataError(f"{where}: field '{key}' = "
                                         f"{list(values)}: each must be "
                                         f"finite and {rule}")

    def matrices(self):
        """Diagonal (2, 2) mass, damping and stiffness of the hub."""
        return (np.diag(self.mass), np.diag(self.damping),
                np.diag(self.stiffness))

    def frequencies_hz(self, rotor_mass=0.0):
        """Body frequencies in x and y [Hz] with ``rotor_mass`` [kg] added."""
        return tuple(math.sqrt(k / (m + rotor_mass)) / (2 * math.pi)
                     for k, m in zip(self.stiffness, self.mass))

    def to_dict(self):
        return {"name": self.name, "mass_kg": list(self.mass),
                "stiffness_n_per_m": list(self.stiffness),
                "damping_n_s_per_m": list(self.damping)}


def _pair(table, key, where, default=None):
    value = table.get(key, default)
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, (int, float))
                       and not isinstance(v, bool) for v in value)):
        raise BladeDataError(f"{where}: field '{key}' = {value!r} should be "
                             f"a list of 2 numbers (x, y)")
    return tuple(float(v) for v in value)


def load_support(path):
    """The :class:`Support` of a TOML file or of a shipped support's name
    (:data:`SHIPPED`); a missing, misspelt or bad field gives a
    :class:`BladeDataError` naming the file and field."""
    if str(path) in SHIPPED and not Path(path).exists():
        path = DATA / SHIPPED[str(path)]
    doc = read_toml(path)
    where = str(path)
    unknown = [k for k in doc if k != "support"]
    if unknown or "support" not in doc or not isinstance(doc["support"],
                                                         dict):
        raise BladeDataError(
            f"{where}: expected one table [support]"
            + (f" (unknown table '{unknown[0]}')" if unknown else ""))
    table = doc["support"]
    bad = [k for k in table if k not in FIELDS]
    if bad:
        raise BladeDataError(f"{where}: unknown field '{bad[0]}' in "
                             f"[support] (known: {', '.join(FIELDS)})")
    for key in ("mass_kg", "stiffness_n_per_m"):
        if key not in table:
            raise BladeDataError(f"{where}: [support] needs field '{key}'")
    name = table.get("name", "support")
    if not isinstance(name, str):
        raise BladeDataError(f"{where}: field 'name' = {name!r} should be "
                             f"a string")
    return Support(mass=_pair(table, "mass_kg", where),
                   stiffness=_pair(table, "stiffness_n_per_m", where),
                   damping=_pair(table, "damping_n_s_per_m", where,
                                 [0.0, 0.0]),
                   name=name, source=where)
