"""Base of the ``ObjectGenericODE2`` user functions whose generalized forces
come from a vectorized numpy kernel: one call per residual, and a
``jacobianUserFunction`` that evaluates the kernel once on a batch of
central-difference perturbations (instead of Exudyn calling the force
function twice per coordinate)."""
from __future__ import annotations

import contextlib

import numpy as np

#: Central-difference step of the Jacobian (coordinates are O(1) rad or m).
STEP = 1e-6


class BatchedLoads:
    """Subclasses implement :meth:`forces` for states of shape (..., 6 n)
    of ``n`` 6-coordinate nodes, and set ``bandwidth``: the forces on node
    i depend on nodes i - bandwidth .. i + bandwidth only (0: node-local).

    The Jacobian then perturbs every (2 bandwidth + 1)-th node at once
    (their influence ranges do not overlap), so it costs 24 (2 bandwidth +
    1) state evaluations in one batch, whatever the number of nodes.
    """

    calls = 0
    refreshed = 0               # derivatives computed (Jacobian requests)
    bandwidth = None            # None: dense (every coordinate on its own)
    reuse = None                # see :meth:`reused_jacobian`
    _derivatives = None
    _jacobian_time = None

    def forces(self, q, q_t):
        raise NotImplementedError

    def single(self, q, q_t):
        """Forces for one state (Exudyn's call in every Newton iteration);
        subclasses use a compiled kernel here (userfunctions.compiled)."""
        return self.forces(q, q_t)

    def __call__(self, mbs, t, itemNumber, q, q_t):
        self.calls += 1
        q, q_t = np.asarray(q, float), np.asarray(q_t, float)
        f = self.single(q, q_t)
        self.last = (q, q_t, f)     # Newton's last call: the accepted state
        return f

    def forces_at(self, q, q_t):
        """The forces at ``q, q_t``, from the last call when it was there
        (the converged state of a step, read by post-step functions)."""
        last = getattr(self, "last", None)
        if (last is not None and np.array_equal(last[0], q)
                and np.array_equal(last[1], q_t)):
            return last[2]
        return self.forces(q, q_t)

    def _perturbations(self, n):
        """Perturbation patterns (m, n) and, for each, the coordinates
        perturbed together."""
        if self.bandwidth is None:
            return np.eye(n), [[j] for j in range(n)]
        colors = 2 * self.bandwidth + 1
        nodes = n // 6
        patterns, groups = [], []
        for color in range(colors):
            for k in range(6):
                cols = [6 * i + k for i in range(color, nodes, colors)]
                if cols:
                    pattern = np.zeros(n)
                    pattern[cols] = 1.0
                    patterns.append(pattern)
                    groups.append(cols)
        return np.array(patterns), groups

    def derivatives(self, q, q_t):
        """(df/dq, df/dq_t) by central differences, one batched call."""
        q = np.asarray(q, float)
        q_t = np.asarray(q_t, float)
        n = q.size
        patterns, groups = self._perturbations(n)
        m = len(patterns)
        steps = STEP * patterns
        zero = np.zeros_like(steps)
        dq = np.concatenate([steps, -steps, zero, zero])
        dv = np.concatenate([zero, zero, steps, -steps])
        f = self.forces(q + dq, q_t + dv)
        diff_q = (f[:m] - f[m:2 * m]) / (2 * STEP)
        diff_v = (f[2 * m:3 * m] - f[3 * m:]) / (2 * STEP)
        if self.bandwidth is None:
            return diff_q.T, diff_v.T
        d_q = np.zeros((n, n))
        d_v = np.zeros((n, n))
        b = self.bandwidth
        for row, cols in enumerate(groups):
            for col in cols:
                node = col // 6
                rows = slice(6 * max(node - b, 0), 6 * (node + b + 1))
                d_q[rows, col] = diff_q[row, rows]
                d_v[rows, col] = diff_v[row, rows]
        return d_q, d_v

    def jacobian(self, mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        """Exudyn's Jacobian of the left-hand side: the forces are on the
        right, so ``-(fODE2 df/dq + fODE2_t df/dq_t)``."""
        self.calls += 1
        if (self.reuse is None or self._derivatives is None
                or (self.reuse == "step" and t == self._jacobian_time)):
            self._derivatives = self.derivatives(q, q_t)
            self.refreshed += 1
        self._jacobian_time = t
        d_q, d_v = self._derivatives
        return -(fODE2 * d_q + fODE2_t * d_v)

    @contextlib.contextmanager
    def reused_jacobian(self, within="step"):
        """Within: the derivatives of the loads are kept from one Jacobian
        request to the next. ``within="step"`` (a time integration, whose
        steps move the state little): recomputed when Newton asks twice in
        the same step (it then converges badly); ``"solve"`` (one static
        solve): computed at its first Newton iteration and kept for the
        others. The Jacobian decides how fast Newton converges, not where
        (the residual is exact), and Exudyn recomputes the beams' part
        itself. Outside (linearizations) they are computed at every
        request."""
        self.reuse, self._derivatives = within, None
        try:
            yield
        finally:
            self.reuse, self._derivatives = None, None


class SummedLoads(BatchedLoads):
    """Several :class:`BatchedLoads` on the same nodes as one user function:
    one Exudyn call per residual instead of one per part (each call costs
    ~10 us of argument conversion). Each part keeps its ``calls`` count and
    its ``last`` evaluation (read by post-step functions)."""

    def __init__(self, *parts):
        self.parts = parts
        self.bandwidth = max(p.bandwidth for p in parts)
        self.calls = 0

    def forces(self, q, q_t):
        return sum(p.forces(q, q_t) for p in self.parts)

    def single(self, q, q_t):
        total = 0.0
        for p in self.parts:
            p.calls += 1
            f = p.single(q, q_t)
            p.last = (q, q_t, f)
            total = total + f
        return total

    def jacobian(self, mbs, t, itemNumber, q, q_t, fODE2, fODE2_t):
        for p in self.parts:
            p.calls += 1
        return super().jacobian(mbs, t, itemNumber, q, q_t, fODE2, fODE2_t)
