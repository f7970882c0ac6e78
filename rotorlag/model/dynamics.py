"""Time integration of a :class:`rotorlag.model.blade_model.BladeModel` from its current
(static) state with Exudyn's generalized-alpha solver.

Path-dependent states (friction sliders) and the dynamic inflow are advanced
by the model's post-step hooks after every accepted step. The step size and
the Newton tolerance are arguments: their effect on results is part of the
release-test convergence study.
"""
from __future__ import annotations

import exudyn as exu

from rotorlag.physics.inflow import PittPetersUniform

#: Default Newton relative tolerance of the time integration; 1e-8 costs
#: about 30x more iterations with EA ~ 1e9 N (docs/exudyn-notes.md).
DYNAMIC_TOLERANCE = 1e-6


def simulate(model, end_time, step, spectral_radius=0.9,
             tolerance=DYNAMIC_TOLERANCE, record=None):
    """Integrate ``model`` for ``end_time`` [s] with step ``step`` [s].

    ``record(model, t)`` is called after every accepted step (e.g. to
    store signals). Returns the number of steps.
    """
    ss = model.settings
    n = max(1, int(round(end_time / step)))
    ss.timeIntegration.endTime = float(end_time)
    ss.timeIntegration.numberOfSteps = n
    ss.timeIntegration.startTime = 0.0
    ss.timeIntegration.generalizedAlpha.spectralRadius = spectral_radius
    ss.timeIntegration.newton.relativeTolerance = tolerance
    ss.timeIntegration.newton.absoluteTolerance = model.absolute_tolerance
    ss.timeIntegration.verboseMode = 0
    ss.timeIntegration.adaptiveStep = False
    # modified Newton: the Jacobian is kept while Newton converges well
    # (Exudyn recomputes it otherwise); identified frequency and damping of
    # a release test agree with full Newton to 1e-5, at half the cost
    ss.timeIntegration.newton.useModifiedNewton = True
    hooks = model.post_step_hooks
    added = []
    if model.aero is not None and model.aero.dynamic_inflow:
        inflow = PittPetersUniform(model)
        inflow.time = 0.0
        added.append(inflow)
        model.inflow_history = inflow.history
    if record is not None:
        added.append(record)
    hooks.extend(added)
    model.integrating = True
    try:
        with model.loads.reused_jacobian():
            model.mbs.SolveDynamic(ss, showHints=False,
                                   showCausingItems=False)
    except exu.SolverError as err:
        reached = model.mbs.systemData.GetTime()
        raise exu.SolverError(
            f"time integration failed at t = {reached:.4g} s of {end_time:.4g}"
            f" s ({err}): Newton did not converge with step {step:.3g} s "
            f"and relative tolerance {tolerance:g}; a smaller step (more "
            f"steps a period) or a smaller tip force may help") from None
    finally:
        model.integrating = False
        for hook in added:
            hooks.remove(hook)
    return n

