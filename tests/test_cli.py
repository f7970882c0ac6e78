"""The command line end to end (in-process)."""
import csv
import json
import math

import pytest

from rotorlag.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_campbell_json_schema(capsys, tmp_path):
    code, out, _ = run(capsys, "campbell", "--omega", "20:44.4:3", "--json",
                       "--modes", "4", "--plot", str(tmp_path / "c.png"),
                       "--table", str(tmp_path / "c.csv"))
    assert code == 0
    data = json.loads(out)
    assert data["omega"] == pytest.approx([20.0, 32.2, 44.4])
    assert len(data["modes"]) == 4
    for mode in data["modes"]:
        assert set(mode) == {"label", "frequency_hz", "damping_ratio"}
        assert len(mode["frequency_hz"]) == 3
    # the JSON holds the modal analysis' frequencies at each speed
    from rotorlag.analysis.modal import modal_analysis
    from rotorlag.inputs.blade import default_blade
    modes = modal_analysis(default_blade(), 44.4)
    for mode in data["modes"]:
        assert mode["frequency_hz"][-1] == pytest.approx(
            modes.frequency_hz[modes.index(mode["label"])], rel=1e-6)
    assert (tmp_path / "c.png").stat().st_size > 1000
    assert (tmp_path / "c.csv").read_text().startswith("omega_rad_s,")


def test_blade_summary_plot_and_bmodes(capsys, tmp_path):
    code, out, _ = run(capsys, "blade", "--json", "--plot",
                       str(tmp_path / "b.png"), "--export-bmodes",
                       str(tmp_path / "bm"))
    assert code == 0
    data = json.loads(out)
    assert data["flap_inertia_kg_m2"] == pytest.approx(219.5, rel=1e-3)
    assert data["lock_number"] == pytest.approx(5.0, abs=0.05)
    # the modes at nominal speed, zero collective, in vacuo: the published
    # Bo105 values the default blade is tuned to (lag1 0.67, flap1 1.12,
    # torsion1 3.50/rev, REFERENCES section 2; tools/make_default_blade.py
    # holds them to 1e-5)
    modes = {m["label"]: m["frequency_per_rev"] for m in data["modes"]}
    assert data["modes"][0]["label"] == "lag1"
    assert [modes["lag1"], modes["flap1"], modes["torsion1"]] == \
        pytest.approx([0.67, 1.12, 3.50], rel=1e-5)
    # the exported deck reads back as the same rotor: the point masses are
    # smeared conserving mass and inertia (mass measured 1.5e-11 apart,
    # flap inertia 2.6e-5: the smeared top hats' own inertia about their
    # centre, resampled)
    from rotorlag.inputs.bmodes import load_bmodes_blade
    deck = load_bmodes_blade(tmp_path / "bm" / "bo105-class.bmi")
    assert deck.radius == data["radius_m"]
    assert deck.rotor_speed == pytest.approx(44.4, rel=1e-9)
    assert deck.mass == pytest.approx(data["mass_kg"], rel=1e-9)
    assert deck.flap_inertia == pytest.approx(data["flap_inertia_kg_m2"],
                                              rel=1e-4)
    assert (tmp_path / "b.png").stat().st_size > 1000


@pytest.mark.parametrize("argv, words", [
    (["campbell", "--omega", "0:40"], ["--omega", "start:stop:count"]),
    (["campbell", "--omega", "10,4000"], ["rpm"]),
    (["campbell", "--collective", "80"], ["--collective", "degrees"]),
    (["blade", "--blade", "missing.toml"], ["missing.toml", "cannot read"]),
])
def test_bad_arguments_give_clear_errors(capsys, argv, words):
    code, _, err = run(capsys, *argv)
    assert code == 2
    for word in words:
        assert word in err


def test_bare_csv_needs_omega(capsys, tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("r,mass_den,flp_stff,edge_stff,tor_stff,axial_stff\n"
                    "0,10,1e4,4e4,1e3,1e9\n5,10,1e4,4e4,1e3,1e9\n")
    code, _, err = run(capsys, "campbell", "--blade", str(path))
    assert code == 2 and "--omega" in err
    code, out, _ = run(capsys, "campbell", "--blade", str(path), "--omega",
                       "0,2", "--json", "--modes", "2")
    assert code == 0 and len(json.loads(out)["modes"]) == 2


def test_hysteresis_json(capsys, tmp_path):
    code, out, _ = run(capsys, "hysteresis", "--config", "Mod",
                       "--amplitudes", "150,1000", "--steps", "8", "--json",
                       "--plot", str(tmp_path / "h.png"))
    assert code == 0
    data = json.loads(out)
    assert [loop["amplitude"] for loop in data["loops"]] == [150.0, 1000.0]
    for loop in data["loops"]:
        assert {"amplitude", "force_n", "displacement_m", "area_j",
                "friction_work_j"} <= set(loop)
        assert loop["force_n"][0] == loop["force_n"][-1] == loop["amplitude"]
        # one closed cycle: the area is the sliders' work (8 steps a
        # quarter: trapezoid error of the sampled corners below 2 %)
        assert loop["area_j"] == pytest.approx(loop["friction_work_j"],
                                               rel=0.02)
    assert (tmp_path / "h.png").exists()


def test_calibrate_writes_a_usable_configuration(capsys, tmp_path):
    import numpy as np
    from rotorlag.inputs.calibration_data import read_curves
    from rotorlag.inputs.configurations import (default_configurations_path,
                                                load_configurations)
    from rotorlag.physics.describing import iwan_equivalent
    data = default_configurations_path().parent / "rom_reference.csv"
    toml, plot = tmp_path / "calibrated.toml", tmp_path / "fit.png"
    axial, lever = 123868.0, 0.04
    code, out, _ = run(capsys, "calibrate", str(data), "--json",
                       "--axial-force", str(axial), "--friction-lever",
                       str(lever), "--toml", str(toml), "--plot", str(plot))
    assert code == 0
    result = json.loads(out)
    assert result["spring_fit"]["r2"] > 0.9999
    # the TOML's friction coefficients reproduce the fitted slip torques
    # through mu N lever at the flight axial load
    attachment = load_configurations(toml)["Mod"].attachment()
    slip = attachment.slip_torques(axial)
    assert slip == pytest.approx(result["friction"]["slip_nm"], rel=1e-5)
    assert [t / (axial * lever) for t in slip] == pytest.approx(
        result["friction"]["mu"], rel=1e-5)
    # the calibrated sliders dissipate what the reference data's loops
    # enclose: the energy per cycle at each loop's amplitude within 2 %
    # (two sliders for the reference's 200; measured 0.3-0.8 %)
    for angle, moment in read_curves(data).loops.values():
        angle, moment = np.asarray(angle), np.asarray(moment)
        cycle = slice(int(np.argmax(angle)), None)   # after the virgin load
        area = abs(np.trapezoid(moment[cycle], angle[cycle]))
        amplitude = 0.5 * np.ptp(angle)
        energy = iwan_equivalent(attachment.friction, amplitude,
                                 slip=slip).energy_per_cycle(amplitude)
        assert energy == pytest.approx(area, rel=0.02)
    assert plot.stat().st_size > 1000
    # and --configs takes the file
    code, out, _ = run(capsys, "hysteresis", "--configs", str(toml),
                       "--config", "Mod", "--axial-force", str(axial),
                       "--amplitudes", "1000", "--json")
    assert code == 0
    # its sliders' work over the cycle is Masing's closed form of the
    # calibrated sliders at the joint's half range (as at the flight load,
    # test_hysteresis_at_the_flight_axial_load)
    loop = json.loads(out)["loops"][0]
    half_range = 0.5 * np.ptp(loop["joint_angle_rad"])
    masing = iwan_equivalent(attachment.friction, half_range,
                             slip=slip).energy_per_cycle(half_range)
    assert loop["friction_work_j"] == pytest.approx(masing, rel=1e-6)


@pytest.mark.validation(
    reference="Masing's rule, sum 4 s (a - s / k) over the slipping sliders",
    quantity="the sliders' work over a quasi-static cycle at the flight "
             "axial load",
    tolerance='1e-6',
    achieved='1e-14')
def test_hysteresis_at_the_flight_axial_load(capsys):
    # the component test of docs/attachment.md, not rotating, under the
    # centrifugal load of the rotor (it ended in "static equilibrium not
    # found" before the continuation in the axial load)
    loops = {}
    for config in ("Mod", "ModNoFrict"):
        code, out, _ = run(capsys, "hysteresis", "--config", config,
                           "--collective", "0", "--axial-force", "123868",
                           "--amplitudes", "1000", "--json")
        assert code == 0
        loops[config] = json.loads(out)["loops"][0]
    mod, nofrict = loops["Mod"], loops["ModNoFrict"]
    assert mod["area_j"] == pytest.approx(mod["friction_work_j"], rel=0.01)
    # the sliders' work over the closed cycle is Masing's closed form for
    # the Iwan sliders, sum 4 s_i (a - s_i / k_i) over the slipping ones,
    # at the joint's half range a and the slip torques mu N lever at this
    # axial load (measured 1e-14 apart: the quasi-static path turns at the
    # cycle's extremes, so each slider's loop is a parallelogram)
    import numpy as np
    from rotorlag.inputs.configurations import load_configurations
    from rotorlag.physics.describing import iwan_equivalent
    attachment = load_configurations()["Mod"].attachment()
    half_range = 0.5 * np.ptp(mod["joint_angle_rad"])
    masing = iwan_equivalent(attachment.friction, half_range,
                             slip=attachment.slip_torques(123868.0)
                             ).energy_per_cycle(half_range)
    assert mod["friction_work_j"] == pytest.approx(masing, rel=1e-6)
    # without sliders the loop closes on the elastic curve
    assert nofrict["friction_work_j"] == 0.0
    assert abs(nofrict["area_j"]) < 1e-3 * mod["area_j"]


@pytest.mark.parametrize("argv, words", [
    (["hysteresis", "--config", "Nope"], ["no configuration 'Nope'"]),
    (["hysteresis", "--amplitudes", "150,-5"], ["--amplitudes", "positive"]),
    (["calibrate", "missing.csv"], ["missing.csv", "cannot read"]),
])
def test_bad_rom_arguments(capsys, argv, words):
    code, _, err = run(capsys, *argv)
    assert code == 2
    for word in words:
        assert word in err


def test_campbell_of_a_configuration(capsys):
    code, out, _ = run(capsys, "campbell", "--config", "ModNoFrict",
                       "--omega", "44.4", "--json", "--modes", "2")
    assert code == 0
    lag = next(m for m in json.loads(out)["modes"] if m["label"] == "lag1")
    # in vacuo the pivot offset's lead moment pushes the joint into its stiff
    # regime, still softer than the clamped blade (0.67/rev)
    nu = lag["frequency_hz"][0] * 2 * 3.141592653589793 / 44.4
    # REGRESSION PIN (measured at 1e3359d: 0.48404/rev, 1e-4: an
    # eigenvalue of a converged static state)
    assert nu == pytest.approx(0.48404, rel=1e-4)
    assert nu < 0.67


def test_trim_json(capsys, tmp_path):
    code, out, _ = run(capsys, "trim", "--collective", "14", "--config",
                       "Mod", "--json", "--plot", str(tmp_path / "t.png"))
    assert code == 0
    data = json.loads(out)
    # momentum theory of the trim's own thrust: inflow ratio sqrt(CT/2)
    # (uniform inflow, no tip loss), power = T v_i + profile power > T v_i
    assert data["inflow_ratio"] == pytest.approx(
        math.sqrt(data["ct"] / 2), rel=1e-3)
    tip_speed = 44.4 * 4.91
    induced_power = data["thrust_n"] * data["inflow_ratio"] * tip_speed
    assert induced_power < data["power_w"]
    # REGRESSION PINS (measured at 1e3359d; 1e-4, the trim's tolerance is
    # far below): thrust 17794 N, power 259.78 kW, 1.491 times the induced
    # power (profile power and non-uniform loading)
    assert data["thrust_n"] == pytest.approx(17794.0, rel=1e-4)
    assert data["power_w"] == pytest.approx(259780.0, rel=1e-4)
    # the relaxed trim of Mod is ModNoFrict's, whose sweep angle at 14 deg
    # is the paper's Table 1 value, 0.0456 deg (tuned: the spring's soft
    # centre is solved from Table 1, so a pin to the tuning's 1e-3 deg as in
    # tests/test_configurations.py, measured 0.04526)
    assert data["joint_angle_deg"] == pytest.approx(0.0456, abs=1e-3)
    assert (tmp_path / "t.png").stat().st_size > 1000
    code, out, _ = run(capsys, "trim", "--collective", "8", "--json")
    assert code == 0 and json.loads(out)["joint_angle_deg"] is None
    assert json.loads(out)["pitch_75_deg"] == pytest.approx(2.0)


def test_trim_text_says_pitch_at_075r_and_negative_thrust(capsys):
    code, out, _ = run(capsys, "trim", "--collective", "0")
    assert code == 0
    assert "pitch at 0.75 R -6.000 deg" in out
    assert "note: negative thrust" in out
    thrust = float(out.split("thrust ")[1].split(" N")[0])
    inflow = float(out.split("inflow ratio ")[1].split()[0])
    # the trim's own numbers (tests/test_aero.py pins -12890.6 N) and the
    # momentum inflow of a negative C_T, -sqrt(0.00292 / 2), to the
    # printed digits
    assert thrust == pytest.approx(-12890.6, abs=0.05)
    ct = float(out.split("C_T ")[1].split(",")[0])
    assert inflow == pytest.approx(-math.sqrt(-ct / 2), rel=2e-3)
    code, out, _ = run(capsys, "trim", "--collective", "8")
    assert "note: thrust near zero" in out
    code, out, _ = run(capsys, "trim", "--collective", "14")
    assert "note:" not in out


def test_release_json(capsys, tmp_path):
    code, out, _ = run(capsys, "release", "--config", "Mod", "--collective",
                       "10", "--force", "150", "--periods", "1.5", "--json",
                       "--plot", str(tmp_path / "r.png"), "--save",
                       str(tmp_path / "run"))
    assert code == 0
    data = json.loads(out)
    # the paper's FFT and the fit agree on the frequency (3 %: the FFT of
    # a 1.5-period window peaks 2.4 % off the fit; 0.2 % over 3 periods),
    # and it is the lag mode's: per rev = Hz * 2 pi / Omega
    assert data["fit"]["frequency_hz"] == pytest.approx(
        data["frequency_hz"], rel=0.03)
    assert data["frequency_per_rev"] == pytest.approx(
        data["frequency_hz"] * 2 * math.pi / 44.4, rel=1e-9)
    # the sliders take a share of the initial energy (REGRESSION PIN,
    # measured at 1e3359d: 0.50286, held to 1e-3: rounding moves it by
    # 1e-6); the record is the identification window (no --decay) of 1.5
    # of the motion's periods
    assert data["friction_work_ratio"] == pytest.approx(0.50286, rel=1e-3)
    assert data["decay"] is None
    assert data["window_s"] <= data["simulated_time_s"] < \
        1.1 * data["window_s"]
    assert (tmp_path / "r.png").stat().st_size > 1000
    header = (tmp_path / "run" / "signals.csv").read_text().splitlines()[0]
    columns = header.split(",")
    assert len(columns) == len(set(columns))        # no column twice
    assert "friction_work_j" in columns


def test_backbone_json_is_the_library_result(capsys, tmp_path):
    """``rotorlag backbone --json`` prints the issue's schema with the
    library's values; ``--plot`` writes the figure."""
    import math
    from rotorlag.analysis.backbone import backbone
    from rotorlag.inputs.blade import default_blade
    from rotorlag.inputs.configurations import load_configurations
    assert main(["backbone", "--config", "Mod", "--collective", "12",
                 "--amplitudes", "0.004,0.04", "--json",
                 "--plot", str(tmp_path / "bb.png")]) == 0
    data = json.loads(capsys.readouterr().out)
    expected = backbone(default_blade(), load_configurations()["Mod"],
                        math.radians(12), [0.004, 0.04]).to_dict()
    for key in ("config", "collective_deg", "amplitude_m", "frequency_hz",
                "damping_ratio", "joint_amplitude_deg"):
        assert data[key] == expected[key]
    assert (tmp_path / "bb.png").exists()


def test_study_backbone_only_writes_the_map(capsys, tmp_path):
    out = tmp_path / "map"
    assert main(["study", "--backbone-only", "--config", "Lin,ModNoFrict",
                 "--collective", "8,20", "--amplitudes", "0.01,0.1",
                 "--workers", "1", "--out", str(out)]) == 0
    rows = list(csv.DictReader(open(out / "backbone.csv")))
    assert len(rows) == 8 and all(r["status"] == "ok" for r in rows)
    by = {(r["config"], float(r["collective_deg"]), float(r["amplitude_m"])):
          r for r in rows}
    for r in rows:
        assert float(r["frequency_per_rev"]) == pytest.approx(
            float(r["frequency_hz"]) * 2 * math.pi / 44.4, rel=1e-9)
    # Lin's backbone is its lag mode at every amplitude
    # (tests/test_backbone.py), whose linearization at 8 and 20 deg gives
    # 4.73520 and 4.52006 Hz; ModNoFrict's frequency moves with amplitude
    # through its nonlinear spring. REGRESSION PINS (measured at 1e3359d;
    # 1e-5 and 1e-4: eigenvalues and fixed points of converged describing
    # functions, which rounding moves by 1e-9)
    for deg, f in ((8.0, 4.73520), (20.0, 4.52006)):
        for a in (0.01, 0.1):
            assert float(by[("Lin", deg, a)]["frequency_hz"]) == \
                pytest.approx(f, rel=1e-5)
    for key, f in ((("ModNoFrict", 8.0, 0.01), 3.25577),
                   (("ModNoFrict", 8.0, 0.1), 3.27120),
                   (("ModNoFrict", 20.0, 0.01), 3.39082),
                   (("ModNoFrict", 20.0, 0.1), 3.31564)):
        assert float(by[key]["frequency_hz"]) == pytest.approx(f, rel=1e-4)
        assert by[key]["sticking_fraction"] == ""
    assert (out / "backbone_map.png").exists()
    assert not (out / "summary.csv").exists()     # no release tests
    assert "0 failed" in capsys.readouterr().out
