"""``rotorlag resonance``: ground resonance of the rotor on its support."""
from __future__ import annotations

import math

import numpy as np

from rotorlag.cli.common import (UsageError, model_arguments, parse_list,
                                 parse_sequence, warn_foreign_blade)
from rotorlag.inputs.blade_file import load_blade


def add_parser(sub):
    p = sub.add_parser("resonance", help="ground resonance: the N-bladed "
                       "rotor on its support, by multiblade coordinates or "
                       "Floquet theory")
    p.add_argument("--support", required=True, metavar="FILE",
                   help="support TOML ([support] mass_kg, stiffness_n_per_m, "
                        "damping_n_s_per_m), or the shipped 'skid' "
                        "(illustrative; docs/resonance.md)")
    model_arguments(p, "Lin", "configuration name (default Lin)")
    p.add_argument("--omega", metavar="LIST|START:STOP:COUNT",
                   help="rotor speeds [rad/s] (default 33 speeds from 0.4 "
                        "to 1.2 times the nominal)")
    p.add_argument("--collective", type=float, default=8.0,
                   help="collective pitch [deg] (default 8)")
    p.add_argument("--no-aero", action="store_true",
                   help="in vacuo (default: airloads about the hover trim)")
    p.add_argument("--dampers-off", metavar="LIST",
                   help="blade numbers (1..N) whose lag damper is "
                        "inoperative, e.g. 1,3 (Floquet)")
    p.add_argument("--dampers", metavar="LIST",
                   help="each blade's lag damper [N m s/rad], N values "
                        "(a joint configuration; Floquet where they "
                        "differ)")
    p.add_argument("--method", choices=("coleman", "floquet"),
                   help="coleman (isotropic rotors of 3 or more blades, the "
                        "default there) or floquet (the default otherwise)")
    p.add_argument("--modes", type=int, default=6,
                   help="blade modes kept per blade (default 6)")
    p.add_argument("--time-domain", type=float, metavar="SECONDS",
                   help="also integrate the full nonlinear rotor on its "
                        "support for SECONDS at each --omega (the hub "
                        "kicked sideways at 1 cm/s; about 5 s of computing "
                        "per simulated second with 4 blades: give one or "
                        "two speeds) and fit its growth rate")
    p.add_argument("--joint-amplitudes", metavar="DEG,...",
                   help="the amplitude-dependent map instead: each blade's "
                        "joint its equivalent spring and damper at these "
                        "joint amplitudes of the whirl [deg] (a joint "
                        "configuration; docs/resonance.md)")
    p.add_argument("--amplitudes", metavar="M,...",
                   help="the amplitude-dependent map over these tip lead "
                        "amplitudes of the blade's lag mode [m] instead")
    p.add_argument("--disturbance", metavar="DEG,...|M,...",
                   help="with the map and --time-domain: start the full "
                        "nonlinear rotor in the map's least-stable whirl "
                        "with these joint amplitudes [deg] (tip lead "
                        "amplitudes [m] with --amplitudes) at each "
                        "--omega, and report where the amplitude goes")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE",
                   help="fixed-frame frequencies and real parts over speed")
    return p


def run(args):
    from rotorlag.analysis.release import check_collective_deg
    from rotorlag.inputs.configurations import get_configuration
    from rotorlag.inputs.support import load_support
    from rotorlag.rotor.resonance import rotor_resonance
    blade = load_blade(args.blade)
    support = load_support(args.support)
    check_collective_deg(args.collective)
    config = get_configuration(args.config, args.configs)
    warn_foreign_blade(blade, [config], args.configs)
    if args.omega is None:
        omegas = np.linspace(0.4, 1.2, 33) * blade.rotor_speed
    else:
        omegas = np.asarray(parse_sequence(args.omega, "--omega", "rad/s"))
    if not np.all(np.isfinite(omegas)) or omegas.min() <= 0:
        raise UsageError(f"--omega {args.omega}: the rotor speeds must be "
                         f"positive [rad/s]")
    if not 1 <= args.modes <= 20:
        raise UsageError(f"--modes {args.modes}: keep 1 to 20 blade modes")
    off = ([int(v) for v in parse_list(args.dampers_off, "--dampers-off")]
           if args.dampers_off else [])
    dampers = (parse_list(args.dampers, "--dampers") if args.dampers
               else None)
    alike = not off and (dampers is None or len(set(dampers)) == 1)
    method = args.method or ("coleman" if blade.number_of_blades >= 3
                             and alike else "floquet")
    if args.joint_amplitudes or args.amplitudes:
        return _map(args, blade, config, support, omegas, off or dampers,
                    method)
    result = rotor_resonance(blade, config, support, omegas,
                             math.radians(args.collective),
                             aero=not args.no_aero, dampers_off=off,
                             method=method, n_elements=args.elements,
                             n_modes=args.modes, dampers=dampers)
    checks = []
    if args.disturbance:
        raise UsageError("--disturbance: only with the map (--amplitudes or "
                         "--joint-amplitudes) and --time-domain")
    if args.time_domain is not None:
        _check_seconds(args.time_domain, 5)
        from rotorlag.physics.aero import AeroSettings
        from rotorlag.rotor.time_domain import time_domain_check
        air = (AeroSettings() if not args.no_aero and blade.aero is not None
               else None)
        for i, om in enumerate(omegas):
            check = time_domain_check(
                blade, result.config, support, om, args.time_domain,
                math.radians(args.collective), air, off, n_elements=args.
                elements, dampers=dampers)
            check["linear_max_real_part_per_s"] = float(
                result.max_real_part[i])
            checks.append(check)
        result.info["time_domain"] = checks
    if args.plot:
        result.plot(args.plot)
    if args.json:
        print(result.to_json())
        return 0
    info = result.info
    fx, fy = result.body_frequencies_hz
    print(f"ground resonance of {blade.name} x {info['number_of_blades']} "
          f"({config.name}) on {support.name}, collective "
          f"{args.collective:g} deg, {'hover' if info['aero'] else 'in vacuo'}"
          f", {method}" + (f", dampers off on blades {off}" if off else "")
          + (f", dampers {dampers} N m s/rad" if dampers else ""))
    print(f"  body frequencies with the rotor's mass: x {fx:.3f} Hz, "
          f"y {fy:.3f} Hz")
    print("  omega [rad/s]  largest real part [1/s]  of the mode")
    for om, r, name in zip(result.omega, result.max_real_part,
                           result.least_stable):
        print(f"  {om:12.3f}  {r:22.4f}  {name}"
              + ("  (unstable)" if r > 0 else ""))
    for c in checks:
        print(f"  time domain at {c['omega_rad_s']:.3f} rad/s "
              f"({args.time_domain:g} s, {c['wall_time_s']:.1f} s of "
              f"computing): growth rate {c['growth_rate_per_s']:+.4f} 1/s at "
              f"{c['frequency_rad_s']:.3f} rad/s; linear "
              f"{c['linear_max_real_part_per_s']:+.4f} 1/s")
    ranges = result.unstable_ranges()
    end = result.omega[-1]
    print("  unstable: " + (", ".join(
        (f"at {lo:.2f} rad/s" if lo == hi else f"{lo:.2f} to {hi:.2f} rad/s"
         + (" (to the end of the range)" if hi == end else ""))
        for lo, hi in ranges) if ranges else "nowhere in the speed range"))
    return 0


def _check_seconds(seconds, cost):
    """``--time-domain``: 0.5 to 60 s (``cost``: seconds of computing a
    simulated second, for the message)."""
    if not 0.5 <= seconds <= 60:
        raise UsageError(f"--time-domain {seconds:g}: give 0.5 to 60 s "
                         f"(about {cost} s of computing a simulated second)")


def _amplitudes(text, option, by_tip):
    """``option``'s amplitudes: tip leads [m], above 0 and up to 0.5 m
    (``by_tip``), or joint amplitudes [deg], above 0 and up to the
    backbone's largest, returned in radians."""
    from rotorlag.analysis.backbone import MAX_JOINT_AMPLITUDE
    values = np.asarray(parse_list(text, option))
    top, unit = ((0.5, "m") if by_tip
                 else (math.degrees(MAX_JOINT_AMPLITUDE), "deg"))
    if not np.all((values > 0) & (values <= top)):
        raise UsageError(f"{option} {text}: give "
                         f"{'tip' if by_tip else 'joint'} amplitudes above "
                         f"0 and up to {top:g} {unit}")
    return values if by_tip else np.radians(values)


def _map(args, blade, config, support, omegas, dissimilar, method):
    """``--joint-amplitudes`` or ``--amplitudes``: the amplitude-dependent
    stability map and its limit cycles (isotropic rotors, Coleman), and
    with ``--time-domain`` and ``--disturbance`` the nonlinear rotor
    started in the map's whirl."""
    import json

    from rotorlag.rotor.amplitude import limit_cycle_run, stability_map
    if dissimilar or method != "coleman":
        raise UsageError("--joint-amplitudes/--amplitudes: the map is for "
                         "isotropic rotors of 3 or more blades by Coleman "
                         "(no --dampers-off, --dampers or --method floquet)")
    if args.joint_amplitudes and args.amplitudes:
        raise UsageError("give --joint-amplitudes or --amplitudes, not both")
    if (args.time_domain is None) != (args.disturbance is None):
        raise UsageError("the map's time domain needs both --time-domain "
                         "SECONDS and --disturbance DEG,...")
    by_tip = bool(args.amplitudes)
    if by_tip:
        kw = {"tip_amplitudes": _amplitudes(args.amplitudes, "--amplitudes",
                                            by_tip)}
    else:
        kw = {"joint_amplitudes": _amplitudes(
            args.joint_amplitudes, "--joint-amplitudes", by_tip)}
    starts = []
    if args.disturbance:
        starts = _amplitudes(args.disturbance, "--disturbance", by_tip)
        _check_seconds(args.time_domain, 3)
    collective = math.radians(args.collective)
    result = stability_map(blade, config, support, omegas,
                           collective=collective, aero=not args.no_aero,
                           n_elements=args.elements, n_modes=args.modes, **kw)
    runs = [limit_cycle_run(blade, config, support, om, a,
                            args.time_domain, collective,
                            aero=not args.no_aero, n_elements=args.elements,
                            windows=max(2, int(round(args.time_domain))),
                            by_tip=result.by_tip)
            for om in omegas for a in starts]
    if args.plot:
        result.plot(args.plot, runs)
    if args.json:
        out = result.to_dict()
        if runs:
            out["time_domain"] = runs
        print(json.dumps(out))
        return 0
    print(f"amplitude-dependent ground resonance of {blade.name} x "
          f"{blade.number_of_blades} ({config.name}) on {support.name}, "
          f"collective {args.collective:g} deg: largest real part [1/s]")
    if result.by_tip:
        header, values = "tip [mm]", 1e3 * result.axis
    else:
        header, values = "joint [deg]", np.degrees(result.axis)
    print(f"  omega [rad/s] \\ {header} " + " ".join(
        f"{v:9.4f}" for v in values))
    for om, row in zip(result.omega, result.max_real_part):
        print(f"  {om:{len(header) + 17}.3f} " + " ".join(
            f"{r:+9.4f}" for r in row))
    cycles = result.limit_cycles()
    for c in cycles:
        print(f"  limit cycle at {c['omega_rad_s']:.3f} rad/s: joint "
              f"{c['joint_amplitude_deg']:.4f} deg (tip "
              f"{1e3 * c['amplitude_m']:.2f} mm), "
              f"{'stable' if c['stable'] else 'unstable'}, {c['mode']} at "
              f"{c['frequency_rad_s']:.3f} rad/s")
    if not cycles:
        print("  no limit cycle in the amplitude range")
    for r in runs:
        a = r["joint_amplitude_deg"]
        print(f"  time domain at {r['omega_rad_s']:.3f} rad/s from "
              f"{r['start_joint_amplitude_deg']:.4f} deg (tip "
              f"{1e3 * r['start_amplitude_m']:.2f} mm; {r['whirl']['mode']}"
              f"; {r['wall_time_s']:.0f} s of computing): joint amplitude "
              + " ".join(f"{v:.4f}" for v in a) + " deg (tip "
              + " ".join(f"{1e3 * v:.2f}" for v in r["amplitude_m"])
              + " mm) at t = " + " ".join(f"{t:.1f}" for t in r["time_s"])
              + f" s; hub at {r['hub_frequency_rad_s']:.3f} rad/s")
    return 0
