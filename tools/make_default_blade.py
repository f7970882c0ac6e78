"""Build and tune the shipped default blade (``rotorlag/data/bo105_*``).

No spanwise property table of the Bo105 blade is public, so this script
builds a representative one from a few region values and tunes five of them
to the published global data (``docs/references.md`` section 2; Peterson,
NASA TM-103867 and Staley, USAAMRDL TR-75-50 for the torsion data):

- the airfoil-region mass per length so that I_beta = 219.5 kg m^2;
- the airfoil-region chordwise radius of gyration so that the blade's pitch
  inertia about the pitch (reference, quarter-chord) axis is the published
  I_theta = 0.108 kg m^2 (TM-103867);
- the flexure flap stiffness F (its lag stiffness is 6 F, the paper's root
  stiffness ratio), the outboard edgewise stiffness and the outboard torsion
  stiffness (outboard flap EI fixed at 1e4 N m^2) so that, clamped at the
  root at 44.4 rad/s and zero collective in vacuo, flap1 = 1.12/rev,
  lag1 = 0.67/rev and torsion1 = 3.50/rev.

Conventions that the hover trim depends on (docs/aerodynamics.md):

- Collective is referenced at the shaft axis, as the Bo105 rigging (6-22 deg)
  and flight-test collectives: the -8 deg twist is linear from zero at r = 0
  (TR-75-50), so the pitch at 0.75 R is the collective less 6 deg.
- The outboard GJ is constant from 1.00 m to the tip, the shape of the
  TR-75-50 (Boeing Y-71) table (4,360 N m^2 over 0.1-0.98 R); its level comes
  from the torsion frequency. The root is rigid in pitch: the control-system
  compliance (11,145 N m/rad, TM-103867) is about 10 % of the hover
  tip-twist compliance and is lumped into this GJ through the frequency
  target (with the spring, GJ 4,360 N m^2 gives 3.49/rev, 3.50/rev needs
  4,405 N m^2). The hover thrust and tip twist move by under 1 % near
  hover, but not at low and high collective, and the lag damping is
  sensitive to where the compliance sits: docs/aerodynamics.md, "Torsion
  and the pitch link" (``tools/pitch_link_variant.py``).
- The tuning masses sit on the pitch axis: no chordwise position is
  published and the published section mass centre is at 24.4 % chord,
  i.e. at the quarter-chord reference axis.

Run ``python tools/make_default_blade.py`` to rewrite the CSV files; the
tuned values are printed and written into the CSV headers.
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq, least_squares

from rotorlag.inputs.blade import (AeroTable, Blade, PointMass,
                                   StructuralDamping, TipElement,
                                   structural_table_from_columns)
from rotorlag.analysis.modal import modal_analysis

DATA = Path(__file__).resolve().parents[1] / "rotorlag" / "data"
RADIUS = 4.91
CHORD = 0.27
OMEGA = 44.4
ROOT = 0.30
TARGETS = {"flap1": 1.12, "lag1": 0.67, "torsion1": 3.50}
I_BETA = 219.5
I_THETA = 0.108          # pitch inertia, TM-103867 (0.0795 slug ft^2)
TWIST = -8.0             # deg from the shaft axis to the tip
ROOT_LAG_TO_FLAP = 6.0

# Regions [m]: root fitting and loop 0.30-0.38, flexure 0.42-0.75 (outboard
# of the lag pivot at 0.40), transition to the airfoil at 1.00, airfoil to
# 4.55, rigid tip 4.70-4.91.
STATIONS = np.round(np.concatenate([
    np.arange(0.30, 0.381, 0.04), np.arange(0.42, 0.751, 0.03),
    np.arange(0.80, 1.001, 0.05), np.linspace(1.15, 4.55, 20),
    [4.70, RADIUS]]), 4)
assert len(STATIONS) == 42
# on the pitch axis (as in bo105_blade.toml): see the module docstring
POINT_MASSES = [PointMass(r=3.40, mass=0.6, chord_offset=0.0,
                          name="midspan tuning mass"),
                PointMass(r=4.82, mass=1.2, chord_offset=0.0,
                          name="tip tuning mass")]
TIP_START = 4.70
MESH_STATIONS = (0.40, 0.75, 1.00)     # as in bo105_blade.toml
PRECONE_DEG = 2.5                      # as in bo105_blade.toml


# Aerodynamic stations: the airfoil region, constant chord
AERO_STATIONS = np.linspace(1.00, RADIUS, 12)


def twist_deg(r):
    """Linear -8 deg twist, zero at the shaft axis (r = 0, the collective
    reference), constant inboard of the airfoil (r < 1.00 m) [deg]."""
    return TWIST * np.maximum(r, 1.00) / RADIUS


def knots(r, points):
    """Piecewise-linear law through (radius, value) points."""
    x, y = zip(*points)
    return np.interp(r, x, y)


OUTBOARD_FLAP = 1.0e4   # flap EI of the airfoil region [N m^2], kept fixed


def columns(flexure_flap, outboard_edge, outboard_torsion, airfoil_mass,
            gyration=0.24):
    """Structural columns (file names and units) for the five parameters
    (``gyration``: chordwise radius of gyration of the airfoil region in
    chords)."""
    r = STATIONS
    F, Eo, G = flexure_flap, outboard_edge, outboard_torsion
    Fo = OUTBOARD_FLAP
    mass = knots(r, [(0.30, 16.0), (0.38, 16.0), (0.42, 9.0), (0.75, 9.0),
                     (1.00, airfoil_mass * 1.15), (4.55, airfoil_mass),
                     (4.70, 8.0), (RADIUS, 8.0)])
    flap = knots(r, [(0.30, 20 * F), (0.38, 20 * F), (0.42, F), (0.75, F),
                     (1.00, Fo * 1.3), (4.55, Fo * 0.7), (RADIUS, Fo * 0.7)])
    edge = knots(r, [(0.30, 20 * ROOT_LAG_TO_FLAP * F),
                     (0.38, 20 * ROOT_LAG_TO_FLAP * F),
                     (0.42, ROOT_LAG_TO_FLAP * F), (0.75, ROOT_LAG_TO_FLAP * F),
                     (1.00, Eo * 1.3), (4.55, Eo * 0.7), (RADIUS, Eo * 0.7)])
    torsion = knots(r, [(0.30, 10 * G), (0.38, 10 * G), (0.42, 1.5 * G),
                        (0.75, 1.5 * G), (1.00, G), (RADIUS, G)])
    axial = knots(r, [(0.30, 2.0e9), (0.38, 2.0e9), (0.42, 1.2e9),
                      (0.75, 1.2e9), (1.00, 6.0e8), (RADIUS, 4.0e8)])
    # radii of gyration: thickness about the chord, ``gyration`` chords
    # chordwise (tuned to the pitch inertia)
    chordwise = knots(r, [(0.30, 0.05), (0.75, 0.05),
                          (1.00, gyration * CHORD), (RADIUS, gyration * CHORD)])
    thickness = knots(r, [(0.30, 0.04), (0.75, 0.03), (1.00, 0.035 * CHORD),
                          (RADIUS, 0.035 * CHORD)])
    zero = np.zeros_like(r)
    return {"r": r, "mass_den": mass, "flp_iner": mass * thickness**2,
            "edge_iner": mass * chordwise**2, "flp_stff": flap,
            "edge_stff": edge, "tor_stff": torsion, "axial_stff": axial,
            "cg_offst": zero, "sc_offst": zero, "tc_offst": zero,
            "str_tw": twist_deg(r)}


def aero_table():
    """The aerodynamic stations: constant chord, the twist law, NACA 23012."""
    return AeroTable(r=AERO_STATIONS, chord=np.full(len(AERO_STATIONS), CHORD),
                     twist=np.radians(twist_deg(AERO_STATIONS)),
                     airfoil=["NACA23012"] * len(AERO_STATIONS),
                     source="tuning")


def pitch_inertia(blade):
    """Pitch inertia of the blade about its reference axis, root to tip:
    the sectional inertias and the point masses' chord offsets [kg m^2]."""
    x = blade._grid()
    s = blade.structure
    j = np.interp(x, s.r, s.flap_inertia + s.edge_inertia)
    return float(np.trapezoid(j, x) + sum(p.mass * p.chord_offset**2
                                          for p in blade.point_masses))


def make_blade(params):
    table = structural_table_from_columns(columns(*params), source="tuning")
    return Blade(name="bo105-class", structure=table, radius=RADIUS,
                 root=ROOT, rotor_speed=OMEGA, number_of_blades=4,
                 pitch_bearing=ROOT, pivot=0.40, aero=aero_table(),
                 point_masses=POINT_MASSES, tip=TipElement(TIP_START),
                 damping=StructuralDamping(0.005, 7.0),
                 mesh_stations=MESH_STATIONS, precone=math.radians(PRECONE_DEG))


def tune_mass(params):
    """Airfoil mass per length giving I_beta (linear in it) [kg/m]."""
    f0 = make_blade(list(params[:3]) + [0.0 + 1e-9]).flap_inertia
    f1 = make_blade(list(params[:3]) + [1.0]).flap_inertia
    return (I_BETA - f0) / (f1 - f0)


def tune_gyration(params, mass):
    """Chordwise radius of gyration [chords] giving I_theta (monotone in
    it)."""
    return brentq(lambda g: pitch_inertia(make_blade(
        list(params[:3]) + [mass, g])) - I_THETA, 0.1, 0.5, xtol=1e-10)


def per_rev(params):
    res = modal_analysis(make_blade(params), OMEGA)
    return {k: res.frequency_per_rev[res.index(k)] for k in TARGETS}


def tune():
    x0 = np.log([5.0e3, 1.0e5, 3.0e3])
    mass = tune_mass(np.exp(x0))
    gyration = tune_gyration(np.exp(x0), mass)

    def residual(x):
        nu = per_rev(list(np.exp(x)) + [mass, gyration])
        return [nu[k] / v - 1.0 for k, v in TARGETS.items()]

    fit = least_squares(residual, x0, diff_step=1e-3,
                        bounds=(np.log([1e3, 2e4, 1e3]), np.log([1e6, 1e7, 1e6])))
    params = list(np.exp(fit.x)) + [mass, gyration]
    return params, per_rev(params)


def write(params, achieved):
    cols = columns(*params)
    names = list(cols)
    blade = make_blade(params)
    header = [
        "# Representative Bo105-class soft in-plane hingeless blade (SI; str_tw deg).",
        "# Made by tools/make_default_blade.py: no spanwise table of the Bo105 is",
        "# public, so region values (root fitting 0.30-0.38 m, flexure 0.42-0.75 m,",
        "# transition to 1.00 m, airfoil to 4.55 m, rigid tip 4.70-4.91 m) were",
        "# chosen and five of them tuned to Heffley et al., NASA CR-3144, Padfield",
        "# (docs/references.md section 2) and Peterson, NASA TM-103867:",
        "# I_beta = 219.5 kg m^2, pitch inertia I_theta = 0.108 kg m^2 (TM-103867),",
        "# flap 1.12/rev, lag 0.67/rev, torsion 3.50/rev (clamped at 0.30 m, rigid",
        "# in pitch, 44.4 rad/s, zero collective, 2.5 deg precone, in vacuo, 9 elements).",
        f"# Tuned: flexure flap EI = {params[0]:.6g} N m^2 (lag EI = "
        f"{ROOT_LAG_TO_FLAP:g} x flap, the paper's root ratio),",
        f"# outboard edge EI = {params[1]:.6g} N m^2 (flap EI {OUTBOARD_FLAP:g},"
        f" fixed), outboard GJ = {params[2]:.6g} N m^2",
        "# (constant 1.00 m to the tip, the shape of the USAAMRDL TR-75-50 table,",
        "# whose level is 4,360 N m^2; the root is rigid in pitch, so this GJ also",
        "# carries the control-system compliance: with TM-103867's 11,145 N m/rad",
        "# at the pitch bearing, 4,360 N m^2 gives 3.49/rev and 3.50/rev needs",
        "# 4,405 N m^2; a separate pitch link changes the lag damping, see",
        "# docs/aerodynamics.md, \"Torsion and the pitch link\"),",
        f"# airfoil mass = {params[3]:.6g} kg/m, chordwise radius of gyration = "
        f"{params[4]:.4g} chord",
        f"# (I_theta {pitch_inertia(blade):.4g} kg m^2). Achieved: "
        + ", ".join(f"{k} {v:.4f}/rev" for k, v in achieved.items()) + ".",
        "# Offsets are zero: the reference axis is the quarter chord (the published",
        "# section mass centre is at 24.4 % chord, TM-103867).",
        f"# str_tw: {TWIST:g} deg twist linear from zero at the shaft axis (r = 0,",
        "# where collective is referenced), held at its 1.00 m value inboard.",
    ]
    lines = header + [",".join(names)]
    for i in range(len(cols["r"])):
        lines.append(",".join(f"{cols[n][i]:.6g}" for n in names))
    (DATA / "bo105_structure.csv").write_text("\n".join(lines) + "\n")
    aero = [
        f"# Bo105-class aerodynamic stations: constant chord {CHORD:g} m, {TWIST:g} deg",
        "# linear twist from zero at the shaft axis (r = 0: collective is the pitch",
        "# there, as the Bo105 rigging and flight-test collectives; the pitch at",
        f"# 0.75 R is the collective {-TWIST * 0.75:g} deg lower), NACA 23012 (Heffley et al.,",
        "# NASA CR-3144, Table III-1; twist law of USAAMRDL TR-75-50).",
        "# Aerodynamic root cut-out at 1.00 m (start of the airfoil region). twist in deg.",
        "# Made by tools/make_default_blade.py.",
        "r,chord,twist,airfoil",
    ] + [f"{r:.4f},{CHORD:g},{t:.4f},NACA23012"
         for r, t in zip(AERO_STATIONS, twist_deg(AERO_STATIONS))]
    (DATA / "bo105_aero.csv").write_text("\n".join(aero) + "\n")


def main():
    params, achieved = tune()
    print("parameters", params)
    print("achieved", achieved)
    write(params, achieved)
    return 0


if __name__ == "__main__":
    sys.exit(main())
