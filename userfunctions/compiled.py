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
def _mv(m, v):
    """3x3 matrix times vector (``@`` on 3-vectors calls BLAS in numba)."""
    return np.array([m[0, 0] * v[0] + m[0, 1] * v[1] + m[0, 2] * v[2],
                     m[1, 0] * v[0] + m[1, 1] * v[1] + m[1, 2] * v[2],
                     m[2, 0] * v[0] + m[2, 1] * v[1] + m[2, 2] * v[2]])


@njit(cache=True)
def _mtv(m, v):
    """Transposed 3x3 matrix times vector."""
    return np.array([m[0, 0] * v[0] + m[1, 0] * v[1] + m[2, 0] * v[2],
                     m[0, 1] * v[0] + m[1, 1] * v[1] + m[2, 1] * v[2],
                     m[0, 2] * v[0] + m[1, 2] * v[1] + m[2, 2] * v[2]])


@njit(cache=True)
def _mm(a, b):
    """3x3 matrix product."""
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]
    return out


@njit(cache=True)
def _cross(a, b):
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


@njit(cache=True)
def rotating_forces(q, q_t, reference_positions, reference_rotations,
                    first_moment, second_moment, rotor_speed):
    """:meth:`RotatingFrameLoads.forces` for one state (6 n,)."""
    n = reference_positions.shape[0]
    out = np.empty(6 * n)
    r = np.empty((3, 3))
    g = np.empty((3, 3))
    for i in range(n):
        k = 6 * i
        _rotation(reference_rotations[i, 0] + q[k + 3],
                  reference_rotations[i, 1] + q[k + 4],
                  reference_rotations[i, 2] + q[k + 5], r, g)
        w = _mv(g, q_t[k + 3:k + 6])
        big_w = r[2, :] * rotor_speed                   # R^T Omega
        v_body = _mtv(r, q_t[k:k + 3])
        y_body = _mtv(r, reference_positions[i] + q[k:k + 3])
        chi = first_moment[i]
        force_body = (2.0 * _cross(big_w, _cross(w, chi))
                      + _cross(big_w, _cross(big_w, chi)))
        sw = _mv(second_moment[i], big_w)
        torque = (-_cross(chi, 2.0 * _cross(big_w, v_body)
                          + _cross(big_w, _cross(big_w, y_body)))
                  - 2.0 * _cross(sw, w) - _cross(sw, big_w))
        out[k:k + 3] = -_mv(r, force_body)
        out[k + 3:k + 6] = _mtv(g, torque)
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
    out = np.empty(3)
    for c in range(3):
        lo = _interp(a, alphas[p], tables[p, c, j], na)
        out[c] = lo if nm == 1 else (1.0 - w) * lo + w * _interp(
            a, alphas[p], tables[p, c, j + 1], na)
    return out[0], out[1], out[2]


@njit(cache=True)
def aero_forces(q, q_t, segment_reference_positions,
                segment_reference_rotations, reference_rotations, node_a,
                node_b, xi, offset, chord_rotation, rotor_speed, inflow,
                density, lift_factor, chord, width, polar_index, kind,
                linear, alphas, n_alpha, machs, n_mach, tables,
                speed_of_sound):
    """:meth:`AeroLoads.forces` for one state (6 n,)."""
    n = reference_rotations.shape[0]
    out = np.zeros(6 * n)
    moments = np.zeros((n, 3))
    r = np.empty((3, 3))
    g = np.empty((3, 3))
    for s in range(xi.shape[0]):
        a, b, t = node_a[s], node_b[s], xi[s]
        ka, kb = 6 * a, 6 * b
        seg = (1.0 - t) * q[ka:ka + 6] + t * q[kb:kb + 6]
        seg_t = (1.0 - t) * q_t[ka:ka + 6] + t * q_t[kb:kb + 6]
        _rotation(segment_reference_rotations[s, 0] + seg[3],
                  segment_reference_rotations[s, 1] + seg[4],
                  segment_reference_rotations[s, 2] + seg[5], r, g)
        omega = _mv(g, seg_t[3:])
        arm = _mv(r, offset[s])
        position = segment_reference_positions[s] + seg[:3] + arm
        velocity = seg_t[:3] + _mv(r, _cross(omega, offset[s]))
        frame = _mm(r, chord_rotation[s])
        air = np.array([rotor_speed * position[1], -rotor_speed * position[0],
                        -inflow]) - velocity
        u = _mtv(frame, air)
        uy, uz = u[1], u[2]
        speed2 = uy * uy + uz * uz
        speed = math.sqrt(speed2)
        cl, cd, cm = _coefficients(math.atan2(uz, -uy),
                                   speed / speed_of_sound, polar_index[s],
                                   kind, linear, alphas, n_alpha, machs,
                                   n_mach, tables)
        q_dr = 0.5 * density * chord[s] * width[s]
        lift = q_dr * lift_factor[s] * cl * speed
        drag = q_dr * cd * speed
        f_section = np.array([0.0, lift * uz + drag * uy,
                              -lift * uy + drag * uz])
        force = _mv(frame, f_section)
        moment = frame[:, 0] * (q_dr * chord[s] * cm * speed2) \
            + _cross(arm, force)
        out[ka:ka + 3] += (1.0 - t) * force
        out[kb:kb + 3] += t * force
        moments[a] += (1.0 - t) * moment
        moments[b] += t * moment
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
