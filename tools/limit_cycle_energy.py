"""Why the time domain's stable limit cycle lies below the describing
function's (issue 24): the default rotor (4 blades, Mod, hover trim at 8
deg) on the skid gear, started in the map's whirl at ``--start`` times the
stable cycle at ``--omega``, integrated; over the record's last
``--window`` seconds, each blade's friction power (the sliders' work) is
set against the describing function's ``k_loss a^2 w / 2`` for a pure
sinusoid of the fitted amplitude ``a`` and frequency ``w`` and against
the same sliders replayed on the recorded angle and on that sinusoid,
and the joint motion's remainder after the sinusoid is split into its
spectral peaks.

    PYTHONPATH=. python3 tools/limit_cycle_energy.py [--omega 36]
        [--seconds 5] [--window 2] [--start 1.3] [--steps 70]

Measured (issue 24's note; 36 rad/s, 5 s at 70 steps a revolution, the
last 2 s, about 45 s of computing): the joint settles at 0.01109 deg (the
describing function: 0.01168) and its sliders dissipate 0.0142 W a
blade, 1.30 times the describing function's 0.0109 W at that amplitude.
The same sliders replayed on the recorded angle give 0.0142 W, on its
fitted sinusoid 0.0109 W (the describing function's, to 3 digits): the
excess is the joint motion's remainder, 3.5 % rms of the fundamental,
mostly the friction torque's odd harmonics (3rd and 5th of the whirl's
23.3 rad/s), which raise the peaks of a motion that barely slips. So the
cycle settles lower.
"""
import argparse
import math

import numpy as np

from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import get_configuration
from rotorlag.inputs.support import load_support
from rotorlag.rotor.amplitude import stability_map, whirl_run
from rotorlag.rotor.time_domain import sinusoid


def peaks(t, x, share=0.1, count=8):
    """The largest spectral peaks of ``x(t)`` (uniform samples): [(rad/s,
    height relative to the largest)]."""
    spectrum = np.abs(np.fft.rfft(x * np.hanning(len(x)), 8 * len(x)))
    w = 2 * math.pi * np.fft.rfftfreq(8 * len(x), t[1] - t[0])
    top = [i for i in range(1, len(spectrum) - 1)
           if spectrum[i - 1] < spectrum[i] > spectrum[i + 1]
           and spectrum[i] > share * spectrum.max()]
    top = sorted(top, key=lambda i: -spectrum[i])[:count]
    return [(w[i], spectrum[i] / spectrum.max()) for i in sorted(top)]


def replayed(torque, sliders, t, angle, w):
    """The friction power [W] of ``torque``'s Iwan sliders (from
    ``sliders``) driven through ``angle`` at the times ``t`` (the
    record's steps), over the whole periods ``2 pi / w`` after the
    first."""
    friction, slip = torque.friction, torque.slip.tolist()
    z, work = list(sliders), []
    for y in angle:
        z, _, step = friction.step_of(float(y), z, slip)
        work.append(sum(step))
    period = 2 * math.pi / w
    periods = int((t[-1] - t[0]) / period) - 1
    keep = t > t[-1] - periods * period
    return float(np.sum(np.asarray(work)[keep]) / (periods * period))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--omega", type=float, default=36.0)
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--window", type=float, default=2.0)
    parser.add_argument("--start", type=float, default=1.3)
    parser.add_argument("--steps", type=int, default=70)
    args = parser.parse_args()
    blade, support = default_blade(), load_support("skid")
    config, theta = get_configuration("Mod"), math.radians(8.0)
    m = stability_map(blade, config, support, [args.omega], np.radians(
        [0.002, 0.008, 0.03, 0.06]), theta)
    cycle = [c for c in m.limit_cycles() if c["stable"]][0]
    a = math.radians(cycle["joint_amplitude_deg"])
    run = whirl_run(blade, config, support, args.omega, a, args.seconds,
                    theta, start=args.start * a,
                    steps_per_revolution=args.steps)
    w_r = run.frequency
    print(f"{args.omega:g} rad/s: describing function's stable cycle "
          f"{cycle['joint_amplitude_deg']:.5f} deg at w_r {w_r:.3f} rad/s")
    for k, (model, r) in enumerate(zip(run.models, run.records)):
        keep = r["time"] >= args.seconds - args.window
        t, x = r["time"][keep], r["angle"][keep]
        amplitude, w = sinusoid(t, x, w_r)
        work = r["work"][keep].sum(axis=1)
        power = (work[-1] - work[0]) / (t[-1] - t[0])
        eq = run.blade.equivalent(amplitude, w)
        single = 0.5 * eq.loss_stiffness * amplitude**2 * w
        basis = np.column_stack([np.ones_like(t), np.sin(w * t),
                                 np.cos(w * t)])
        fitted = basis @ np.linalg.lstsq(basis, x, rcond=None)[0]
        rest = x - fitted
        torque = model.root.torque
        sliders = r["sliders"][keep][0]
        replay = [replayed(torque, sliders, t, y, w) for y in (x, fitted)]
        print(f"  blade {k + 1}: {math.degrees(amplitude):.5f} deg at "
              f"{w:.3f} rad/s; friction power {power:.5f} W, describing "
              f"function {single:.5f} W (x{power / single:.3f}); the "
              f"sliders replayed on the recorded angle {replay[0]:.5f} W, "
              f"on its fitted sinusoid {replay[1]:.5f} W; remainder "
              f"{np.std(rest) / amplitude:.1%} rms of the fundamental, "
              f"peaks " + ", ".join(f"{f:.1f} ({h:.2f})"
                                    for f, h in peaks(t, rest)))


if __name__ == "__main__":
    main()
