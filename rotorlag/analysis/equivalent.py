"""The paper's equivalent damper: the root attachment replaced by a linear
spring and a viscous damper that depend on the operating state (collective,
rotor speed) and the lag amplitude, from the describing-function backbone
(:mod:`rotorlag.analysis.backbone`), as a table another rotor code can read.

Conventions (docs/backbone.md, "The equivalent damper"):

- the joint angle is the lead-positive rotation of the blade about the
  joint axis (the section normal at the pivot) relative to its housing
  [rad]; the torque is the attachment's restoring torque on the blade,
  positive against a positive angle;
- at the joint amplitude ``a`` [rad] of a cycle ``phi = c + a sin(w t)``
  (``c`` the cycle's centre, shifted from the trim angle where the spring
  is not odd about it) the first harmonic of the torque is
  ``a (k sin(w t) + k_loss cos(w t))``: ``stiffness_nm_per_rad`` is ``k``
  (in phase), ``loss_stiffness_nm_per_rad`` is ``k_loss = D / (pi a^2)``
  with ``D`` the energy the joint dissipates per cycle [J], and
  ``damping_nms_per_rad`` is ``c_eq = k_loss / w`` at the lag mode's
  frequency ``w`` in the rotating frame: the viscous damper that
  dissipates the same energy at that frequency. Friction's loss stiffness
  does not depend on the frequency, its ``c_eq`` does (``1/w``): use the
  loss stiffness at another frequency. A linear lag damper of the
  attachment adds its ``c`` to ``c_eq`` and ``c w`` to the loss stiffness;
- ``tip_amplitude_m``: the lead amplitude of the blade tip in the lag mode
  with that joint amplitude; ``frequency_hz``, ``damping_ratio``: the
  single blade's lag mode with the equivalent joint (about its hover
  trim, airloads included).
"""
from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass

import numpy as np

from rotorlag.analysis.backbone import backbone
from rotorlag.errors import InputError

#: The table's columns, in order (JSON keys and CSV header alike).
COLUMNS = ("joint_amplitude_deg", "tip_amplitude_m", "stiffness_nm_per_rad",
           "loss_stiffness_nm_per_rad", "damping_nms_per_rad",
           "frequency_hz", "damping_ratio", "sticking_fraction")


@dataclass
class EquivalentDamper:
    """The equivalent spring and damper of a configuration's joint over
    amplitude (module docstring); arrays over the amplitudes."""

    config: str
    collective: float                  # [rad]
    rotor_speed: float                 # [rad/s]
    joint_amplitude: np.ndarray        # [rad]
    tip_amplitude: np.ndarray          # [m]
    stiffness: np.ndarray              # [N m/rad]
    loss_stiffness: np.ndarray         # [N m/rad]
    damping: np.ndarray                # [N m s/rad]
    frequency_hz: np.ndarray
    damping_ratio: np.ndarray
    sticking: np.ndarray | None

    def columns(self):
        sticking = (self.sticking if self.sticking is not None
                    else np.full(len(self.stiffness), np.nan))
        return dict(zip(COLUMNS, (
            np.degrees(self.joint_amplitude), self.tip_amplitude,
            self.stiffness, self.loss_stiffness, self.damping,
            self.frequency_hz, self.damping_ratio, sticking)))

    def to_dict(self):
        out = {"config": self.config,
               "collective_deg": math.degrees(self.collective),
               "rotor_speed_rad_s": self.rotor_speed}
        for name, values in self.columns().items():
            out[name] = [None if not math.isfinite(v) else float(v)
                         for v in values]
        return out

    def to_json(self, **kwargs):
        return json.dumps(self.to_dict(), **kwargs)

    def to_csv(self):
        """The table as CSV text: ``#`` comment lines with the
        configuration, collective and rotor speed, then the columns."""
        return table_csv([self])


def table_csv(dampers):
    """CSV text of :class:`EquivalentDamper` tables of one configuration
    (e.g. :func:`equivalent_map`'s, over collective and rotor speed): a
    ``#`` comment line, then the columns, the collective and rotor speed
    first where there is more than one table."""
    several = len(dampers) > 1
    out = io.StringIO()
    first = dampers[0]
    where = ("over collective and rotor speed" if several else
             f"collective {math.degrees(first.collective):g} deg, rotor "
             f"speed {first.rotor_speed:g} rad/s")
    out.write(f"# equivalent damper of {first.config}, {where} (rotorlag, "
              f"docs/backbone.md)\n")
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow((("collective_deg", "rotor_speed_rad_s") if several
                     else ()) + COLUMNS)
    for d in dampers:
        lead = ([math.degrees(d.collective), d.rotor_speed] if several
                else [])
        for row in zip(*d.columns().values()):
            writer.writerow(["" if not math.isfinite(v) else f"{v:.8g}"
                             for v in lead + list(row)])
    return out.getvalue()


def equivalent_damper(blade, config, collective, rotor_speed=None,
                      amplitudes=None, joint_amplitudes=None, n_elements=9):
    """The :class:`EquivalentDamper` of ``config`` (a free lag joint) on
    ``blade`` at ``collective`` [rad] and ``rotor_speed`` [rad/s] (default
    the blade's), over tip lead ``amplitudes`` [m] or ``joint_amplitudes``
    [rad]."""
    if not config.has_joint or config.root != "joint":
        raise InputError.of("config", config.name,
                            "has no free lag joint: its blade is its own "
                            "linear model (rotorlag backbone gives its lag "
                            "mode)")
    result = backbone(blade, config, collective, amplitudes, n_elements,
                      rotor_speed=rotor_speed,
                      joint_amplitudes=joint_amplitudes)
    w = 2 * math.pi * result.frequency_hz
    damper = config.attachment().damper
    loss = result.loss_stiffness + damper * w
    return EquivalentDamper(
        config=config.name, collective=collective,
        rotor_speed=result.rotor_speed,
        joint_amplitude=result.joint_amplitude,
        tip_amplitude=result.amplitude, stiffness=result.stiffness,
        loss_stiffness=loss, damping=loss / w,
        frequency_hz=result.frequency_hz,
        damping_ratio=result.damping_ratio, sticking=result.sticking)


def equivalent_map(blade, config, collectives, rotor_speeds, amplitudes=None,
                   joint_amplitudes=None, n_elements=9, progress=None):
    """The :class:`EquivalentDamper` of ``config`` at every collective
    [rad] and rotor speed [rad/s] (collective first: a list, speed
    varying fastest) over the same amplitudes: the operating-state
    dependent linear model of the attachment as a map."""
    out = []
    total = len(collectives) * len(rotor_speeds)
    for theta in collectives:
        for omega in rotor_speeds:
            out.append(equivalent_damper(blade, config, theta, omega,
                                         amplitudes, joint_amplitudes,
                                         n_elements))
            if progress is not None:
                progress(len(out), total)
    return out
