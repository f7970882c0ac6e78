"""The compiled (numba) kernels equal the numpy kernels to round-off: the
rotating-frame loads, the airloads (tabulated and linear polars, tip loss,
the joint model's 14 nodes)."""
import math

import numpy as np
import pytest

from rotorlag.physics.aero import AeroSettings
from rotorlag.inputs.airfoil import LinearPolar
from rotorlag.inputs.blade import default_blade
from rotorlag.inputs.configurations import load_configurations
from rotorlag.model.build import build_model
from userfunctions import compiled



def test_the_kernels_are_compiled_unless_switched_off():
    # numba is a dependency: no silent fallback on a broken install (with
    # ROTORLAG_COMPILED=0 the tests below check the uncompiled loops)
    import os
    assert compiled.AVAILABLE == (os.environ.get("ROTORLAG_COMPILED", "1")
                                  != "0")


def perturbed_state(model, seed):
    """The static state plus 0.03 m / rad of noise, random velocities."""
    rng = np.random.default_rng(seed)
    n = 6 * len(model.nodes)
    q = np.array(model.mbs.systemData.GetODE2Coordinates())[:n] \
        + 0.03 * rng.standard_normal(n)
    return q, rng.standard_normal(n)


@pytest.mark.parametrize("name,aero", [
    ("Lin", AeroSettings()),
    ("Mod", AeroSettings(tip_loss=True)),
    ("Lin", AeroSettings(polars={"NACA23012": LinearPolar(cd2=0.5)})),
])
def test_compiled_loads_equal_numpy(name, aero):
    blade = default_blade()
    model = build_model(blade, load_configurations()[name], None, math.radians(12),
                                              aero=aero)
    model.set_inflow(0.06)             # inflow and tip loss in the kernel
    for seed in range(3):
        q, q_t = perturbed_state(model, seed)
        for loads in (model.rotating_loads, model.airloads):
            reference = loads.forces(q, q_t)
            scale = np.max(np.abs(reference))
            assert np.allclose(loads.single(q, q_t), reference, rtol=0,
                               atol=1e-12 * scale)
    if aero.polars:
        assert model.airloads.polar_arrays[0][0] == 0      # linear kind


def test_exudyn_calls_the_compiled_kernels():
    # the user functions Exudyn calls go through single(): compiled for
    # the shipped blade (tabulated polar)
    model = build_model(default_blade(), load_configurations()["Lin"], None, 0.1,
                                               aero=AeroSettings())
    assert model.airloads.polar_arrays is not None
    model.solve_static()
    q, q_t = model.airloads.last[:2]
    assert np.array_equal(model.airloads.last[2],
                          model.airloads.single(q, q_t))
