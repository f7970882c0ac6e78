"""Compiled (numba) kernel of the rotor's hub coupling
(:class:`rotorlag.rotor.time_domain.HubCoupling`): for one state of the
hub and the N blades' ``NodeRigidBodyRxyz`` nodes, the in-plane rows of
the mass coupling ``R_k B_k`` and the hub's inertial force
``sum_k R_k (-Omega^2 c_k + 2 Omega J c_k' + a_k)`` (the numpy reference:
``HubCoupling.first_moments`` and ``HubCoupling._b_matrix``; they agree
to round-off, ``tests/test_resonance_time.py``)."""
from __future__ import annotations

import math

import numpy as np

from .compiled import _rotation, njit


@njit(cache=True)
def hub_terms(q, q_t, t, mass, chi, reference_positions,
              reference_rotations, phases, rotor_speed, coupling, inertial):
    """Fills ``coupling`` (2, 6 n N) and ``inertial`` (2,) in place; ``q``,
    ``q_t``: the coupling item's coordinates ``[h, blade 1, ..., blade N]``
    (6 a node)."""
    n_blades = phases.shape[0]
    n = mass.shape[0]
    r = np.empty((3, 3))
    g = np.empty((3, 3))
    om = rotor_speed
    f0 = 0.0
    f1 = 0.0
    for k in range(n_blades):
        psi = om * t + phases[k]
        cp, sp = math.cos(psi), math.sin(psi)
        c0 = c1 = ct0 = ct1 = a0 = a1 = 0.0
        for i in range(n):
            base = 2 + 6 * (k * n + i)
            b = reference_rotations[i, 1] + q[base + 4]
            c = reference_rotations[i, 2] + q[base + 5]
            _rotation(reference_rotations[i, 0] + q[base + 3], b, c, r, g)
            da, db, dc = q_t[base + 3], q_t[base + 4], q_t[base + 5]
            w0 = g[0, 0] * da + g[0, 1] * db
            w1 = g[1, 0] * da + g[1, 1] * db
            w2 = g[2, 0] * da + dc
            cb, sb, cc, sc = math.cos(b), math.sin(b), math.cos(c), math.sin(c)
            # (dG/dt) a'
            d0 = (-sb * cc * db - cb * sc * dc) * da + cc * dc * db
            d1 = (sb * sc * db - cb * cc * dc) * da - sc * dc * db
            d2 = cb * db * da
            x0, x1, x2 = chi[i, 0], chi[i, 1], chi[i, 2]
            m = mass[i]
            c0 += m * (reference_positions[i, 0] + q[base]) + (
                r[0, 0] * x0 + r[0, 1] * x1 + r[0, 2] * x2)
            c1 += m * (reference_positions[i, 1] + q[base + 1]) + (
                r[1, 0] * x0 + r[1, 1] * x1 + r[1, 2] * x2)
            # w x chi
            e0 = w1 * x2 - w2 * x1
            e1 = w2 * x0 - w0 * x2
            e2 = w0 * x1 - w1 * x0
            ct0 += m * q_t[base] + r[0, 0] * e0 + r[0, 1] * e1 + r[0, 2] * e2
            ct1 += m * q_t[base + 1] + r[1, 0] * e0 + r[1, 1] * e1 \
                + r[1, 2] * e2
            # (dG/dt a') x chi + w x (w x chi)
            h0 = d1 * x2 - d2 * x1 + w1 * e2 - w2 * e1
            h1 = d2 * x0 - d0 * x2 + w2 * e0 - w0 * e2
            h2 = d0 * x1 - d1 * x0 + w0 * e1 - w1 * e0
            a0 += r[0, 0] * h0 + r[0, 1] * h1 + r[0, 2] * h2
            a1 += r[1, 0] * h0 + r[1, 1] * h1 + r[1, 2] * h2
            col = base - 2
            coupling[0, col] = cp * m
            coupling[1, col] = sp * m
            coupling[0, col + 1] = -sp * m
            coupling[1, col + 1] = cp * m
            coupling[0, col + 2] = 0.0
            coupling[1, col + 2] = 0.0
            for j in range(3):
                # R (G e_j x chi), its in-plane rows, turned by R_k
                gj0, gj1, gj2 = g[0, j], g[1, j], g[2, j]
                y0 = gj1 * x2 - gj2 * x1
                y1 = gj2 * x0 - gj0 * x2
                y2 = gj0 * x1 - gj1 * x0
                b0 = r[0, 0] * y0 + r[0, 1] * y1 + r[0, 2] * y2
                b1 = r[1, 0] * y0 + r[1, 1] * y1 + r[1, 2] * y2
                coupling[0, col + 3 + j] = cp * b0 - sp * b1
                coupling[1, col + 3 + j] = sp * b0 + cp * b1
        i0 = -om * om * c0 - 2.0 * om * ct1 + a0
        i1 = -om * om * c1 + 2.0 * om * ct0 + a1
        f0 += cp * i0 - sp * i1
        f1 += sp * i0 + cp * i1
    inertial[0] = f0
    inertial[1] = f1
