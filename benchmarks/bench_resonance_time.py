"""Rotor time-domain speed (rotorlag/rotor/time_domain.py): the default
4-bladed rotor (Lin) on the skid gear at 46 rad/s, hub kicked sideways,
integrated at 200 steps a revolution, in vacuo and trimmed with airloads
(8 deg): wall time per simulated second and per revolution, the real-time
factor, Newton's residuals and Jacobians a step, the shares of the hub
coupling's and the blades' Python callbacks (timed by wrapping them), and
the top entries of a cProfile of the in-vacuo run. Each figure is the
fastest of ``--repeat`` runs (the machine's timing noise is +-30 %).

    PYTHONPATH=. python3 benchmarks/bench_resonance_time.py [--seconds 1]
        [--repeat 1] [--no-profile]
"""
import argparse
import cProfile
import io
import math
import pstats
import time

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import load_configurations
from rotorlag.inputs.support import load_support
from rotorlag.physics.aero import AeroSettings
from rotorlag.rotor.time_domain import HubCoupling, RotorTimeDomain
from userfunctions.batched import BatchedLoads
from timing import timed

SPENT = {"coupling": 0.0, "blades": 0.0}


def run(rotor, seconds, steps):
    rotor.set_state(hub_velocity=(0.0, 0.01))
    for key in SPENT:
        SPENT[key] = 0.0
    rotor.coupling.calls = dict.fromkeys(rotor.coupling.calls, 0)
    return rotor.simulate(seconds, steps_per_revolution=steps)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--steps", type=int, default=200,
                        help="steps a revolution")
    parser.add_argument("--no-profile", action="store_true")
    args = parser.parse_args()
    blade, lin = default_blade(), load_configurations()["Lin"]
    support, omega = load_support("skid"), 46.0
    # the callbacks, timed (class attributes: every instance)
    for name in ("mass_matrix", "force", "jacobian"):
        setattr(HubCoupling, name, timed(getattr(HubCoupling, name),
                                         "coupling", SPENT))
    BatchedLoads.__call__ = timed(BatchedLoads.__call__, "blades", SPENT)
    revolution = 2 * math.pi / omega
    print(f"default rotor, 4 blades (Lin), skid gear, {omega} rad/s, "
          f"{args.steps} steps a revolution, {args.seconds:g} s simulated")
    for label, aero, collective in (("in vacuo", None, 0.0),
                                    ("airloads 8 deg", AeroSettings(),
                                     math.radians(8))):
        start = time.perf_counter()
        rotor = RotorTimeDomain(blade, lin, support, omega, collective,
                                aero=aero)
        built = time.perf_counter() - start
        best = None
        for _ in range(args.repeat):
            res = run(rotor, args.seconds, args.steps)
            if best is None or res.wall_time < best[0].wall_time:
                best = (res, dict(SPENT))
        res, spent = best
        per_s = res.wall_time / args.seconds
        steps = res.info["steps"]
        calls = res.info["calls"]
        print(f"\n{label}: {rotor.size} coordinates, built and trimmed in "
              f"{built:.2f} s")
        print(f"  {per_s:.2f} s per simulated second, "
              f"{per_s * revolution:.3f} s per revolution, real-time "
              f"factor {1 / per_s:.2f}")
        print(f"  {res.wall_time / steps * 1e3:.2f} ms a step; "
              f"{calls['force'] / steps:.2f} residuals and "
              f"{calls['jacobian'] / steps:.3f} Jacobians a step")
        print(f"  Python callbacks: hub coupling (mass, forces, airloads, "
              f"Jacobian) {spent['coupling'] / res.wall_time:.0%}, blades' "
              f"rotating-frame loads {spent['blades'] / res.wall_time:.0%}; "
              f"the rest is Exudyn")
    if args.no_profile:
        return
    rotor = RotorTimeDomain(blade, lin, support, omega)
    profile = cProfile.Profile()
    profile.enable()
    run(rotor, min(args.seconds, 0.5), args.steps)
    profile.disable()
    out = io.StringIO()
    pstats.Stats(profile, stream=out).sort_stats("tottime").print_stats(12)
    print("\nprofile (in vacuo, by own time):")
    print("\n".join(out.getvalue().splitlines()[4:]))


if __name__ == "__main__":
    main()
