"""Release test speed: wall time of one release test per configuration
(default blade, 12 deg, 150 N, 3 periods, 200 steps a period, and 100 steps
a period, which also meets the step criterion of docs/release.md), the
real-time factor of its time integration (simulated seconds per wall
second), and the shares of the integration spent in the Python force
callbacks (rotating-frame loads, airloads, joint torque) and in the energy
balance (its post-step recording and, after the integration, the strain
and joint energies it takes from Exudyn's sensors and the root's
records), timed by wrapping them; at 150 and 1000 N; and the share of
the point outside the integration (trim, locked-joint reference, load
path, identification), with the trim the point's own and shared by the
study's two forces (``release.trim_reference``). Each figure is the
fastest of ``--repeat`` runs (the machine's timing noise is +-30 %).

    PYTHONPATH=. python3 benchmarks/bench_release.py [--repeat 3]
"""
import argparse
import math
import time

from rotorlag.analysis import release
from rotorlag.analysis.lin2 import resolved
from rotorlag.model import dynamics
from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import NAMES, load_configurations
from rotorlag.model.energy import EnergyBalance
from userfunctions import JointTorque
from userfunctions.batched import BatchedLoads
from timing import timed

SPENT = {"callbacks": 0.0, "energy": 0.0}


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    # every load user function is a BatchedLoads (the rotating-frame loads
    # and the airloads are summed into one)
    BatchedLoads.__call__ = timed(BatchedLoads.__call__, "callbacks", SPENT)
    BatchedLoads.jacobian = timed(BatchedLoads.jacobian, "callbacks", SPENT)
    JointTorque.__call__ = timed(JointTorque.__call__, "callbacks", SPENT)
    EnergyBalance.record = timed(EnergyBalance.record, "energy", SPENT)
    EnergyBalance.arrays = timed(EnergyBalance.arrays, "energy", SPENT)
    integrate = dynamics.simulate
    spent = {}

    def measured(*args, **kwargs):
        SPENT.update(callbacks=0.0, energy=0.0)
        t0 = time.perf_counter()
        n = integrate(*args, **kwargs)
        spent.update(wall=time.perf_counter() - t0,
                     callbacks=SPENT["callbacks"])
        return n

    release.simulate = measured
    blade = default_blade()
    configs = {name: resolved(blade, config) for name, config in
               load_configurations().items() if name in NAMES}
    print("config      force [N]  steps/period  release [s]  integration "
          "[s]  simulated [s]  real-time factor  callbacks  energy record  "
          "setup (own trim / shared trim)")
    for name in NAMES:
        collective = math.radians(12)
        trim = time.perf_counter()
        reference = release.trim_reference(blade, configs[name], collective)
        trim = time.perf_counter() - trim
        for force in (150.0, 1000.0):
            for steps in (200, 100):
                best = None
                for _ in range(args.repeat):
                    result = release.release_test(
                        blade, configs[name], collective, force,
                        steps_per_period=steps, trimmed=reference)
                    spent["energy"] = SPENT["energy"]
                    if best is None or spent["wall"] < best[1]["wall"]:
                        best = (result, dict(spent))
                result, s = best
                sim = result.time[-1]
                # setup: the point less its integration; the trim is the
                # point's own, or shared by the study's two forces
                rest = result.wall_time - s["wall"]
                own = (rest + trim) / (result.wall_time + trim)
                shared = (rest + trim / 2) / (result.wall_time + trim / 2)
                print(f"{name:11s} {force:9.0f} {steps:13d} "
                      f"{result.wall_time + trim:12.2f} {s['wall']:16.2f} "
                      f"{sim:14.3f} {sim / s['wall']:17.2f} "
                      f"{100 * s['callbacks'] / s['wall']:9.0f} % "
                      f"{100 * s['energy'] / s['wall']:12.1f} %  "
                      f"{100 * own:13.0f} % / {100 * shared:.0f} %",
                      flush=True)

if __name__ == "__main__":
    main()
