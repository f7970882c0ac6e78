"""The shipped blade against its variant with the control system's
compliance as a separate pitch link (docs/aerodynamics.md, "Torsion and the
pitch link").

The shipped blade is rigid in pitch at the bearing; its outboard GJ (3,779
N m^2, tuned to torsion1 = 3.50/rev) stands for the blade and the control
system in series. The variant has the published values instead: the
TR-75-50 GJ level 4,360 N m^2 (the whole GJ column scaled by 4360 / 3778.74)
and TM-103867's 11,145 N m/rad at the pitch bearing
(``pitch_link_stiffness_nm_per_rad``). Printed for both: the modes in vacuo
near torsion1, the hover trim (thrust, tip twist) at 8 / 14 / 20 deg,
Lin's lag mode about the trim with airloads, ModNoFrict's trim angle
(Table 1) and Mod's release at 14 deg / 150 N until decay.

    python tools/pitch_link_variant.py        # about 1 minute
"""
from __future__ import annotations

import dataclasses
import math
import sys

from rotorlag.analysis.lin2 import lag_mode
from rotorlag.analysis.modal import modal_analysis
from rotorlag.analysis.release import release_test
from rotorlag.analysis.trim import hover_trim
from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import load_configurations
from rotorlag.physics.aero import AeroSettings

PUBLISHED_GJ = 4360.0          # N m^2, USAAMRDL TR-75-50 (Boeing Y-71)
CONTROL_STIFFNESS = 11145.0    # N m/rad, NASA TM-103867
COLLECTIVES = (8.0, 14.0, 20.0)


def variant(blade):
    """The blade with the published GJ level and a separate pitch link."""
    s = blade.structure
    scale = PUBLISHED_GJ / float(s.torsion_stiffness[-1])
    table = dataclasses.replace(s, torsion_stiffness=s.torsion_stiffness
                                * scale)
    return blade.replace(structure=table,
                         pitch_link_stiffness=CONTROL_STIFFNESS)


def report(name, blade, configs):
    print(f"## {name}")
    modes = modal_analysis(blade, blade.rotor_speed)
    print("modes in vacuo [/rev]: " + ", ".join(
        f"{label} {nu:.4f}" for label, nu in
        zip(modes.labels, modes.frequency_per_rev) if nu < 6.0))
    for deg in COLLECTIVES:
        theta = math.radians(deg)
        trim = hover_trim(blade, theta, aero=AeroSettings())
        lag = lag_mode(blade, configs["Lin"], theta)
        sweep = hover_trim(blade, theta, configs["ModNoFrict"],
                           aero=AeroSettings()).joint_angle_deg
        print(f"{deg:4.0f} deg: thrust {trim.thrust_n:8.1f} N, tip twist "
              f"{trim.tip_twist_deg:+.3f} deg, Lin lag "
              f"{lag['frequency_hz']:.4f} Hz zeta "
              f"{lag['damping_ratio']:.5f}, ModNoFrict sweep {sweep:+.4f} "
              f"deg")
    res = release_test(blade, configs["Mod"], math.radians(14.0), 150.0,
                       decay_periods=60.0).to_dict()
    print(f"Mod 14 deg 150 N: {res['frequency_hz']:.4f} Hz, fit zeta "
          f"{res['fit']['damping_ratio']:.4f}, friction share until decay "
          f"{res['friction_work_ratio_decay']:.3f}, energy residual "
          f"{res['energy_balance']['residual_share']:.2e}")


def main():
    configs = load_configurations()
    blade = default_blade()
    report("shipped (GJ 3,779 N m^2, rigid in pitch)", blade, configs)
    report("variant (GJ 4,360 N m^2 + pitch link 11,145 N m/rad)",
           variant(blade), configs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
