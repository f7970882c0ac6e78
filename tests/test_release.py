"""The release test: validation of the time-domain identification against
the linearization for Lin (paper Fig. 13), the energy of the deflected
state, the relaxed trim, the window of the motion's own periods, the record
until decay, and relations between the configurations that a wrong model
breaks."""
import contextlib
import csv
import math

import numpy as np
import pytest

from rotorlag.inputs.configurations import NAMES
from rotorlag.analysis.lin2 import lag_mode
from rotorlag.analysis.lin2 import resolved
from rotorlag.analysis.release import release_test, trim_reference
from rotorlag.analysis.trim import hover_trim
from userfunctions.batched import BatchedLoads


@pytest.fixture(scope="module")
def lin(blade, configs):
    return {deg: release_test(blade, configs["Lin"], math.radians(deg), 150.0)
            for deg in (8, 14, 20)}


@pytest.mark.parametrize("deg", [8, 14, 20])
def test_lin_release_matches_linearization(lin, deg):
    # Lin is linearizable: the free decay after release is the lag mode.
    # The damped-sine fit of three periods must give the lag eigenvalue of
    # the linearization about the same trim to 1 % in frequency and 10 % in
    # damping, or 1.5e-4 where the damping is smaller than that resolves
    # (8 deg, near zero thrust: zeta 0.00085, fit 0.00094; over three
    # periods 1e-4 of damping is 0.2 % of amplitude, below the other modes'
    # ripple in the tip signal). Measured: frequency within 0.05 %, damping
    # within 1 % at 14 and 20 deg.
    r = lin[deg]
    ref = r.linearized
    assert r.identified["fit"]["frequency_hz"] == pytest.approx(
        ref["frequency_hz"], rel=0.01)
    assert r.identified["fit"]["damping_ratio"] == pytest.approx(
        ref["damping_ratio"], rel=0.1, abs=1.5e-4)
    # the paper's FFT estimator with zero padding and interpolation: 1 %
    assert r.identified["frequency_hz"] == pytest.approx(
        ref["frequency_hz"], rel=0.01)
    # mode shape against trajectory (Figs. 14-15): the tip moves along the
    # linear lag mode's flap-lag ratio (measured within 1-5 %; 10 %)
    assert r.trajectory_slope() == pytest.approx(ref["tip_flap_per_lag"],
                                                 rel=0.1)


def test_log_decrement_bias_is_the_documented_one(lin):
    # The paper's logarithmic decrement over three periods, from the
    # release sample (docs/release.md): the release excites the higher
    # modes too, whose ripple at the lag mode's peaks makes the decrement
    # too large by about +0.002-0.003 in damping ratio, so it is biased up
    # where the lag damping is small: +0.0026 at 8 deg (zeta 0.00085,
    # near zero thrust), +23 % at 14 deg (0.0088), -0.4 % at 20 deg
    # (0.038). The linearized damping is validated against the fit (above);
    # the decrement's own values are REGRESSION PINS (measured at 1e3359d:
    # 0.0034265, 0.0108143, 0.0382629 at 8, 14, 20 deg, i.e. +0.00258,
    # +22.9 % and -0.37 % against the linearization), held to 1e-3
    # relative: the record is deterministic (the compiled against the numpy
    # kernels, ROTORLAG_COMPILED=0, move it by 1e-8), and a peak moved by
    # one step of the 200 a period would move the decrement by far more.
    z = {deg: (r.identified["damping_ratio"], r.linearized["damping_ratio"])
         for deg, r in lin.items()}
    for deg, log_dec in ((8, 0.0034265), (14, 0.0108143), (20, 0.0382629)):
        assert z[deg][0] == pytest.approx(log_dec, rel=1e-3), deg
    # the bias is the documented one
    assert z[8][0] - z[8][1] == pytest.approx(0.00258, abs=1e-4)
    assert z[14][0] / z[14][1] - 1 == pytest.approx(0.229, abs=0.01)
    assert z[20][0] / z[20][1] - 1 == pytest.approx(-0.0037, abs=0.002)


def test_lin_energy_of_the_deflected_state_is_clapeyron(lin):
    # Lin is linear about its trim: the work of the tip force along the
    # load path is F d / 2 (measured 0.014 %; 10 trapezoid steps of a
    # linear curve are exact, the rest is geometric nonlinearity); nothing
    # is lost while loading, so the stored energy is the same
    for r in lin.values():
        path_end = r.tip[0]           # the deflection just before release
        clapeyron = 0.5 * r.force * path_end[1]
        assert r.potential_energy == pytest.approx(clapeyron, rel=1e-3)
        assert r.stored_energy == r.potential_energy
        assert r.friction_work is None
        assert r.to_dict()["friction_work_j"] == 0.0


def test_lin_dissipation_is_the_linear_decay_and_splits_by_source(blade,
                                                                  lin):
    # Energy dissipated over the window against the decay of the
    # linearized lag mode from the stored energy, E (1 - exp(-2 zeta w t)):
    # within 6 % at 14 and 20 deg (measured -4.1 and -4.6 %: part of the
    # stored energy sits in the higher modes, the rest of the difference is
    # the modes' exchange). Not at 8 deg: there the lag mode's damping
    # (0.00085, near zero thrust) dissipates less than the higher modes
    # the release excites. The structural damping's share lies between its
    # share of the lag mode's damping (in vacuo over with airloads) and
    # three times that (measured 1.7 and 2.6x: the higher modes carry more
    # strain energy); airloads take the rest.
    # The structural share itself and the energy dissipated over the
    # window are REGRESSION PINS besides (measured at 1e3359d: shares
    # 0.25929 and 0.088898, 0.51284 and 1.43496 J; 1e-3, the integration
    # is deterministic to 1e-8).
    from rotorlag.analysis.modal import modal_analysis
    pins = {14: (0.25929, 0.51284), 20: (0.088898, 1.43496)}
    for deg, tolerance in ((14, 0.06), (20, 0.06)):
        r = lin[deg]
        ref = r.linearized
        d = r.energy_balance["dissipated_j"]
        total = sum(d.values())
        decay = r.stored_energy * (1 - math.exp(
            -2 * ref["damping_ratio"] * 2 * math.pi * ref["frequency_hz"]
            * r.window))
        assert total == pytest.approx(decay, rel=tolerance)
        vacuo = modal_analysis(blade, collective=math.radians(deg))
        structural = vacuo.damping_ratio[vacuo.index("lag1")] \
            / ref["damping_ratio"]
        share = d["structural_damping"] / total
        assert structural < share < 3 * structural
        assert share == pytest.approx(pins[deg][0], rel=1e-3)
        assert total == pytest.approx(pins[deg][1], rel=1e-3)
        assert d["aerodynamic"] > 0 and d["friction"] == 0
        assert r.energy_balance["friction_share_of_dissipation"] == 0


def test_per_cycle_decay_of_lin(lin):
    # the per-cycle decrement of a linear decay: each cycle's damping is
    # the lag mode's (20 deg, zeta 0.0525: measured within 3 %, 10 %), its
    # frequency within 5 % (one cycle's peak spacing, with the other
    # modes' ripple), amplitudes falling by exp(-2 pi zeta) a cycle
    r = lin[20]
    rows = r.per_cycle()
    assert len(rows) >= 2
    ref = r.linearized
    for row in rows:
        assert row["damping_ratio"] == pytest.approx(ref["damping_ratio"],
                                                     rel=0.1)
        assert row["frequency_hz"] == pytest.approx(ref["frequency_hz"],
                                                    rel=0.05)
    a = [row["amplitude_m"] for row in rows]
    assert a[1] / a[0] == pytest.approx(math.exp(
        -2 * math.pi * ref["damping_ratio"]), rel=0.05)


@pytest.mark.parametrize("deg", [8, 14])
def test_window_spans_periods_of_the_motion_itself(blade, configs, deg):
    # The window counts the periods of the configuration's own motion, not
    # of the locked-joint linearization (ModNoFrict is about 25 % slower):
    # f * window in 3.0-3.15 for 3 periods (3.09 nominal: 3 % margin)
    for name in ("ModNoFrict", "Mod"):
        r = release_test(blade, configs[name], math.radians(deg), 150.0,
                         steps_per_period=100)
        f = r.identified["frequency_hz"]
        assert 3.0 <= f * r.window <= 3.15
        assert f * r.to_dict()["simulated_time_s"] >= 2.9
        assert r.period == pytest.approx(1 / f, rel=0.02)
        # the locked joint is stiffer: its periods would be too short
        assert r.linearized["frequency_hz"] > f


@pytest.mark.parametrize("name, frictionless", [
    ("Mod", "ModNoFrict"), ("ModLinStiff", None)])
def test_relaxed_trim_is_the_frictionless_trim(blade, configs, name,
                                               frictionless):
    # relaxed: the trim of the frictional root is that of the same root
    # without friction to round-off, the sliders unstressed at its angle
    config = configs[name]
    other = configs[frictionless] if frictionless else config.sliding()
    theta = math.radians(8)
    relaxed = hover_trim(blade, theta, config)
    free = hover_trim(blade, theta, other)
    assert relaxed.joint_angle_deg == pytest.approx(free.joint_angle_deg,
                                                    abs=1e-9)
    assert relaxed.thrust_n == pytest.approx(free.thrust_n, rel=1e-9)
    assert relaxed.slider_angles_deg == pytest.approx(
        [relaxed.joint_angle_deg] * 2, abs=1e-12)
    torque = relaxed.model.root.torque
    assert np.all(torque.work == 0.0)
    # virgin: the sliders hold the joint short of the frictionless angle
    virgin = hover_trim(blade, theta, config, trim_state="virgin")
    assert abs(virgin.joint_angle_deg) < abs(free.joint_angle_deg)
    assert np.any(virgin.model.root.torque.work > 0)


def test_dissipation_until_decay_stays_within_the_stored_energy(blade,
                                                                configs):
    # From the relaxed trim the energy the tip force stored (its work less
    # the friction work while loading) is all the free motion can
    # dissipate: the end state holds at least the trim's potential. From
    # the virgin trim the release also frees the pre-stress of the trim,
    # so more can be dissipated than was stored (the 1.75 J
    # against 0.50 J at 8 deg).
    theta = math.radians(8)
    r = release_test(blade, configs["Mod"], theta, 150.0,
                     steps_per_period=100, decay_periods=40)
    d = r.energy_balance["dissipated_j"]
    dissipated = sum(d.values())
    residual = abs(r.energy_balance["residual_j"])
    assert 0 < dissipated <= r.stored_energy + residual
    assert r.stored_energy <= r.potential_energy
    # REGRESSION PINS (measured at 1e3359d): the sliders stick for good
    # after 12.57 periods (held to 2 steps of the 100 a period), the
    # friction work is 0.8819 of the stored energy relaxed and 1.0739 of
    # it virgin (the pre-stress freed), 1.1613 J taken while loading
    # virgin (held to 5e-3: rounding moves friction results by 1e-4)
    assert r.decay["stop"] == "stuck"
    assert r.decay["periods"] == pytest.approx(12.573, abs=0.02)
    assert r.friction_ratio(stored=True) == pytest.approx(0.8819, rel=5e-3)
    v = release_test(blade, configs["Mod"], theta, 150.0,
                     steps_per_period=100, decay_periods=40,
                     trim_state="virgin")
    assert v.to_dict()["loading_friction_work_j"] == pytest.approx(
        1.1613, rel=5e-3)
    assert v.friction_ratio(stored=True) == pytest.approx(1.0739, rel=5e-3)
    assert v.friction_ratio(stored=True) > r.friction_ratio(stored=True)


def test_record_continued_until_decay(blade, configs):
    # decay_periods continues the record after the identification window:
    # the identified values are those of the window alone (the same steps),
    # the friction work until decay is at least the window's, the record
    # ends by one of the criteria, and the energy balance closes
    config = configs["Mod"]
    args = (blade, config, math.radians(10), 1000.0)
    short = release_test(*args, periods=2.0, steps_per_period=100)
    long = release_test(*args, periods=2.0, steps_per_period=100,
                        decay_periods=30.0)
    assert long.window == short.window
    assert long.identified["fit"] == short.identified["fit"]
    assert long.friction_work_ratio == short.friction_work_ratio
    assert long.friction_work_ratio_decay >= long.friction_work_ratio > 0
    # REGRESSION PINS (measured at 1e3359d): the amplitude falls below 0.1
    # of the first after 9.166 periods (held to 2 steps of the 100 a
    # period); friction takes 0.3414 of the initial energy over the window,
    # 0.7517 until decay (5e-3: rounding moves friction results by 1e-4)
    decay = long.decay
    assert decay["stop"] == "amplitude"
    assert decay["periods"] == pytest.approx(9.166, abs=0.02)
    assert decay["amplitude_left"] < decay["decay_amplitude"] == 0.1
    assert long.friction_work_ratio == pytest.approx(0.3414, rel=5e-3)
    assert long.friction_work_ratio_decay == pytest.approx(0.7517, rel=5e-3)
    assert long.time[-1] > short.time[-1]
    # the work of each slider adds up to the friction work of the window
    d = long.to_dict()
    assert sum(d["slider_work_j"]) == pytest.approx(
        long.friction_work_ratio * long.potential_energy, rel=1e-9)
    assert all(a <= b + 1e-12 for a, b in zip(d["slider_work_j"],
                                             d["slider_work_decay_j"]))
    assert abs(long.energy_balance["residual_share"]) < 0.01
    # a cap of 3 periods ends the record there
    capped = release_test(*args, periods=2.0, steps_per_period=100,
                          decay_periods=3.0)
    assert capped.decay["stop"] == "cap"
    assert capped.decay["periods"] == pytest.approx(3.0, abs=0.01)
    with pytest.raises(ValueError, match="decay_periods"):
        release_test(*args, periods=3.0, decay_periods=2.0)


def test_linear_configurations_are_amplitude_independent(blade, configs):
    # Lin and Lin2 are linearizable: frequency and damping do not depend on
    # the tip force (paper section 5.2): within 0.1 % and 5 % from 150 to
    # 1000 N (measured 0.01 % and 1-2 %: geometric nonlinearity)
    for name in ("Lin", "Lin2"):
        config = resolved(blade, configs[name])
        small, large = (release_test(blade, config, math.radians(14), f,
                                     steps_per_period=100).identified["fit"]
                        for f in (150.0, 1000.0))
        assert large["frequency_hz"] == pytest.approx(small["frequency_hz"],
                                                      rel=1e-3)
        assert large["damping_ratio"] == pytest.approx(
            small["damping_ratio"], rel=0.05)


def test_locked_reference_is_the_locked_configuration(blade, configs, lin):
    # The linearized reference of a joint configuration (the locked joint
    # at the trim angle, from the release model's state) equals the lag
    # mode of ModLocked after its own full trim at that angle (an
    # independent path: its own model, trim and inflow)
    theta = math.radians(14)
    r = release_test(blade, configs["Mod"], theta, 150.0,
                     steps_per_period=100)
    angle = math.radians(r.trim["joint_angle_deg"])
    ref = lag_mode(blade, configs["ModLocked"], theta, lock_angle=angle)
    assert r.linearized["frequency_hz"] == pytest.approx(
        ref["frequency_hz"], rel=1e-6)
    assert r.linearized["damping_ratio"] == pytest.approx(
        ref["damping_ratio"], rel=1e-4)
    # and Lin's reference is Lin's own lag mode
    assert lin[14].linearized["frequency_hz"] == pytest.approx(
        lag_mode(blade, configs["Lin"], theta)["frequency_hz"], rel=1e-9)


def test_soft_regime_mod_is_modlinstiff(blade, configs):
    # Where the joint stays in the soft regime of the nonlinear spring, Mod
    # is ModLinStiff exactly (the same torque at every visited angle): the
    # same frequency and damping to round-off (paper Fig. 19 a, 12-15 deg).
    # At 150 N the first swing of the default's narrow soft region
    # (0.157 +- 0.25 deg before the blend) reaches the blend (then within
    # 0.6 %, the study's finding 11); 75 N stays inside
    theta = math.radians(14)
    mod = release_test(blade, configs["Mod"], theta, 75.0,
                       steps_per_period=100)
    spring = configs["Mod"].rom.spring
    half = spring.transition - spring.width / 2
    soft = np.degrees([spring.center - half, spring.center + half])
    lo, hi = mod.to_dict()["joint_angle_range_deg"]
    assert soft[0] < lo < hi < soft[1], "14 deg / 75 N must stay soft"
    linstiff = release_test(blade, configs["ModLinStiff"], theta, 75.0,
                            steps_per_period=100)
    for key in ("frequency_hz", "damping_ratio"):
        assert mod.identified["fit"][key] == pytest.approx(
            linstiff.identified["fit"][key], rel=1e-6)


def test_friction_raises_the_small_amplitude_frequency(blade, configs):
    # At the small force friction holds the joint part of the time and
    # stiffens it: ModNoFrict oscillates below Mod (paper Fig. 19 a), and
    # friction damps: Mod above ModNoFrict (Fig. 20 a)
    theta = math.radians(10)
    mod, nofrict = (release_test(blade, configs[n], theta, 150.0,
                                 steps_per_period=100).identified["fit"]
                    for n in ("Mod", "ModNoFrict"))
    assert nofrict["frequency_hz"] < mod["frequency_hz"]
    assert nofrict["damping_ratio"] < mod["damping_ratio"]


@pytest.mark.parametrize("name, collective", [("Lin", 14),
                                              ("ModLinStiff", 10)])
def test_opposite_force_is_the_mirrored_release(blade, configs, name,
                                                collective):
    # A lag (negative) tip force is as legal as a lead one. The linear
    # blade's release is the mirror image (same frequency to 0.1 %, damping
    # and energy to 1 %; measured 0.01 % and 0.25 %: the trim is not
    # symmetric, the blade's geometric nonlinearity is not odd). So is the
    # release of the linear spring with friction about the relaxed trim
    # (sliders unstressed, the Iwan law odd): friction work ratio and fit
    # damping to 1 % (measured 0.1 % and 0.2 %)
    config = configs[name]
    theta = math.radians(collective)
    lead, lag = (release_test(blade, config, theta, f, steps_per_period=100)
                 for f in (150.0, -150.0))
    fits = lead.identified["fit"], lag.identified["fit"]
    assert fits[1]["frequency_hz"] == pytest.approx(fits[0]["frequency_hz"],
                                                    rel=1e-3)
    assert fits[1]["damping_ratio"] == pytest.approx(
        fits[0]["damping_ratio"], rel=0.01)
    assert lag.potential_energy == pytest.approx(lead.potential_energy,
                                                 rel=0.01)
    assert lag.tip[0, 1] < 0 < lead.tip[0, 1]
    ratios = [r.to_dict()["friction_work_ratio"] for r in (lead, lag)]
    assert ratios[1] == pytest.approx(ratios[0], rel=0.01)
    assert (ratios[0] > 0) == config.has_friction


def test_opposite_force_with_the_backlash_spring(blade, configs):
    # Mod at 10 deg: the issue measured, before the relaxed trim, a friction
    # work ratio of 0.86 at -150 N against 0.24 at +150 N and a fit damping
    # of 0.045 against a log decrement of 0.014. The backlash spring's soft
    # region is not centred on the trim angle, so the two directions differ
    # physically, but only a little: measured (100 steps a period, -150 /
    # +150 N) ratio 0.595 / 0.632, fit damping 0.0453 / 0.0459, log
    # decrement 0.0401 / 0.0460: the decay at -150 N is less exponential
    # (friction damping depends on amplitude), so the estimators are held
    # to 15 % there, 2 % at +150 N, against the factor of 3 of the defect.
    theta = math.radians(10.0)
    lead, lag = (release_test(blade, configs["Mod"], theta, f,
                              steps_per_period=100).to_dict()
                 for f in (150.0, -150.0))
    for d, rel in ((lead, 0.02), (lag, 0.15)):
        assert d["fit"]["damping_ratio"] == pytest.approx(d["damping_ratio"],
                                                          rel=rel)
    assert lag["friction_work_ratio"] == pytest.approx(
        lead["friction_work_ratio"], rel=0.1)
    assert lag["fit"]["damping_ratio"] == pytest.approx(
        lead["fit"]["damping_ratio"], rel=0.05)


#: Each configuration's release at 12 deg, 150 N, 1.5 periods of 60 steps:
#: fit frequency [Hz], fit damping ratio, friction work ratio, sticking
#: share. REGRESSION PINS, measured at 1e3359d (python -m pytest
#: tests/test_release.py -k every_configuration with these printed); the
#: compiled against the numpy kernels (ROTORLAG_COMPILED=0, a round-off
#: perturbation) move them by less than 1e-6, so held to 1e-4 in frequency
#: and 1e-3 in damping and friction work. The sticking share is a count of
#: samples: 31 of the 133 joint samples, held to one sample.
EVERY = {"Lin": (4.70239, 0.0040915, 0.0, None),
         "Lin2": (3.73903, 0.0044647, 0.0, None),
         "Mod": (3.62279, 0.072145, 0.49495, 31 / 133),
         "ModNoFrict": (3.11305, 0.0046761, 0.0, None),
         "ModLinStiff": (3.62213, 0.074003, 0.49655, 31 / 133)}


@pytest.mark.parametrize("name", NAMES)
def test_every_configuration_runs_and_saves(blade, configs, name, tmp_path):
    # each configuration releases, identifies and writes its files;
    # signals.csv has one column per signal with the recorded values
    config = resolved(blade, configs[name])
    r = release_test(blade, config, math.radians(12), 150.0, periods=1.5,
                     steps_per_period=60)
    d = r.to_dict()
    assert np.all(np.isfinite(r.tip))
    frequency, damping, friction, sticking = EVERY[name]
    assert d["fit"]["frequency_hz"] == pytest.approx(frequency, rel=1e-4)
    assert d["fit"]["damping_ratio"] == pytest.approx(damping, rel=1e-3)
    assert d["friction_work_ratio"] == pytest.approx(friction, rel=1e-3)
    if sticking is None:
        assert d["sticking_share"] is None
    else:
        assert d["sticking_share"] == pytest.approx(sticking, abs=1 / 133)
    # independent numbers: a linear configuration's release is its lag
    # mode (the time domain against the eigenvalue: measured 0.11 % and
    # 2 % over 1.5 periods, held to 0.5 % and 10 % as the 3-period
    # validation above is to 1 % and 10 %); every balance closes (measured
    # 0.47-0.76 % of the initial energy at 60 steps a period)
    if not config.has_joint:
        assert d["fit"]["frequency_hz"] == pytest.approx(
            d["linearized"]["frequency_hz"], rel=5e-3)
        assert d["fit"]["damping_ratio"] == pytest.approx(
            d["linearized"]["damping_ratio"], rel=0.1)
    assert abs(d["energy_balance"]["residual_share"]) < 0.01
    r.save(tmp_path)
    with open(tmp_path / "signals.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    assert len(header) == len(set(header))
    data = np.array(rows[1:], float)
    assert data.shape == (len(r.time), len(header))
    assert np.allclose(data[:, header.index("tip_lead_m")], r.tip[:, 1],
                       rtol=1e-8, atol=1e-12)


def test_bad_release_inputs_are_refused(blade, configs):
    config = configs["Lin"]
    with pytest.raises(ValueError, match="collective = 80 deg"):
        release_test(blade, config, math.radians(80), 150.0)
    with pytest.raises(ValueError, match="nonzero tip force"):
        release_test(blade, config, math.radians(8), 0.0)
    with pytest.raises(ValueError, match="trim_state"):
        release_test(blade, config, math.radians(8), 150.0,
                     trim_state="settled")
    # 10 kN bends the tip by 1.5 m: beyond the small motion about the trim
    with pytest.raises(ValueError, match="deflects the tip by"):
        release_test(blade, configs["Mod"], math.radians(14), 1e4)


def test_recorded_shape_and_animation(blade, configs, tmp_path):
    """``record_shape``: node and tip positions over the record; the tip
    point's motion from the trim is the tip signal (same state, same
    point), the root node of the clamped blade does not move; the
    animation writes one frame per picked time."""
    from PIL import Image, ImageSequence
    from rotorlag.plots import animate_release
    result = release_test(blade, configs["Lin"], math.radians(10), 150.0,
                          periods=1.5, steps_per_period=60,
                          record_shape=True)
    assert result.shape.shape == (len(result.time), len(result.shape_trim), 3)
    tip = result.shape[:, -1] - result.shape_trim[-1]
    assert np.allclose(tip, result.tip, atol=1e-12)
    assert np.allclose(result.shape[:, 0], result.shape_trim[0], atol=1e-12)
    path = animate_release(result, tmp_path / "blade.gif", frames=12)
    frames = sum(1 for _ in ImageSequence.Iterator(Image.open(path)))
    assert frames == 12


def test_reused_load_jacobian_moves_results_by_the_newton_tolerance(
        blade, configs, monkeypatch):
    # static solves keep the Jacobian of the airloads and rotating-frame
    # loads from their first Newton iteration, the time integration from
    # step to step (userfunctions.batched.reused_jacobian); it changes how
    # fast Newton converges, not where: against derivatives fresh at every
    # request, at the point where the reuse saves most (20 deg, 1000 N:
    # Newton takes about 5 iterations a step), measured 7e-7 (frequency)
    # and 3e-5 (damping) relative
    config = configs["Lin"]
    run = lambda: release_test(blade, config, math.radians(20), 1000.0,
                               periods=1.5, steps_per_period=100)
    reused = run()
    monkeypatch.setattr(BatchedLoads, "reused_jacobian",
                        lambda self, within="step": contextlib.nullcontext())
    fresh = run()
    for key, tol in (("frequency_hz", 1e-5), ("damping_ratio", 1e-3)):
        assert reused.identified[key] == pytest.approx(
            fresh.identified[key], rel=tol)
    assert reused.identified["frequency_hz"] != fresh.identified[
        "frequency_hz"]                        # the reuse was in effect
    assert reused.potential_energy == pytest.approx(fresh.potential_energy,
                                                    rel=1e-6)


@pytest.mark.parametrize("name", ["Lin", "Mod"])
def test_a_shared_trim_gives_the_release_of_its_own_trim(blade, configs,
                                                         name):
    # the study trims a configuration once per collective and runs every
    # force from it (analysis.release.trim_reference): each release equals
    # the one that trims for itself, to the bit, also after another force
    # ran from the same reference (the friction state is restored too)
    config = configs[name]
    reference = trim_reference(blade, config, math.radians(14))
    kwargs = dict(periods=1.5, steps_per_period=60)
    release_test(blade, config, math.radians(14), -400.0, trimmed=reference,
                 **kwargs)
    shared = release_test(blade, config, math.radians(14), 1000.0,
                          trimmed=reference, **kwargs).to_dict()
    own = release_test(blade, config, math.radians(14), 1000.0,
                       **kwargs).to_dict()
    for key in ("frequency_hz", "damping_ratio", "friction_work_ratio",
                "potential_energy_j", "trim"):
        assert shared[key] == own[key]
    with pytest.raises(ValueError, match="trimmed"):
        release_test(blade, config, math.radians(12), 150.0,
                     trimmed=reference)


def test_exudyn_solution_replays_on_a_rebuilt_model(blade, configs,
                                                      tmp_path):
    # release_test(solution_file=...) writes Exudyn's coordinates of every
    # step of the free motion; the solution viewer (a display, not here)
    # sets them row by row on a model: a model rebuilt from the same trim
    # has the same coordinates, so the replayed last row puts the tip where
    # the release test's record ends
    from exudyn.utilities import LoadSolutionFile, SetSolutionState
    config = configs["Mod"]
    path = tmp_path / "release.txt"
    result = release_test(blade, config, math.radians(10), 150.0,
                          periods=1.5, steps_per_period=60,
                          solution_file=path)
    solution = LoadSolutionFile(str(path), verbose=False)
    rows = solution["data"]
    assert len(rows) == len(result.time)
    assert rows[:, 0] == pytest.approx(result.time, abs=1e-9)   # text file
    model = trim_reference(blade, config, math.radians(10)).model()
    trim_tip = model.tip_displacement()
    SetSolutionState(model.mbs, solution, len(rows) - 1,
                     sendRedrawSignal=False)
    assert model.tip_displacement() - trim_tip == pytest.approx(
        result.tip[-1], abs=1e-9)
