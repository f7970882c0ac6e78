"""The release test: validation of the time-domain identification against
the linearization for Lin (paper Fig. 13), and every configuration runs."""
import math

import numpy as np
import pytest

from rotorlag.blade import default_blade
from rotorlag.configurations import NAMES, load_configurations
from rotorlag.release import release_test


@pytest.fixture(scope="module")
def blade():
    return default_blade()


@pytest.mark.parametrize("deg", [8, 14, 20])
def test_lin_release_matches_linearization(blade, deg):
    # Lin is linearizable: the free decay after release is the lag mode.
    # The damped-sine fit of three periods must give the lag eigenvalue of
    # the linearization about the same trim to 1 % in frequency and 10 % in
    # damping (the bounds; measured 0.05 % and 2-5 %: the other
    # modes in the signal and the generalized-alpha dissipation at
    # spectral radius 0.9 with 200 steps a period)
    r = release_test(blade, load_configurations()["Lin"], math.radians(deg),
                     150.0)
    lin = r.linearized
    assert r.identified["fit"]["frequency_hz"] == pytest.approx(
        lin["frequency_hz"], rel=0.01)
    assert r.identified["fit"]["damping_ratio"] == pytest.approx(
        lin["damping_ratio"], rel=0.1)
    # the paper's FFT estimator with zero padding and interpolation: 1 %
    assert r.identified["frequency_hz"] == pytest.approx(
        lin["frequency_hz"], rel=0.01)
    assert r.friction_work_ratio == 0.0
    assert r.potential_energy > 0
    # mode shape against trajectory (Figs. 14-15): the tip moves along the
    # linear lag mode's flap-lag ratio (measured within 1-5 %; 10 %)
    assert r.trajectory_slope() == pytest.approx(lin["tip_flap_per_lag"],
                                                 rel=0.1)


@pytest.mark.parametrize("name", NAMES)
def test_every_configuration_runs(blade, name, tmp_path):
    config = load_configurations()[name]
    r = release_test(blade, config, math.radians(12), 150.0, periods=1.5)
    d = r.to_dict()
    assert np.all(np.isfinite(r.tip))
    assert 0.3 < d["frequency_per_rev"] < 0.8          # a lag oscillation
    assert 0 < d["fit"]["damping_ratio"] < 0.2
    if config.friction and config.has_joint:
        assert 0 < d["friction_work_ratio"] < 1
    else:
        assert d["friction_work_ratio"] == 0
    r.save(tmp_path)
    assert (tmp_path / "release.json").exists()


def test_record_continued_until_decay(blade):
    # decay_periods continues the record after the identification window:
    # the identified values are those of the window alone (the same steps),
    # the friction work ratio until decay is at least the window's, and the
    # energy balance closes over the long record too
    config = load_configurations()["Mod"]
    args = (blade, config, math.radians(10), 150.0)
    short = release_test(*args, periods=2.0, steps_per_period=100)
    long = release_test(*args, periods=2.0, steps_per_period=100,
                        decay_periods=6.0)
    assert long.time[-1] > 2.5 * short.time[-1]
    assert long.identified["fit"]["frequency_hz"] == pytest.approx(
        short.identified["fit"]["frequency_hz"], rel=1e-9)
    assert long.friction_work_ratio == pytest.approx(
        short.friction_work_ratio, rel=1e-9)
    assert long.friction_work_ratio_decay >= long.friction_work_ratio > 0
    # the work of each slider adds up to the friction work of the window
    d = long.to_dict()
    assert sum(d["slider_work_j"]) == pytest.approx(
        long.friction_work_ratio * long.potential_energy, rel=1e-9)
    assert len(d["slider_work_j"]) == 2
    assert all(a <= b + 1e-12 for a, b in zip(d["slider_work_j"],
                                             d["slider_work_decay_j"]))
    assert abs(long.energy_balance["residual_share"]) < 0.01
    with pytest.raises(ValueError, match="decay_periods"):
        release_test(*args, periods=3.0, decay_periods=2.0)


def test_bad_release_inputs_are_refused(blade):
    config = load_configurations()["Lin"]
    with pytest.raises(ValueError, match="collective = 80 deg"):
        release_test(blade, config, math.radians(80), 150.0)
    with pytest.raises(ValueError, match="nonzero tip force"):
        release_test(blade, config, math.radians(8), 0.0)
    # 10 kN bends the tip by 1.5 m: beyond the small motion about the trim
    with pytest.raises(ValueError, match="deflects the tip by"):
        release_test(blade, load_configurations()["Mod"], math.radians(14),
                     1e4)
