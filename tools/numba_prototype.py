"""Measurement prototype (not used by the package): the rotating-frame
generalized forces of ``userfunctions.RotatingFrameLoads.forces`` for one
state as a numba kernel, against the numpy kernel. Needs ``pip install
numba`` (not a dependency of rotorlag).

    PYTHONPATH=. python3 tools/numba_prototype.py

Measured 2026-12-13 (numba 0.68.1): identical forces (max difference 0.0),
numpy 119 us a call, this straightforward numba port 25 us (small
temporaries per node; scalar code would be faster); compile 5.4 s on the
first run, 0.25 s from numba's cache afterwards. See benchmarks/README.md
(bench_release) for why compiled callbacks are the way to the real-time
aim.
"""
import math
import time

import numpy as np
from numba import njit


@njit(cache=True)
def rotating_forces(q, q_t, ref_pos, ref_rot, chi, second, omega_shaft):
    n = ref_pos.shape[0]
    out = np.empty(6 * n)
    for i in range(n):
        a0 = ref_rot[i, 0] + q[6 * i + 3]
        a1 = ref_rot[i, 1] + q[6 * i + 4]
        a2 = ref_rot[i, 2] + q[6 * i + 5]
        c0, c1, c2 = np.cos(a0), np.cos(a1), np.cos(a2)
        s0, s1, s2 = np.sin(a0), np.sin(a1), np.sin(a2)
        r = np.empty((3, 3))
        r[0, 0], r[0, 1], r[0, 2] = c1 * c2, -c1 * s2, s1
        r[1, 0] = s0 * s1 * c2 + c0 * s2
        r[1, 1] = -s0 * s1 * s2 + c0 * c2
        r[1, 2] = -s0 * c1
        r[2, 0] = -c0 * s1 * c2 + s0 * s2
        r[2, 1] = c0 * s1 * s2 + s0 * c2
        r[2, 2] = c0 * c1
        g = np.zeros((3, 3))
        g[0, 0], g[0, 1], g[1, 0] = c1 * c2, s2, -c1 * s2
        g[1, 1], g[2, 0], g[2, 2] = c2, s1, 1.0
        w = g @ q_t[6 * i + 3:6 * i + 6]
        big_w = r[2, :] * omega_shaft                    # R^T Omega
        x = ref_pos[i] + q[6 * i:6 * i + 3]
        vb = r.T @ q_t[6 * i:6 * i + 3]
        yb = r.T @ x
        c = chi[i]
        fb = 2.0 * np.cross(big_w, np.cross(w, c)) + np.cross(
            big_w, np.cross(big_w, c))
        sw = second[i] @ big_w
        torque = (-np.cross(c, 2.0 * np.cross(big_w, vb)
                            + np.cross(big_w, np.cross(big_w, yb)))
                  - 2.0 * np.cross(sw, w) - np.cross(sw, big_w))
        out[6 * i:6 * i + 3] = -(r @ fb)
        out[6 * i + 3:6 * i + 6] = g.T @ torque
    return out


def main():
    from rotorlag.aero import AeroSettings
    from rotorlag.blade import default_blade
    from rotorlag.configurations import load_configurations
    from rotorlag.trim import hover_trim
    blade = default_blade()
    model = load_configurations()["Lin"].model(
        blade, None, math.radians(12), 9, aero=AeroSettings())
    hover_trim(blade, math.radians(12), model=model)
    loads = model.rotating_loads
    n = 6 * len(model.nodes)
    rng = np.random.default_rng(0)
    q = np.array(model.mbs.systemData.GetODE2Coordinates())[:n] \
        + 0.01 * rng.standard_normal(n)
    q_t = rng.standard_normal(n)
    args = (loads.reference_positions, loads.reference_rotations,
            loads.first_moment, loads.second_moment, loads.rotor_speed)
    t0 = time.perf_counter()
    fast = rotating_forces(q, q_t, *args)
    print(f"first call (compile or cache load) {time.perf_counter() - t0:.2f} s")
    print(f"max difference {np.max(np.abs(fast - loads.forces(q, q_t))):.3g} N")

    def per_call(function, k=5000):
        function()
        t = time.perf_counter()
        for _ in range(k):
            function()
        return (time.perf_counter() - t) / k * 1e6

    print(f"numpy {per_call(lambda: loads.forces(q, q_t)):.1f} us, numba "
          f"{per_call(lambda: rotating_forces(q, q_t, *args)):.1f} us a call")


if __name__ == "__main__":
    main()
