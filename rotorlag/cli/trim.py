"""``rotorlag trim``: hover trim at a collective."""
from __future__ import annotations

import json
import math

from rotorlag.cli.common import (configuration, model_arguments,
                                 trim_state_argument)
from rotorlag.inputs.blade_file import load_blade


def add_parser(sub):
    p = sub.add_parser("trim", help="hover trim at a collective")
    model_arguments(p, None,
                    "configuration name (default: the clamped blade)")
    p.add_argument("--collective", type=float, required=True,
                   help="collective pitch [deg]")
    p.add_argument("--tip-loss", action="store_true", help="Prandtl tip loss")
    p.add_argument("--density", type=float, default=None,
                   help="air density [kg/m^3] (default sea level)")
    trim_state_argument(p)
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE",
                   help="picture of the trimmed blade with its airloads")
    return p


def run(args):
    from rotorlag.analysis.release import check_collective_deg
    from rotorlag.analysis.trim import hover_trim
    from rotorlag.physics.aero import AeroSettings
    blade = load_blade(args.blade)
    check_collective_deg(args.collective)
    config = configuration(args, blade)
    settings = AeroSettings(tip_loss=args.tip_loss) if args.density is None \
        else AeroSettings(tip_loss=args.tip_loss, density=args.density)
    result = hover_trim(blade, math.radians(args.collective), config,
                        settings, args.elements, trim_state=args.trim_state)
    data = result.to_dict()
    data["config"] = config.name if config else "clamped"
    if args.plot:
        from rotorlag.plots import plot_trim
        plot_trim(result.model, args.plot,
                  title=f"{blade.name}, {data['config']}, "
                        f"{args.collective:g} deg")
    if args.json:
        print(json.dumps(data))
        return 0
    print(f"hover trim of {blade.name} ({data['config']}), collective "
          f"{args.collective:g} deg (at the pitch bearing), pitch at 0.75 R "
          f"{data['pitch_75_deg']:.3f} deg")
    print(f"  thrust {data['thrust_n']:.1f} N, C_T {data['ct']:.5f}, "
          f"inflow ratio {data['inflow_ratio']:.5f} (down positive)")
    if data["thrust_note"]:
        print(f"  note: {data['thrust_note']}")
    print(f"  torque {data['torque_nm']:.1f} N m, power "
          f"{data['power_w'] / 1e3:.1f} kW")
    print(f"  tip flap {data['tip_flap_m']:.4f} m, tip lag "
          f"{data['tip_lag_m']:.4f} m, tip twist {data['tip_twist_deg']:.3f} "
          f"deg")
    if data["joint_angle_deg"] is not None:
        print(f"  joint angle {data['joint_angle_deg']:.4f} deg "
              f"({data['spring_regime']})")
    return 0
