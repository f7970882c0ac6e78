"""Compiled (numba) force kernels of the user functions for one state: the
rotating-frame loads of :class:`userfunctions.RotatingFrameLoads` and the
airloads of :class:`userfunctions.aero.AeroLoads`.

The numpy kernels (``forces`` of those classes, vectorized over batches of
states) stay the reference and serve the batched Jacobians; these loops do
the same arithmetic for the single state Exudyn asks for in every Newton
iteration, where numpy's per-operation overhead on arrays of 10-24 rows
dominated (``benchmarks/bench_release.py``). ``tests/test_compiled.py``
checks them against the numpy kernels to round-off.

With ``ROTORLAG_COMPILED=0`` :data:`AVAILABLE` is False and the numpy
kernels run (the same loops, uncompiled, for debugging and benchmarks).
"""
from __future__ import annotations

import math
import os

import numpy as np

if os.environ.get("ROTORLAG_COMPILED", "1") == "0":
    AVAILABLE = False

    def njit(*args, **kwargs):
        return lambda function: function
else:
    # numba is a dependency: a failed install fails here, loudly
    from numba import njit
    AVAILABLE = True


@njit(cache=True)
def _rotation(a0, a1, a2, r, g):
    """Tait-Bryan xyz rotation matrix R and local G matrix, in place."""
    c0, c1, c2 = math.cos(a0), math.cos(a1), math.cos(a2)
    s0, s1, s2 = math.sin(a0), math.sin(a1), math.sin(a2)
    r[0, 0] = c1 * c2
    r[0, 1] = -c1 * s2
    r[0, 2] = s1
    r[1, 0] = s0 * s1 * c2 + c0 * s2
    r[1, 1] = -s0 * s1 * s2 + c0 * c2
    r[1, 2] = -s0 * c1
    r[2, 0] = -c0 * s1 * c2 + s0 * s2
    r[2, 1] = c0 * s1 * s2 + s0 * c2
    r[2, 2] = c0 * c1
    g[0, 0] = c1 * c2
    g[0, 1] = s2
    g[0, 2] = 0.0
    g[1, 0] = -c1 * s2
    g[1, 1] = c2
    g[1, 2] = 0.0
    g[2, 0] = s1
    g[2, 1] = 0.0
    g[2, 2] = 1.0


@njit(cache=True)
def _mtv(m, v):
    """Transposed 3x3 matrix times vector."""
    return np.array([m[0, 0] * v[0] + m[1, 0] * v[1] + m[2, 0] * v[2],
                     m[0, 1] * v[0] + m[1, 1] * v[1] + m[2, 1] * v[2],
                     m[0, 2] * v[0] + m[1, 2] * v[1] + m[2, 2] * v[2]])


@njit(cache=True)
def _x(a0, a1, a2, b0, b1, b2):
    """Cross product of two 3-vectors given by components (a tuple: no
    array to allocate)."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True)
def rotating_forces(q, q_t, reference_positions, reference_rotations,
                    first_moment, second_moment, rotor_speed):
    """:meth:`RotatingFrameLoads.forces` for one state (6 n,), in scalar
    arithmetic (the small arrays of the vector form were most of its
    cost)."""
    n = reference_positions.shape[0]
    out = np.empty(6 * n)
    r = np.empty((3, 3))
    g = np.empty((3, 3))
    for i in range(n):
        k = 6 * i
        _rotation(reference_rotations[i, 0] + q[k + 3],
                  reference_rotations[i, 1] + q[k + 4],
                  reference_rotations[i, 2] + q[k + 5], r, g)
        a0, a1, a2 = q_t[k + 3], q_t[k + 4], q_t[k + 5]
        w0 = g[0, 0] * a0 + g[0, 1] * a1 + g[0, 2] * a2
        w1 = g[1, 0] * a0 + g[1, 1] * a1 + g[1, 2] * a2
        w2 = g[2, 0] * a0 + g[2, 1] * a1 + g[2, 2] * a2
        W0, W1, W2 = (r[2, 0] * rotor_speed, r[2, 1] * rotor_speed,
                      r[2, 2] * rotor_speed)              # R^T Omega
        x0, x1, x2 = q_t[k], q_t[k + 1], q_t[k + 2]
        v0 = r[0, 0] * x0 + r[1, 0] * x1 + r[2, 0] * x2
        v1 = r[0, 1] * x0 + r[1, 1] * x1 + r[2, 1] * x2
        v2 = r[0, 2] * x0 + r[1, 2] * x1 + r[2, 2] * x2
        x0 = reference_positions[i, 0] + q[k]
        x1 = reference_positions[i, 1] + q[k + 1]
        x2 = reference_positions[i, 2] + q[k + 2]
        y0 = r[0, 0] * x0 + r[1, 0] * x1 + r[2, 0] * x2
        y1 = r[0, 1] * x0 + r[1, 1] * x1 + r[2, 1] * x2
        y2 = r[0, 2] * x0 + r[1, 2] * x1 + r[2, 2] * x2
        c0, c1, c2 = first_moment[i, 0], first_moment[i, 1], \
            first_moment[i, 2]
        # force_body = 2 W x (w x chi) + W x (W x chi)
        e0, e1, e2 = _x(w0, w1, w2, c0, c1, c2)
        e0, e1, e2 = _x(W0, W1, W2, e0, e1, e2)
        h0, h1, h2 = _x(W0, W1, W2, c0, c1, c2)
        h0, h1, h2 = _x(W0, W1, W2, h0, h1, h2)
        f0, f1, f2 = 2.0 * e0 + h0, 2.0 * e1 + h1, 2.0 * e2 + h2
        sm = second_moment[i]
        s0 = sm[0, 0] * W0 + sm[0, 1] * W1 + sm[0, 2] * W2     # S W
        s1 = sm[1, 0] * W0 + sm[1, 1] * W1 + sm[1, 2] * W2
        s2 = sm[2, 0] * W0 + sm[2, 1] * W1 + sm[2, 2] * W2
        # torque = -chi x (2 W x v + W x (W x y)) - 2 (S W) x w
        #          - (S W) x W
        e0, e1, e2 = _x(W0, W1, W2, v0, v1, v2)
        h0, h1, h2 = _x(W0, W1, W2, y0, y1, y2)
        h0, h1, h2 = _x(W0, W1, W2, h0, h1, h2)
        e0, e1, e2 = _x(c0, c1, c2, 2.0 * e0 + h0, 2.0 * e1 + h1,
                        2.0 * e2 + h2)
        h0, h1, h2 = _x(s0, s1, s2, w0, w1, w2)
        d0, d1, d2 = _x(s0, s1, s2, W0, W1, W2)
        t0 = -e0 - 2.0 * h0 - d0
        t1 = -e1 - 2.0 * h1 - d1
        t2 = -e2 - 2.0 * h2 - d2
        out[k] = -(r[0, 0] * f0 + r[0, 1] * f1 + r[0, 2] * f2)
        out[k + 1] = -(r[1, 0] * f0 + r[1, 1] * f1 + r[1, 2] * f2)
        out[k + 2] = -(r[2, 0] * f0 + r[2, 1] * f1 + r[2, 2] * f2)
        out[k + 3] = g[0, 0] * t0 + g[1, 0] * t1 + g[2, 0] * t2
        out[k + 4] = g[0, 1] * t0 + g[1, 1] * t1 + g[2, 1] * t2
        out[k + 5] = g[0, 2] * t0 + g[1, 2] * t1 + g[2, 2] * t2
    return out


@njit(cache=True)
def _interp(x, xs, ys, n):
    """np.interp on the first n entries of xs, ys (ends held)."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[n - 1]:
        return ys[n - 1]
    j = np.searchsorted(xs[:n], x, side="right") - 1
    t = (x - xs[j]) / (xs[j + 1] - xs[j])
    return (1.0 - t) * ys[j] + t * ys[j + 1]


@njit(cache=True)
def _coefficients(alpha, mach, p, kind, linear, alphas, n_alpha, machs,
                  n_mach, tables):
    """(c_l, c_d, c_m) of polar p (kind 0: LinearPolar, 1: TablePolar)."""
    if kind[p] == 0:
        slope, zero, cd0, cd2, cl_max, cm0 = linear[p]
        a = alpha - zero
        cl = min(max(slope * a, -cl_max), cl_max)
        return cl, cd0 + cd2 * a * a, cm0
    a = (alpha + math.pi) % (2.0 * math.pi) - math.pi
    na, nm = n_alpha[p], n_mach[p]
    if nm == 1:
        j, w = 0, 0.0
    else:
        m = min(max(mach, machs[p, 0]), machs[p, nm - 1])
        j = min(max(np.searchsorted(machs[p, :nm], m, side="right") - 1, 0),
                nm - 2)
        w = (m - machs[p, j]) / (machs[p, j + 1] - machs[p, j])
    return (_blend(a, alphas[p], tables[p, 0], j, w, na, nm),
            _blend(a, alphas[p], tables[p, 1], j, w, na, nm),
            _blend(a, alphas[p], tables[p, 2], j, w, na, nm))


@njit(cache=True)
def _blend(a, alphas, table, j, w, na, nm):
    """One coefficient of a table polar: interpolated in alpha in Mach
    block j, blended with block j + 1 by w."""
    lo = _interp(a, alphas, table[j], na)
    return lo if nm == 1 else (1.0 - w) * lo + w * _interp(
        a, alphas, table[j + 1], na)


@njit(cache=True)
def aero_forces(q, q_t, segment_reference_positions,
                segment_reference_rotations, reference_rotations, node_a,
                node_b, xi, offset, chord_rotation, rotor_speed, inflow,
                density, lift_factor, chord, width, polar_index, kind,
                linear, alphas, n_alpha, machs, n_mach, tables,
                speed_of_sound):
    """:meth:`AeroLoads.forces` for one state (6 n,). Scalar arithmetic
    in the segment loop: the small arrays of the vector form (15 a
    segment) were most of its cost (30 us -> benchmarks/README.md)."""
    n = reference_rotations.shape[0]
    out = np.zeros(6 * n)
    moments = np.zeros((n, 3))
    r = np.empty((3, 3))
    g = np.empty((3, 3))
    frame = np.empty((3, 3))
    seg = np.empty(6)
    seg_t = np.empty(6)
    for s in range(xi.shape[0]):
        a, b, t = node_a[s], node_b[s], xi[s]
        ka, kb = 6 * a, 6 * b
        for j in range(6):
            seg[j] = (1.0 - t) * q[ka + j] + t * q[kb + j]
            seg_t[j] = (1.0 - t) * q_t[ka + j] + t * q_t[kb + j]
        _rotation(segment_reference_rotations[s, 0] + seg[3],
                  segment_reference_rotations[s, 1] + seg[4],
                  segment_reference_rotations[s, 2] + seg[5], r, g)
        w0 = g[0, 0] * seg_t[3] + g[0, 1] * seg_t[4] + g[0, 2] * seg_t[5]
        w1 = g[1, 0] * seg_t[3] + g[1, 1] * seg_t[4] + g[1, 2] * seg_t[5]
        w2 = g[2, 0] * seg_t[3] + g[2, 1] * seg_t[4] + g[2, 2] * seg_t[5]
        o0, o1, o2 = offset[s, 0], offset[s, 1], offset[s, 2]
        arm0 = r[0, 0] * o0 + r[0, 1] * o1 + r[0, 2] * o2
        arm1 = r[1, 0] * o0 + r[1, 1] * o1 + r[1, 2] * o2
        arm2 = r[2, 0] * o0 + r[2, 1] * o1 + r[2, 2] * o2
        p0 = segment_reference_positions[s, 0] + seg[0] + arm0
        p1 = segment_reference_positions[s, 1] + seg[1] + arm1
        c0 = w1 * o2 - w2 * o1                    # omega x offset
        c1 = w2 * o0 - w0 * o2
        c2 = w0 * o1 - w1 * o0
        v0 = seg_t[0] + (r[0, 0] * c0 + r[0, 1] * c1 + r[0, 2] * c2)
        v1 = seg_t[1] + (r[1, 0] * c0 + r[1, 1] * c1 + r[1, 2] * c2)
        v2 = seg_t[2] + (r[2, 0] * c0 + r[2, 1] * c1 + r[2, 2] * c2)
        cr = chord_rotation[s]
        for i in range(3):
            for j in range(3):
                frame[i, j] = (r[i, 0] * cr[0, j] + r[i, 1] * cr[1, j]
                               + r[i, 2] * cr[2, j])
        air0 = rotor_speed * p1 - v0
        air1 = -rotor_speed * p0 - v1
        air2 = -inflow - v2
        uy = frame[0, 1] * air0 + frame[1, 1] * air1 + frame[2, 1] * air2
        uz = frame[0, 2] * air0 + frame[1, 2] * air1 + frame[2, 2] * air2
        speed2 = uy * uy + uz * uz
        speed = math.sqrt(speed2)
        cl, cd, cm = _coefficients(math.atan2(uz, -uy),
                                   speed / speed_of_sound, polar_index[s],
                                   kind, linear, alphas, n_alpha, machs,
                                   n_mach, tables)
        q_dr = 0.5 * density * chord[s] * width[s]
        lift = q_dr * lift_factor[s] * cl * speed
        drag = q_dr * cd * speed
        fy = lift * uz + drag * uy
        fz = -lift * uy + drag * uz
        f0 = frame[0, 1] * fy + frame[0, 2] * fz     # frame @ (0, fy, fz)
        f1 = frame[1, 1] * fy + frame[1, 2] * fz
        f2 = frame[2, 1] * fy + frame[2, 2] * fz
        pitching = q_dr * chord[s] * cm * speed2
        m0 = frame[0, 0] * pitching + (arm1 * f2 - arm2 * f1)
        m1 = frame[1, 0] * pitching + (arm2 * f0 - arm0 * f2)
        m2 = frame[2, 0] * pitching + (arm0 * f1 - arm1 * f0)
        out[ka] += (1.0 - t) * f0
        out[ka + 1] += (1.0 - t) * f1
        out[ka + 2] += (1.0 - t) * f2
        out[kb] += t * f0
        out[kb + 1] += t * f1
        out[kb + 2] += t * f2
        moments[a, 0] += (1.0 - t) * m0
        moments[a, 1] += (1.0 - t) * m1
        moments[a, 2] += (1.0 - t) * m2
        moments[b, 0] += t * m0
        moments[b, 1] += t * m1
        moments[b, 2] += t * m2
    for i in range(n):
        k = 6 * i
        _rotation(reference_rotations[i, 0] + q[k + 3],
                  reference_rotations[i, 1] + q[k + 4],
                  reference_rotations[i, 2] + q[k + 5], r, g)
        out[k + 3:k + 6] = _mtv(g, _mtv(r, moments[i]))
    return out


def polar_arrays(polars):
    """The polars of a :class:`rotorlag.physics.aero.Segments` as the padded arrays
    of :func:`aero_forces` (kind, linear parameters, alpha, Mach and
    coefficient tables); None for a polar type it does not know."""
    from rotorlag.inputs.airfoil import LinearPolar, TablePolar
    count = len(polars)
    tabled = [p for p in polars if isinstance(p, TablePolar)]
    na = max([len(p.alpha) for p in tabled] + [1])
    nm = max([len(p.mach) for p in tabled] + [1])
    kind = np.zeros(count, np.int64)
    linear = np.zeros((count, 6))
    alphas = np.zeros((count, na))
    machs = np.zeros((count, nm))
    n_alpha = np.ones(count, np.int64)
    n_mach = np.ones(count, np.int64)
    tables = np.zeros((count, 3, nm, na))
    for i, p in enumerate(polars):
        if isinstance(p, LinearPolar):
            linear[i] = (p.lift_slope, p.zero_lift_angle, p.cd0, p.cd2,
                         p.cl_max, p.cm0)
        elif isinstance(p, TablePolar):
            kind[i] = 1
            n_alpha[i], n_mach[i] = len(p.alpha), len(p.mach)
            alphas[i, :len(p.alpha)] = p.alpha
            machs[i, :len(p.mach)] = p.mach
            for c, table in enumerate((p.cl, p.cd, p.cm)):
                tables[i, c, :len(p.mach), :len(p.alpha)] = np.reshape(
                    table, (len(p.mach), len(p.alpha)))
        else:
            return None
    return kind, linear, alphas, n_alpha, machs, n_mach, tables
