"""``rotorlag calibrate``: fit the root model to moment-angle data."""
from __future__ import annotations

import json
import math

from rotorlag.cli.common import UsageError


def add_parser(sub):
    p = sub.add_parser("calibrate", help="fit the root model to "
                                         "moment-angle data")
    p.add_argument("data", help="CSV: curve, angle_rad, moment_nm (or "
                                "displacement_m, force_n with --lever)")
    p.add_argument("--lever", type=float, default=None,
                   help="lever arm for force-displacement data [m] (only "
                        "for displacement_m, force_n columns)")
    p.add_argument("--sliders", type=int, default=2,
                   help="Jenkins elements to fit (default 2)")
    p.add_argument("--axial-force", type=float, default=None,
                   help="axial force of the data [N]: also report mu")
    p.add_argument("--friction-lever", type=float, default=None,
                   help="friction lever arm [m] for mu (with --axial-force)")
    p.add_argument("--toml", metavar="FILE",
                   help="write a configurations TOML with the calibrated "
                        "root model (for --configs)")
    p.add_argument("--plot", metavar="FILE",
                   help="the fit against the data")
    p.add_argument("--json", action="store_true")
    return p


def run(args):
    from rotorlag.inputs.calibration_data import read_curves
    from rotorlag.physics.calibration import calibrate
    from rotorlag.inputs.configurations import write_configurations
    from rotorlag.physics.calibration import check_sliders
    check_sliders(args.sliders, "sliders")
    if args.axial_force is not None and not (
            args.axial_force > 0 and args.friction_lever
            and args.friction_lever > 0):
        raise UsageError("--axial-force needs a positive value and a "
                         "positive --friction-lever [m]")
    if args.friction_lever is not None and args.axial_force is None:
        raise UsageError(f"--friction-lever {args.friction_lever:g}: used "
                         f"only with --axial-force N (mu = slip torque / "
                         f"(axial force x friction lever)); give both or "
                         f"neither")
    curves = read_curves(args.data, lever=args.lever)
    fit = calibrate(curves, args.sliders)
    result = fit.to_dict()
    result["data"] = str(args.data)
    mu = None
    if args.axial_force is not None:
        mu = [t / (args.axial_force * args.friction_lever)
              for t in result["friction"]["slip_nm"]]
        result["friction"]["mu"] = mu
        result["friction"]["lever_m"] = args.friction_lever
    if args.toml:
        write_configurations(
            args.toml, fit.spring, fit.friction, mu, args.friction_lever,
            note=f"The root model calibrated from {args.data} by rotorlag "
                 f"calibrate (spring R^2 {fit.spring_fit['r2']:.6f}, loops "
                 f"R^2 {fit.friction_fit['r2']:.6f}); use it with --configs "
                 f"{args.toml}.")
        result["toml"] = str(args.toml)
    if args.plot:
        from rotorlag.plots import plot_calibration
        plot_calibration(curves, fit.spring, fit.friction, args.plot,
                         title=f"calibration from {args.data}")
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    sp, fr = result["spring"], result["friction"]
    print(f"calibration from {args.data}")
    print(f"  spring: k_soft {sp['k_soft']:.4g} N m/rad, k_stiff "
          f"{sp['k_stiff']:.4g} N m/rad, transition "
          f"{sp['transition_deg']:.4g} deg, width {sp['width_deg']:.4g} deg")
    print(f"    fit: R^2 {result['spring_fit']['r2']:.6f}, RMS "
          f"{result['spring_fit']['rms_nm']:.4g} N m")
    for i, (k, t) in enumerate(zip(fr["k"], fr["slip_nm"])):
        mu = f", mu {fr['mu'][i]:.4g}" if "mu" in fr else ""
        print(f"  slider {i}: k {k:.4g} N m/rad, slip torque {t:.4g} N m "
              f"(slip angle {math.degrees(t / k):.4g} deg){mu}")
    print(f"    fit: R^2 {result['friction_fit']['r2']:.6f}, RMS "
          f"{result['friction_fit']['rms_nm']:.4g} N m")
    return 0
