"""A configuration's blade model: its root strategy and, for Lin2, its
softened root (the Exudyn model of a named configuration of
:mod:`rotorlag.inputs.configurations`)."""
from __future__ import annotations

import numpy as np

from rotorlag.errors import BladeDataError, InputError
from rotorlag.model.blade_model import BladeModel
from rotorlag.model.roots import ClampedRoot, JointRoot, LockedRoot


def pivot_of(blade, config):
    """The lag pivot [m] of ``config``'s attachment model on ``blade``: the
    one place that decides it. The blade's ``pivot_m`` when its file gives
    one (the blade file describes the rotor's geometry), else the
    attachment's ``pivot_m`` (a default for blades without one); refused,
    naming the file and field, where neither gives one, where the pivot
    lies off the blade or where the attachment's ``root_end_m`` does not lie
    outboard of it (docs/formats.md)."""
    rom = config.rom
    where = f"{config.source}: attachment.{rom.name}"
    if blade.pivot is not None:
        pivot, owner = blade.pivot, f"{blade.source}: field 'pivot_m'"
    elif rom.pivot is not None:
        pivot, owner = rom.pivot, f"{where}: field 'pivot_m'"
        if not blade.root <= pivot < blade.radius:
            raise BladeDataError(
                f"{owner} = {pivot} m lies off the blade {blade.source} "
                f"(root_m {blade.root} to radius_m {blade.radius} m): give "
                f"the blade's own lag pivot, field 'pivot_m' of the blade "
                f"file, which takes precedence")
    else:
        raise BladeDataError(
            f"{blade.source}: field 'pivot_m' is missing, and {where} gives "
            f"no 'pivot_m' either: the root-model configurations need the "
            f"lag pivot (give it in the blade file)")
    if not pivot < rom.root_end < blade.radius:
        raise BladeDataError(
            f"{where}: field 'root_end_m' = {rom.root_end} m must lie "
            f"outboard of the pivot {pivot} m ({owner}) and inboard of "
            f"radius_m {blade.radius} m")
    return pivot


def root_strategy(config, blade, lock_angle=0.0):
    """The :class:`rotorlag.model.roots.Root` of ``config`` on ``blade``
    (``lock_angle`` [rad]: where a locked joint is held; the pivot is
    :func:`pivot_of`)."""
    if not config.has_joint:
        breakpoints = () if config.rom is None else (config.rom.root_end,)
        return ClampedRoot(breakpoints)
    rom = config.rom
    geometry = (config.attachment(), pivot_of(blade, config), rom.root_end,
                rom.n_root, rom.pivot_offset)
    if config.root == "locked":
        return LockedRoot(*geometry, lock_angle=lock_angle)
    return JointRoot(*geometry)


def softened_blade(blade, config, factor=None):
    """The blade of ``config``: its root's edgewise (lag) stiffness, from
    the root to the end of the root elements, times the root lag factor
    (``factor``, default the configuration's; it must be a number:
    :func:`rotorlag.analysis.lin2.resolved` resolves ``"auto"``)."""
    factor = config.root_lag_factor if factor is None else factor
    if factor == "auto":
        raise InputError(f"configuration '{config.name}': root_lag_factor "
                         f"'auto' is not resolved (rotorlag.analysis.lin2."
                         f"resolved matches it first)")
    if factor == 1.0:
        return blade
    table = blade.structure
    end = config.rom.root_end if config.rom is not None else blade.root
    scale = np.where(table.r <= end + 1e-9, float(factor), 1.0)
    return blade.replace(structure=table.replace(
        edge_stiffness=table.edge_stiffness * scale))


def build_model(blade, config, rotor_speed=None, collective=0.0,
                n_elements=9, *, factor=None, load_radius=None, aero=None,
                lock_angle=0.0, mbs=None):
    """Assembled :class:`BladeModel` of ``config`` for ``blade`` at
    ``rotor_speed`` [rad/s] (default the blade's) and ``collective`` [rad];
    ``lock_angle`` [rad]: where a locked joint is held; ``mbs``: build it
    into that (shared) Exudyn system (:class:`BladeModel`)."""
    return BladeModel(softened_blade(blade, config, factor), rotor_speed,
                      collective, n_elements,
                      root_strategy(config, blade, lock_angle),
                      load_radius=load_radius, aero=aero, mbs=mbs)
