"""The pitch link: the control system's torsional stiffness at the pitch
bearing (``pitch_link_stiffness_nm_per_rad``), in series with the blade's
torsion (docs/aerodynamics.md, "Torsion and the pitch link")."""
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from rotorlag.analysis.lin2 import lag_mode
from rotorlag.analysis.modal import modal_analysis
from rotorlag.analysis.release import release_test
from rotorlag.analysis.trim import hover_trim
from rotorlag.errors import BladeDataError
from rotorlag.inputs.blade import default_blade, read_blade, uniform_blade
from rotorlag.inputs.configurations import load_configurations
from rotorlag.physics.aero import AeroSettings

GJ, POLAR, LENGTH = 1.0e4, 0.1, 5.0


def shaft(stiffness):
    return uniform_blade(length=LENGTH, mass=10.0, flap_stiffness=1e5,
                         edge_stiffness=2e5, torsion_stiffness=GJ,
                         flap_inertia=POLAR / 2, edge_inertia=POLAR / 2
                         ).replace(pitch_link_stiffness=stiffness)


@pytest.mark.parametrize("stiffness", [1.0e3, 3114.0, 3.0e4])
@pytest.mark.validation(
    reference='uniform shaft on a torsional spring, closed form',
    quantity='torsion1 of a uniform blade with a pitch link, at rest',
    tolerance='0.1 %',
    achieved='2e-5 (k = 3114 N m/rad)')
def test_torsion_frequency_on_a_pitch_link(stiffness):
    """A uniform shaft (GJ, polar inertia I per length, length L) on a
    root spring k with a free tip: ``GJ b tan(b L) = k``, ``omega = b
    sqrt(GJ / I)``. 20 elements; measured 2e-5 at k = 3114 N m/rad
    (10.065 Hz against 15.811 Hz rigid); held to 0.1 % (the lumped
    inertia's discretization error at 20 elements)."""
    beta = brentq(lambda b: GJ * b * math.tan(b * LENGTH) - stiffness,
                  1e-9, (math.pi / 2 - 1e-9) / LENGTH)
    exact = beta * math.sqrt(GJ / POLAR) / (2 * math.pi)
    modes = modal_analysis(shaft(stiffness), 0.0, n_elements=20)
    torsion = modes.frequency_hz[modes.labels.index("torsion1")]
    assert torsion == pytest.approx(exact, rel=1e-3)
    rigid = modal_analysis(shaft(None), 0.0, n_elements=20)
    assert torsion < rigid.frequency_hz[rigid.labels.index("torsion1")]
    # bending is untouched
    for name in ("flap1", "lag1"):
        assert modes.frequency_hz[modes.labels.index(name)] == pytest.approx(
            rigid.frequency_hz[rigid.labels.index(name)], rel=1e-9)


def test_a_stiff_pitch_link_is_the_rigid_blade():
    """1e8 N m/rad (1e4 x the control system's) reproduces the blade rigid
    in pitch: hover thrust and Lin's lag mode about the trim with airloads
    at 14 deg within 1e-4."""
    blade = default_blade()
    theta = math.radians(14.0)
    config = load_configurations()["Lin"]
    rigid = (hover_trim(blade, theta, aero=AeroSettings()).thrust_n,
             lag_mode(blade, config, theta))
    stiff_blade = blade.replace(pitch_link_stiffness=1e8)
    stiff = (hover_trim(stiff_blade, theta, aero=AeroSettings()).thrust_n,
             lag_mode(stiff_blade, config, theta))
    assert stiff[0] == pytest.approx(rigid[0], rel=1e-4)
    for key in ("frequency_hz", "damping_ratio"):
        assert stiff[1][key] == pytest.approx(rigid[1][key], rel=1e-3)


def test_the_pitch_link_carries_the_root_torsion_moment():
    """In hover trim the housing turns by the root's torsion moment over
    k (static equilibrium of the housing, to the Newton tolerance), and
    the tip twist, measured from the commanded pitch, contains that
    rigid rotation."""
    k = 11145.0
    blade = default_blade().replace(pitch_link_stiffness=k)
    trim = hover_trim(blade, math.radians(14.0), aero=AeroSettings())
    model = trim.model
    angle = model.pitch_link_angle()
    torsion = trim.root_moment_nm[0]      # about the blade axis
    assert abs(angle) > 1e-3              # about 0.2 deg nose down
    assert abs(k * angle) == pytest.approx(abs(torsion), rel=1e-5)
    root_twist = model.node_coordinates()[0, 3]
    assert root_twist == pytest.approx(angle, rel=1e-3)
    assert np.sign(trim.tip_twist_deg) == np.sign(angle)


def test_release_energy_balance_with_a_pitch_link():
    """The pitch link's energy is in the strain energy: Lin's release at
    14 deg / 150 N closes its balance as the rigid blade does (measured
    6e-4 of the initial energy; held to 1 %) and identifies the
    linearized lag mode (test_energy checks the recorded energies against
    the direct ones with a pitch link)."""
    blade = default_blade().replace(pitch_link_stiffness=11145.0)
    res = release_test(blade, load_configurations()["Lin"],
                       math.radians(14.0), 150.0, steps_per_period=100)
    d = res.to_dict()
    assert abs(d["energy_balance"]["residual_share"]) < 0.01
    assert d["fit"]["frequency_hz"] == pytest.approx(
        d["linearized"]["frequency_hz"], rel=0.01)


@pytest.mark.parametrize("value", ["0.0", "-5.0", "1e12", "nan", '"stiff"'])
def test_bad_pitch_link_is_named(tmp_path, value):
    src = default_blade().source
    text = open(src).read().replace(
        "pitch_bearing_m = 0.30", f"pitch_bearing_m = 0.30\n"
        f"pitch_link_stiffness_nm_per_rad = {value}", 1)
    path = tmp_path / "blade.toml"
    path.write_text(text)
    for name in ("bo105_structure.csv", "bo105_aero.csv"):
        shutil.copy(Path(src).parent / name, tmp_path / name)
    with pytest.raises(BladeDataError,
                       match="pitch_link_stiffness_nm_per_rad"):
        read_blade(path)


def test_bmodes_export_says_the_pitch_link_is_left_out(tmp_path):
    from rotorlag.inputs.bmodes import BModesExportWarning, export_bmodes
    blade = default_blade().replace(pitch_link_stiffness=11145.0)
    with pytest.warns(BModesExportWarning, match="pitch link"):
        export_bmodes(blade, tmp_path)


def test_pitch_link_lag_coupling_in_time_and_frequency_domain():
    """With the published GJ and the control system's stiffness as a pitch
    link (tools/pitch_link_variant.py), Lin's lag mode at 8 deg is unstable
    (linearized zeta -0.0025: the flexure's torsion moment turns the blade
    in pitch, docs/aerodynamics.md): the release test's growing oscillation
    has the linearized damping (measured -0.00246 against -0.00249; held
    to 5 %) and frequency (1e-4; held to 0.5 %)."""
    import sys
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
    from pitch_link_variant import variant
    blade = variant(default_blade())
    d = release_test(blade, load_configurations()["Lin"], math.radians(8.0),
                     150.0).to_dict()
    # REGRESSION PIN of the linearization (measured at 1e3359d:
    # -0.0024921; 1e-3, an eigenvalue about a converged trim), the time
    # domain against it the validation
    assert d["linearized"]["damping_ratio"] == pytest.approx(-0.0024921,
                                                             rel=1e-3)
    assert d["fit"]["damping_ratio"] == pytest.approx(
        d["linearized"]["damping_ratio"], rel=0.05)
    assert d["fit"]["frequency_hz"] == pytest.approx(
        d["linearized"]["frequency_hz"], rel=5e-3)
