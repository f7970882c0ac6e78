"""Section offsets. Shear centre: the beams lie on it, masses, airloads
and attachment points are offset from it (rotorlag/physics/discretize.py).
Tension centre: the axial stiffness is a spring between the tension-centre
points of the nodal bodies (rotorlag/model/blade_model.py). Checked by
invariance, against pyBModes where it is trustworthy (a deck written about
the shear centre: docs/validation-pybmodes.md, "Section offsets"), and in
the time domain.
"""
import dataclasses
import importlib.util
import math
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pytest

from rotorlag.analysis.modal import modal_analysis
from rotorlag.analysis.release import release_test
from rotorlag.inputs.blade import default_blade, uniform_blade
from rotorlag.inputs.bmodes import export_bmodes
from rotorlag.inputs.configurations import load_configurations

MODES = ["flap1", "lag1", "flap2", "torsion1"]


def blade(cg, sc, tc=None, edge=1e5):
    """A uniform 5 m cantilever (flap 1e4, edge 1e5, GJ 2e3 N m^2, EA 1e9
    N) with chordwise offsets [m] on every station."""
    b = uniform_blade(length=5.0, mass=10.0, flap_stiffness=1e4,
                      edge_stiffness=edge, torsion_stiffness=2e3,
                      flap_inertia=1e-3, edge_inertia=2e-2)
    t = b.structure
    ones = np.ones_like(t.r)
    return b.replace(structure=dataclasses.replace(
        t, cg_offset=cg * ones, sc_offset=sc * ones,
        tc_offset=(sc if tc is None else tc) * ones))


def frequencies(b, omega=0.0, n=40, modes=MODES):
    res = modal_analysis(b, omega, 0.0, n)
    return np.array([res.frequency_hz[res.labels.index(m)] for m in modes])


def test_the_reference_axis_is_a_choice():
    """At rest the same untwisted blade described about another reference
    axis (every offset shifted by the same 3 cm) has the same frequencies,
    to round-off (measured: identical). With twist the two descriptions are
    different blades (an elastic axis at a constant chordwise offset in
    twisted sections is a helix about the reference axis; measured 7e-5
    apart with -8 deg), and at speed too (the blade sits 3 cm further
    from the radial line: 0.2 % at 10 rad/s)."""
    about_reference = frequencies(blade(0.05, 0.03))
    about_shear_centre = frequencies(blade(0.02, 0.0))
    assert about_reference == pytest.approx(about_shear_centre, rel=1e-9)


def _pybmodes(b, omega, modes=MODES):
    spec = importlib.util.spec_from_file_location(
        "rotorlag_tools_compare_pybmodes",
        Path(__file__).resolve().parents[1] / "tools" / "compare_pybmodes.py")
    cmp = sys.modules.get(spec.name)
    if cmp is None:
        cmp = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = cmp
        spec.loader.exec_module(cmp)
    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        paths = export_bmodes(b, d, rotor_speed=omega, n_elements=40)
        pb = cmp.solve_pybmodes(paths["bmi"])
    return np.array([pb.get(m) for m in modes])


@pytest.mark.parametrize("cg, sc", [(0.05, 0.03), (0.0, 0.05), (0.08, 0.08)])
@pytest.mark.validation(
    reference='pyBModes (deck about the shear centre)',
    quantity='flap1, lag1, flap2, torsion1 with cg/sc/tc offsets, at rest',
    tolerance='0.2 %',
    achieved='0.06 %')
def test_against_pybmodes_about_the_shear_centre(cg, sc):
    """rotorlag with the shear centre sc ahead of the reference axis
    against pyBModes on the same section written about its shear centre
    (cg - sc, no sc/tc offsets: the one form pyBModes reads right), at
    rest, 40 elements: measured within 0.06 % in flap1, lag1, flap2,
    torsion1; held to 0.2 %."""
    ours = frequencies(blade(cg, sc))
    peer = _pybmodes(blade(cg - sc, 0.0), 0.0)
    assert ours == pytest.approx(peer, rel=2e-3)


def test_coupling_shows_in_the_mode_shapes():
    """A mass centre 5 cm behind the shear centre couples flap bending and
    torsion: the first torsion mode carries flap motion (torsion share of
    its kinetic energy 0.64, against 1.0 with the mass centre on it)."""
    coupled = modal_analysis(blade(0.0, 0.05), 0.0, 0.0, 40)
    aligned = modal_analysis(blade(0.05, 0.05), 0.0, 0.0, 40)
    share = {name: res.shares[2, res.labels.index("torsion1")]
             for name, res in (("coupled", coupled), ("aligned", aligned))}
    assert share["aligned"] > 0.99
    # REGRESSION PIN (measured at 1e3359d: 0.64026; 1e-4, an eigenvector
    # of a 40-element model)
    assert share["coupled"] == pytest.approx(0.64026, rel=1e-4)


def test_time_domain_with_an_offset_shear_centre():
    """The default blade with its shear centre 2 cm ahead of the pitch axis:
    the release test runs and its energy balance closes (measured residual
    0.23 % of the initial energy); the offset moves torsion1 from 3.50 to
    3.62/rev and lowers the thrust at 10 deg (the lift acts behind the
    elastic axis and twists the blade nose down)."""
    base = default_blade()
    t = base.structure
    offset = base.replace(structure=dataclasses.replace(
        t, sc_offset=np.full_like(t.r, 0.02), tc_offset=np.full_like(t.r,
                                                                      0.02)))
    config = load_configurations()["Lin"]
    theta = math.radians(10.0)
    plain = release_test(base, config, theta, 150.0, steps_per_period=100)
    moved = release_test(offset, config, theta, 150.0, steps_per_period=100)
    d = moved.to_dict()
    assert abs(d["energy_balance"]["residual_share"]) < 0.01
    assert d["fit"]["frequency_hz"] == pytest.approx(
        d["linearized"]["frequency_hz"], rel=0.01)
    # REGRESSION PIN (measured at 1e3359d: 0.82851 of the 6433 N; 1e-4,
    # converged trims)
    assert moved.trim["thrust_n"] / plain.trim["thrust_n"] == \
        pytest.approx(0.82851, rel=1e-4)
    modes = modal_analysis(offset, offset.rotor_speed, theta, 9)
    assert modes.frequency_per_rev[modes.labels.index("torsion1")] == \
        pytest.approx(3.62, abs=0.02)


@pytest.mark.parametrize("omega", [0.0, 10.0, 20.0])
@pytest.mark.parametrize("sc, tc", [(0.0, 0.005), (0.03, 0.035)])
@pytest.mark.validation(
    reference='pyBModes (deck about the shear centre)',
    quantity='lag1, lag2 with a tension-centre offset, 0-20 rad/s',
    tolerance='0.2 % / 0.5 %',
    achieved='0.06 % / 0.23 %')
def test_tension_centre_against_pybmodes(omega, sc, tc):
    """A tension centre 5 mm ahead of the shear centre: EA e^2 = 2.5e4 of
    the edgewise 1e5 N m^2 (about the shear centre, as BModes reads it)
    goes with the axial motion, lag1 falls from 2.24 to 1.94 Hz at rest.
    Against pyBModes (deck about the shear centre), at rest and 10, 20
    rad/s, 40 elements: measured lag1 within 0.06 %, lag2 0.23 %; held to
    0.2 % and 0.5 %."""
    modes = ["lag1", "lag2"]
    ours = frequencies(blade(0.0, sc, tc), omega, modes=modes)
    peer = _pybmodes(blade(-sc, 0.0, tc - sc), omega, modes)
    assert ours[0] == pytest.approx(peer[0], rel=2e-3)
    assert ours[1] == pytest.approx(peer[1], rel=5e-3)
    plain = frequencies(blade(0.0, 0.0, 0.0), omega, modes=modes)
    assert ours[0] < 0.95 * plain[0]


def test_edgewise_stiffness_below_the_tension_share_is_refused():
    """The edgewise stiffness about the shear centre contains EA e^2; a
    table whose edge_stff does not (1e5 against 1e9 * 0.02^2 = 4e5) is
    refused, naming the column and both values."""
    from rotorlag.errors import BladeDataError
    from rotorlag.model.blade_model import BladeModel
    with pytest.raises(BladeDataError) as err:
        BladeModel(blade(0.0, 0.0, 0.02), 0.0)
    for word in ("'edge_stff'", "100000", "400000"):
        assert word in str(err.value)


def test_time_domain_with_an_offset_tension_centre():
    """The default blade with its tension centre 5 mm ahead of the shear
    centre: the release runs, its energy balance closes (the tension
    springs' energy counted; measured residual 0.29 %), and its lag
    frequency follows the linearization (measured 0.616/rev against
    0.666/rev without the offset)."""
    base = default_blade()
    t = base.structure
    moved = base.replace(structure=dataclasses.replace(
        t, tc_offset=np.full_like(t.r, 0.005)))
    d = release_test(moved, load_configurations()["Lin"], math.radians(10.0),
                     150.0, steps_per_period=100).to_dict()
    assert abs(d["energy_balance"]["residual_share"]) < 0.01
    assert d["fit"]["frequency_hz"] == pytest.approx(
        d["linearized"]["frequency_hz"], rel=0.01)
    assert d["frequency_per_rev"] == pytest.approx(0.6166, abs=0.005)


@pytest.mark.validation(
    reference='EI - EA d^2 (axial motion condensed)',
    quantity='lag1 of a uniform cantilever',
    tolerance='0.1 %',
    achieved='0.04 %')
def test_tension_centre_closed_form():
    """Closed form: with the axial motion free, a tension centre d off the
    bending axis leaves the edgewise stiffness EI - EA d^2 (the axial
    stiffness statically condensed; axial inertia does not enter the first
    lag mode), so the uniform cantilever's lag1 is (1.8751^2 / 2 pi)
    sqrt((EI - EA d^2) / (m L^4)) = 1.9385 Hz for EI 1e5, EA 1e9, d 5 mm,
    10 kg/m, 5 m (2.2384 Hz without). 40 elements: measured -0.04 %."""
    beta = 1.875104068711961
    for d, ei in ((0.0, 1e5), (0.005, 1e5 - 1e9 * 0.005**2)):
        exact = beta**2 / (2 * math.pi) * math.sqrt(ei / (10.0 * 5.0**4))
        assert frequencies(blade(0.0, 0.0, d), modes=["lag1"])[0] == \
            pytest.approx(exact, rel=1e-3)
