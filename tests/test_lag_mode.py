"""The fundamental lag mode is picked by what it is, the continuation of
the in-vacuo lag1 (analysis/modal.py, ``fundamental_lag_mode``), in every
analysis that picks one: release, backbone, Lin2's match, the report's
Table 1 / Fig. 16 runs.

The case: a blade unlike the default, made from the shipped tables (7 m,
5 blades, 30 rad/s, chord 0.5 m, -12 deg twist, twice the mass, stiffness
scaled to keep the default's frequencies per rev, a quarter of its
torsional stiffness). Clamped (Lin) at 12 deg it trims to a negative
thrust, and the airloads couple so much flap into the lag mode (0.63/rev)
that flap is its largest share: the largest-share pick took lag2
(3.36/rev) for the lag mode.
"""
import math
from pathlib import Path

import numpy as np
import pytest

import rotorlag
from rotorlag.analysis.backbone import backbone
from rotorlag.analysis.lin2 import lag_mode
from rotorlag.analysis.modal import (aeroelastic_modes, fundamental_lag_mode,
                                     modal_analysis, modes_of)
from rotorlag.analysis.release import release_test
from rotorlag.analysis.trim import hover_trim
from rotorlag.inputs.blade_file import load_blade
from rotorlag.model.blade_model import BladeModel
from rotorlag.physics.aero import AeroSettings
from rotorlag.report.runs import sweep_and_modes

DATA = Path(rotorlag.__file__).parent / "data"
THETA = math.radians(12.0)


def scaled_blade(folder, radius=7.0, chord=0.5, twist_deg=-12.0, omega=30.0,
                 blades=5, mass=2.0, torsion=0.25):
    """The shipped blade stretched outboard of its 0.30 m root to
    ``radius``, mass per length times ``mass``, the stiffnesses scaled to
    keep the frequencies per rev (EI / (m L^4) as Omega^2) and GJ times
    ``torsion`` more, linear twist ``twist_deg`` at the tip from zero at
    the shaft, constant ``chord``; root, pitch bearing and pivot stay at
    0.30 / 0.30 / 0.40 m (the shipped attachment model fits)."""
    folder = Path(folder)
    s = (radius - 0.30) / (4.91 - 0.30)

    def moved(r):
        return 0.30 + (r - 0.30) * s
    stiffness = mass * s**4 * (omega / 44.4)**2
    rows = []
    for line in (DATA / "bo105_structure.csv").read_text().splitlines():
        if line.startswith("#") or line.startswith("r,"):
            rows.append(line)
            continue
        v = [float(x) for x in line.split(",")]
        r = v[0]
        v[0] = moved(r)
        v[1:4] = [x * mass for x in v[1:4]]
        v[4:8] = [x * stiffness for x in v[4:8]]
        v[6] *= torsion
        v[11] = twist_deg * max(r, 1.0) / 4.91
        rows.append(",".join(f"{x:.10g}" for x in v))
    (folder / "s.csv").write_text("\n".join(rows) + "\n")
    aero = ["r,chord,twist,airfoil"] + [
        f"{moved(r):.10g},{chord},{twist_deg * r / 4.91:.10g},NACA23012"
        for r in np.linspace(1.0, 4.91, 12)]
    (folder / "a.csv").write_text("\n".join(aero) + "\n")
    (folder / "b.toml").write_text(f"""name = "scaled"
radius_m = {moved(4.91):.10g}
rotor_speed_rad_s = {omega}
number_of_blades = {blades}
root_m = 0.30
pitch_bearing_m = 0.30
pivot_m = 0.40
precone_deg = 2.5
structure = "s.csv"
aero = "a.csv"
mesh_stations_m = [{moved(0.40):.10g}, {moved(0.75):.10g}, {moved(1.00):.10g}]
[tip]
start_m = {moved(4.70):.10g}
[[point_mass]]
r_m = {moved(3.40):.10g}
mass_kg = {0.6 * mass * s:.10g}
[[point_mass]]
r_m = {moved(4.82):.10g}
mass_kg = {1.2 * mass * s:.10g}
[damping]
ratio = 0.005
reference_hz = 7.0
""")
    return load_blade(folder / "b.toml")


@pytest.fixture(scope="module")
def blade(tmp_path_factory):
    return scaled_blade(tmp_path_factory.mktemp("scaled"))


@pytest.fixture(scope="module")
def trimmed(blade):
    model = BladeModel(blade, None, THETA, 9, aero=AeroSettings())
    trim = hover_trim(blade, THETA, model=model)
    return model, trim


def test_lag_mode_is_the_continuation_of_the_in_vacuo_lag_mode(blade,
                                                               trimmed):
    """Against the Campbell diagram's own naming of the aeroelastic modes
    (an independent path: in-vacuo equilibrium, then a trim at each of 5
    air densities): the same mode, to round-off."""
    model, trim = trimmed
    assert trim.thrust_n < 0                 # the case of the defect
    res, i = fundamental_lag_mode(model)
    per_rev = res.frequency_per_rev[i]
    vacuo = modal_analysis(blade, collective=THETA)
    assert vacuo.labels[0] == "lag1"
    # 0.6463/rev with air, 0.6421/rev in vacuo (REGRESSION PIN, measured
    # at 1e3359d; 1e-4: an eigenvalue about a converged trim); lag2, the
    # largest share's pick, is above 3/rev
    assert per_rev == pytest.approx(0.64632, rel=1e-4)
    assert abs(per_rev / vacuo.frequency_per_rev[0] - 1) < 0.01
    campbell = aeroelastic_modes(blade, blade.rotor_speed, THETA, 9, None,
                                 AeroSettings())
    j = campbell.index("lag1")
    assert res.frequency_hz[i] == pytest.approx(campbell.frequency_hz[j],
                                                rel=1e-6)
    assert res.damping_ratio[i] == pytest.approx(campbell.damping_ratio[j],
                                                 rel=1e-5)
    # why the largest share cannot pick it: flap dominates it with air,
    # and the first mode of larger lag share is lag2, above 3/rev
    assert res.shares[0, i] > res.shares[1, i]
    largest = modes_of(model)
    assert largest.frequency_per_rev[largest.index("lag1")] > 3.0


def test_every_analysis_takes_the_same_lag_mode(blade, trimmed):
    """Lin2's match (lag_mode), the backbone's tangent and the report's
    Table 1 / Fig. 16 runs pick the continued lag mode, below 1/rev."""
    from rotorlag.inputs.configurations import load_configurations
    configs = load_configurations()
    model, _ = trimmed
    res, i = fundamental_lag_mode(model)
    lin = lag_mode(blade, configs["Lin"], THETA)
    assert lin["frequency_hz"] == pytest.approx(res.frequency_hz[i],
                                                rel=2e-2)
    assert lin["frequency_hz"] * 2 * math.pi / blade.rotor_speed < 1.0
    tangent = backbone(blade, configs["Lin"], THETA, [0.01]).tangent
    assert tangent["frequency_hz"] == lin["frequency_hz"]
    row, = sweep_and_modes(blade, configs, collectives=(12.0,))
    # the report's free joint is lag_mode's ModNoFrict; its locked joint,
    # at the free trim's sweep angle, is ModLocked's lag mode after its
    # own trim (another model and trim: measured 7e-11 apart, held to
    # 1e-6)
    angle = math.radians(row["sweep_angle_deg"])
    for kind, config, lock in (("free", "ModNoFrict", 0.0),
                               ("locked", "ModLocked", angle)):
        mode = lag_mode(blade, configs[config], THETA, lock_angle=lock)
        assert row[kind]["frequency_per_rev"] == pytest.approx(
            mode["frequency_hz"] * 2 * math.pi / blade.rotor_speed,
            rel=1e-6)
        assert row[kind]["damping_ratio"] == pytest.approx(
            mode["damping_ratio"], rel=1e-5)
    # the locked joint is the clamped blade's lag mode to 0.2 %
    assert row["locked"]["frequency_per_rev"] == pytest.approx(
        lin["frequency_hz"] * 2 * math.pi / blade.rotor_speed, rel=2e-3)


@pytest.fixture(scope="module")
def lin_release(blade):
    from rotorlag.inputs.configurations import load_configurations
    return release_test(blade, load_configurations()["Lin"], THETA, 500.0)


def test_release_identifies_the_picked_lag_mode(lin_release):
    """The release test of Lin runs over three periods of the lag mode
    (before, the record was cut to lag2's period and the identification
    found no oscillation) and identifies the linearized frequency (the
    time domain, an independent number) within 1 %."""
    result = lin_release
    linear = result.linearized["frequency_hz"]
    assert linear * 2 * math.pi / result.trim["rotor_speed_rad_s"] < 1.0
    assert result.identified["fit"]["frequency_hz"] == pytest.approx(
        linear, rel=1e-2)


def test_release_cautions_on_this_blade_and_none_on_the_default(
        lin_release):
    """The soft, flap-coupled lag mode of this blade: the airloads take
    more energy than the tip force put in (measured 52 J against 18 J at
    12 deg / 500 N), and the release says so; the default blade's Lin at
    8 deg / 150 N gives no caution."""
    from rotorlag.inputs.blade import default_blade
    from rotorlag.inputs.configurations import load_configurations
    config = load_configurations()["Lin"]
    result = lin_release
    cautions = result.cautions()
    assert any(c.startswith("the airloads took") for c in cautions)
    assert result.to_dict()["cautions"] == cautions
    default = release_test(default_blade(), config, math.radians(8.0), 150.0)
    assert default.cautions() == []
