"""``rotorlag blade``: summary, plot and BModes export of a blade."""
from __future__ import annotations

import json
import warnings

from rotorlag.cli.common import model_arguments
from rotorlag.inputs.blade_file import load_blade
from rotorlag.physics.linear import damping_text


def add_parser(sub):
    p = sub.add_parser("blade", help="summary, plot and BModes export of a "
                                     "blade")
    model_arguments(p, config=False)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--plot", metavar="FILE",
                   help="spanwise properties figure")
    p.add_argument("--export-bmodes", metavar="DIR",
                   help="write BModes .bmi and section file into DIR")
    return p


def run(args):
    blade = load_blade(args.blade)
    summary = blade_summary(blade, args.elements)
    if args.plot:
        from rotorlag.physics.discretize import discretize
        from rotorlag.plots import plot_blade
        plot_blade(blade, args.plot, discretize(blade, args.elements).radii)
    if args.export_bmodes:
        from rotorlag.inputs.bmodes import export_bmodes
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            paths = export_bmodes(blade, args.export_bmodes)
        summary["bmodes"] = {k: str(v) for k, v in paths.items()}
        summary["bmodes_warnings"] = [str(w.message) for w in caught]
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        _print_summary(summary)
        for k, v in summary.get("bmodes", {}).items():
            print(f"  BModes {k}: {v}")
        for w in summary.get("bmodes_warnings", []):
            print(f"  BModes export note: {w}")
    return 0


def blade_summary(blade, n_elements=9):
    """Global data of a blade and its first frequencies at nominal speed."""
    from rotorlag.analysis.modal import modal_analysis
    summary = {
        "name": blade.name, "source": blade.source,
        "radius_m": blade.radius, "root_m": blade.root,
        "number_of_blades": blade.number_of_blades,
        "rotor_speed_rad_s": blade.rotor_speed,
        "mass_kg": blade.mass, "flap_inertia_kg_m2": blade.flap_inertia,
        "centrifugal_force_n": (blade.centrifugal_force()
                                if blade.rotor_speed else None),
        "lock_number": blade.lock_number(),
        "pitch_link_stiffness_nm_per_rad": blade.pitch_link_stiffness,
        "modes": [],
    }
    if blade.rotor_speed:
        res = modal_analysis(blade, blade.rotor_speed, 0.0, n_elements)
        for label, f, nu, z in res.table()[:6]:
            summary["modes"].append({"label": label, "frequency_hz": float(f),
                                     "frequency_per_rev": float(nu),
                                     "damping_ratio": float(z)})
    return summary


def _print_summary(s):
    def fmt(v, spec):
        return "n/a" if v is None else format(v, spec)
    print(f"blade {s['name']} ({s['source']})")
    print(f"  radius {s['radius_m']:.3f} m, root {s['root_m']:.3f} m, "
          f"{s['number_of_blades']} blades")
    print(f"  rotor speed {fmt(s['rotor_speed_rad_s'], '.2f')} rad/s")
    print(f"  mass {s['mass_kg']:.2f} kg, flap inertia "
          f"{s['flap_inertia_kg_m2']:.1f} kg m^2")
    print(f"  centrifugal force {fmt(s['centrifugal_force_n'], '.4g')} N, "
          f"Lock number {fmt(s['lock_number'], '.2f')}")
    k = s["pitch_link_stiffness_nm_per_rad"]
    print("  pitch: rigid at the bearing" if k is None else
          f"  pitch link {k:.6g} N m/rad at the bearing")
    if s["modes"]:
        print("  modes at nominal speed, collective 0, in vacuo:")
        for m in s["modes"]:
            print(f"    {m['label']:9s} {m['frequency_hz']:8.3f} Hz "
                  f"{m['frequency_per_rev']:6.3f}/rev  "
                  f"zeta {damping_text(m['damping_ratio'])}")
