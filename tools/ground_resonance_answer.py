"""The Bo105-class rotor on the illustrative skid gear (issue 24, item 3):
Mod's amplitude-dependent map (shipped slip torques; at 8 deg also half
and twice them) against the linear configurations Lin, ModNoFrict and Lin2 by Coleman, at
8, 14 and 20 deg collective over 25-55 rad/s. Prints, per case, the
unstable speed ranges of the linear configurations and, for Mod, the
speeds unstable while the sliders stick, the stable limit cycles (joint
deg, tip mm) and the speeds unstable at every amplitude of the map.

    PYTHONPATH=. python3 tools/ground_resonance_answer.py [--out FILE.json]

The gear is illustrative (rotorlag/data/support_skid.toml), not measured
Bo105 data: the answer is the method's, for a gear of this class.
"""
import argparse
import json
import math

import numpy as np

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import stability_map
from rotorlag.rotor.resonance import rotor_resonance

OMEGAS = np.linspace(25.0, 55.0, 31)
AMPLITUDES = np.radians(np.geomspace(0.002, 0.5, 12))


def ranges(omega, unstable):
    out, start = [], None
    for om, u in zip(omega, unstable):
        if u and start is None:
            start = om
        if not u and start is not None:
            out.append((start, prev))
            start = None
        prev = om
    if start is not None:
        out.append((start, prev))
    return [f"{a:.0f}-{b:.0f}" for a, b in out]


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="ground_resonance_answer.json")
    args = parser.parse_args()
    blade, support = default_blade(), load_support("skid")
    results = []
    for deg in (8.0, 14.0, 20.0):
        theta = math.radians(deg)
        for name in ("Lin", "ModNoFrict", "Lin2"):
            r = rotor_resonance(blade, get_configuration(name), support,
                                OMEGAS, theta)
            results.append({"config": name, "collective_deg": deg,
                            "unstable": ranges(OMEGAS, r.max_real_part > 0),
                            "peak_real_part_per_s": float(
                                r.max_real_part.max())})
            print(json.dumps(results[-1]), flush=True)
        for factor in ((0.5, 1.0, 2.0) if deg == 8.0 else (1.0,)):
            config = get_configuration("Mod")
            if factor != 1.0:
                config = config.friction_scaled(factor)
            m = stability_map(blade, config, support, OMEGAS, AMPLITUDES,
                              theta)
            real = m.max_real_part
            results.append({
                "config": config.name, "collective_deg": deg,
                "unstable_stuck": ranges(OMEGAS, real[:, 0] > 0),
                "unstable_everywhere": ranges(OMEGAS, np.all(real > 0, 1)),
                "peak_stuck_real_part_per_s": float(real[:, 0].max()),
                "limit_cycles": [
                    {k: (round(v, 5) if isinstance(v, float) else v)
                     for k, v in c.items()} for c in m.limit_cycles()]})
            print(json.dumps(results[-1]), flush=True)
    with open(args.out, "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
