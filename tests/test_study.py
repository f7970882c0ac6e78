"""The study runner (rotorlag.study, ``rotorlag study``): local processes,
Dask, resume after deletion and after a kill, failed points, settings
conflicts and command-line errors. Tiny grids, short coarse records
(1.5 periods, 60 steps a period) to keep the suite fast."""
import csv
import json
import logging
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import distributed
import pytest

import rotorlag
from rotorlag.cli import main
from rotorlag.errors import StudyError
from rotorlag.study import (grid, load_points, load_settings, parse_values,
                            point_name, run_study, summary_rows)

FAST = {"periods": 1.5, "steps_per_period": 60, "progress": False}
GRID = {"configs": ["Lin", "Mod"], "collectives_deg": [8.0, 14.0],
        "forces_n": [150.0]}
NAMES = ["Lin_8deg_150N", "Lin_14deg_150N", "Mod_8deg_150N",
         "Mod_14deg_150N"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def point_files(out):
    return sorted(p.name for p in (Path(out) / "points").iterdir())


def assert_same(a, b, path="result"):
    """Equal records up to 1e-9 (wall times left out)."""
    if isinstance(a, dict):
        assert set(a) == set(b), path
        for key in a:
            if key not in ("wall_time_s",):
                assert_same(a[key], b[key], f"{path}.{key}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and isinstance(b, float):
        assert a == pytest.approx(b, rel=1e-9, abs=1e-12), path
    else:
        assert a == b, path


@pytest.fixture(scope="module")
def local_study(tmp_path_factory):
    """Lin and Mod at 8 and 14 deg, 150 N, on two local processes."""
    out = tmp_path_factory.mktemp("study") / "local"
    records = run_study(out, **GRID, workers=2, **FAST)
    return out, records


def test_grid_parsing_and_names():
    assert parse_values("8:20:1", "--collective", "deg") == \
        [float(c) for c in range(8, 21)]
    assert parse_values("8,14,20", "--collective", "deg") == [8, 14, 20]
    assert parse_values("0:1:0.1", "--collective", "deg")[-1] == 1.0
    assert parse_values("8:13:2", "--collective", "deg") == [8, 10, 12]
    for bad in ["8:20", "8:20:0", "20:8:1", "a,b", "8:20:x", ""]:
        with pytest.raises(StudyError, match="start:stop:step"):
            parse_values(bad, "--collective", "deg")
    assert point_name("Mod", 14.0, 150.0) == "Mod_14deg_150N"
    assert point_name("Lin", 8.5, 1000.0) == "Lin_8.5deg_1000N"
    points = grid(["Mod", "Lin"], [14, 8, 8], [1000, 150])
    assert [p.name for p in points] == [
        "Mod_8deg_150N", "Mod_14deg_150N", "Mod_8deg_1000N",
        "Mod_14deg_1000N", "Lin_8deg_150N", "Lin_14deg_150N",
        "Lin_8deg_1000N", "Lin_14deg_1000N"]


def test_local_processes_end_to_end(local_study):
    out, records = local_study
    assert [r["status"] for r in records] == ["ok"] * 4
    assert records.computed == 4 and records.reused == 0
    assert point_files(out) == sorted(n + ".json" for n in NAMES)
    # worker processes, not this one
    assert all(not r["worker"].endswith(f":{os.getpid()}") for r in records)
    with open(out / "summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [(r["config"], float(r["collective_deg"])) for r in rows] == \
        [("Lin", 8.0), ("Lin", 14.0), ("Mod", 8.0), ("Mod", 14.0)]
    for row in rows:
        assert row["status"] == "ok" and row["error"] == ""
        # per rev is the FFT's Hz over the rotor speed
        assert float(row["frequency_per_rev"]) == pytest.approx(
            float(row["frequency_hz"]) * 2 * 3.141592653589793 / 44.4,
            rel=1e-9)
    # Lin is linear: its release is the lag mode of its linearization (the
    # time domain against the eigenvalue; measured 0.13 % and 0.09 % in
    # frequency over these 1.5 periods, held to 0.5 %; the damping as in
    # tests/test_release.py, 10 % or 1.5e-4 where it is near zero)
    lin = [r for r in rows if r["config"] == "Lin"]
    for r in lin:
        assert float(r["fit_frequency_hz"]) == pytest.approx(
            float(r["linearized_frequency_hz"]), rel=5e-3)
        assert float(r["fit_damping_ratio"]) == pytest.approx(
            float(r["linearized_damping_ratio"]), rel=0.1, abs=1.5e-4)
    # Mod: REGRESSION PINS (measured at 1e3359d, this fixture): fit
    # frequency [Hz], fit damping, friction work ratio, friction share of
    # the dissipation at 8 and 14 deg; held to 1e-4 in frequency, 1e-3 in
    # the rest (rounding moves them by less than 1e-6; a worker process
    # gives the same bits, test_resume_runs_only_the_missing_point)
    mod = [r for r in rows if r["config"] == "Mod"]
    expected = {8.0: (3.70784, 0.055181, 0.47171, 0.88792),
                14.0: (3.62579, 0.073041, 0.47719, 0.81680)}
    for r in mod:
        f, zeta, ratio, share = expected[float(r["collective_deg"])]
        assert float(r["fit_frequency_hz"]) == pytest.approx(f, rel=1e-4)
        assert float(r["fit_damping_ratio"]) == pytest.approx(zeta,
                                                              rel=1e-3)
        assert float(r["friction_work_ratio"]) == pytest.approx(ratio,
                                                                rel=1e-3)
        assert float(r["friction_share_of_dissipation"]) == pytest.approx(
            share, rel=1e-3)
    assert all(float(r["joint_angle_min_deg"]) <
               float(r["joint_angle_max_deg"]) for r in mod)
    assert [r["joint_angle_min_deg"] for r in rows if r["config"] == "Lin"] \
        == ["", ""]
    # the API view of the same
    loaded = load_points(out)
    assert len(loaded) == 4 and all("time" not in r["result"] for r in loaded)
    assert summary_rows(records)[0]["config"] == "Lin"
    settings = load_settings(out)
    assert settings["steps_per_period"] == 60 and settings["periods"] == 1.5
    assert settings["blade_name"] == "bo105-class"
    assert settings["n_elements"] == 9
    assert set(settings["configurations"]) == {"Lin", "Mod"}


def test_dask_cluster_gives_the_same_results(local_study, tmp_path):
    out_local, local = local_study
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1,
                                  processes=True, dashboard_address=None,
                                  silence_logs=logging.ERROR) as cluster:
        records = run_study(tmp_path / "dask", configs=["Lin", "Mod"],
                            collectives_deg=[8.0], forces_n=[150.0],
                            scheduler=cluster.scheduler_address, **FAST)
    assert [r["status"] for r in records] == ["ok", "ok"]
    by_name = {point_name(r["inputs"]["config"], r["inputs"]["collective_deg"],
                          r["inputs"]["force_n"]): r for r in local}
    for rec in records:
        name = point_name(rec["inputs"]["config"], rec["inputs"]["collective_deg"],
                          rec["inputs"]["force_n"])
        assert rec["inputs"] == by_name[name]["inputs"]
        assert_same(rec["result"], by_name[name]["result"])
    assert len(list((tmp_path / "dask" / "summary.csv").open())) == 3


def test_resume_runs_only_the_missing_point(local_study, tmp_path):
    out = tmp_path / "resume"
    shutil.copytree(local_study[0], out)
    gone = out / "points" / "Mod_8deg_150N.json"
    old = json.loads(gone.read_text())
    gone.unlink()
    kept = {p.name: (p.stat().st_mtime_ns, p.read_text())
            for p in (out / "points").iterdir()}
    records = run_study(out, **GRID, workers=2, **FAST)
    assert records.computed == 1 and records.reused == 3
    assert point_files(out) == sorted(n + ".json" for n in NAMES)
    for name, (mtime, text) in kept.items():
        path = out / "points" / name
        assert path.stat().st_mtime_ns == mtime and path.read_text() == text
    new = json.loads(gone.read_text())
    assert new["status"] == "ok" and new["finished"] >= old["finished"]
    # deterministic: in this process as in the worker before
    assert_same(new["result"], old["result"])
    # nothing left to do
    again = run_study(out, **GRID, workers=2, **FAST)
    assert again.computed == 0 and again.reused == 4


def start_study(out, *argv):
    """``python -m rotorlag.cli study`` in its own process group; returns
    once the first point file is there."""
    env = dict(os.environ)
    root = str(Path(rotorlag.__file__).resolve().parent.parent)
    env["PYTHONPATH"] = os.pathsep.join(
        [root] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    proc = subprocess.Popen(
        [sys.executable, "-m", "rotorlag.cli", "study", "--out", str(out),
         *argv], env=env, start_new_session=True, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True)
    points = out / "points"
    deadline = time.monotonic() + 120
    try:
        while not (points.is_dir() and any(points.glob("*.json"))):
            assert proc.poll() is None, "the study ended too early"
            assert time.monotonic() < deadline, "no point file appeared"
            time.sleep(0.02)
    except BaseException:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise
    return proc


def test_killed_study_resumes(tmp_path):
    out = tmp_path / "killed"
    proc = start_study(out, "--config", "Lin", "--collective", "8:17:3",
                       "--force", "150", "--periods", "1.5",
                       "--steps-per-period", "60", "--workers", "2",
                       "--no-progress")
    os.killpg(proc.pid, signal.SIGKILL)     # the study and its workers
    proc.communicate()
    points = out / "points"
    survivors = {p.name: p.stat().st_mtime_ns for p in points.glob("*.json")}
    assert 1 <= len(survivors) < 4
    records = run_study(out, configs=["Lin"], collectives_deg=[8, 11, 14, 17],
                        forces_n=[150], workers=2, **FAST)
    assert [r["status"] for r in records] == ["ok"] * 4
    assert records.reused == len(survivors)
    assert records.computed == 4 - len(survivors)
    assert sorted(os.listdir(points)) == sorted(
        f"Lin_{c}deg_150N.json" for c in (8, 11, 14, 17))
    for name, mtime in survivors.items():
        assert (points / name).stat().st_mtime_ns == mtime
    assert len(list((out / "summary.csv").open())) == 5


def test_ctrl_c_stops_cleanly(tmp_path):
    out = tmp_path / "interrupted"
    proc = start_study(out, "--config", "Lin", "--collective", "8:20:2",
                       "--force", "150", "--periods", "1.5",
                       "--steps-per-period", "60", "--workers", "2")
    os.killpg(proc.pid, signal.SIGINT)      # as Ctrl-C in a terminal
    start = time.monotonic()
    _, err = proc.communicate(timeout=60)
    assert time.monotonic() - start < 10
    assert proc.returncode == 130
    done = len(list((out / "points").glob("*.json")))
    assert f"interrupted: {done} of 7 points done" in err
    assert "rerun the same command to resume" in err
    assert not (out / "summary.csv").exists()


def test_failed_point_is_recorded_and_the_study_goes_on(capsys, tmp_path):
    out = tmp_path / "fail"
    # 1e5 N at the tip: the quasi-static load path finds no equilibrium
    argv = ["study", "--config", "Lin", "--collective", "8", "--force",
            "150,100000", "--periods", "1.5", "--steps-per-period", "60",
            "--workers", "2", "--out", str(out), "--no-progress"]
    code, stdout, _ = run(capsys, *argv)
    assert code == 1
    assert "ok 1, failed 1" in stdout
    assert "FAILED Lin_8deg_100000N: " in stdout
    bad = json.loads((out / "points" / "Lin_8deg_100000N.json").read_text())
    assert bad["status"] == "failed" and bad["result"] is None
    assert bad["error"] and bad["error"] in stdout
    assert "Traceback" in bad["traceback"]
    assert "release_test" in bad["traceback"]
    good = out / "points" / "Lin_8deg_150N.json"
    assert json.loads(good.read_text())["status"] == "ok"
    with open(out / "summary.csv") as fh:
        rows = {r["force_n"]: r for r in csv.DictReader(fh)}
    assert rows["100000.0"]["status"] == "failed"
    assert rows["100000.0"]["error"] == bad["error"].splitlines()[0]
    assert rows["100000.0"]["frequency_hz"] == ""
    assert rows["150.0"]["status"] == "ok"
    # a rerun keeps the good point and retries the failed one
    mtime = good.stat().st_mtime_ns
    code, stdout, _ = run(capsys, *argv)
    assert code == 1 and "1 run now" in stdout and "1 kept" in stdout
    assert good.stat().st_mtime_ns == mtime


def test_other_settings_are_refused(local_study, tmp_path, capsys):
    out = tmp_path / "conflict"
    shutil.copytree(local_study[0], out)
    with pytest.raises(StudyError) as info:
        run_study(out, **GRID, workers=1, periods=1.5, steps_per_period=80,
                  progress=False)
    message = str(info.value)
    for word in ["study.json", "steps_per_period = 60", "80", "--restart"]:
        assert word in message
    code, _, err = run(capsys, "study", "--out", str(out), "--config",
                       "Lin", "--periods", "2", "--steps-per-period", "60",
                       "--no-progress")
    assert code == 2 and "periods = 1.5" in err and "--restart" in err
    # another configuration file with a different Mod
    from rotorlag.inputs.configurations import default_configurations_path
    text = default_configurations_path().read_text()
    mod = '[config.Mod]\nroot = "joint"\nspring = "nonlinear"'
    assert mod in text
    path = tmp_path / "configs.toml"
    path.write_text(text.replace(mod, mod.replace("nonlinear",
                                                  "linear_soft")))
    with pytest.raises(StudyError, match="configuration 'Mod' differs"):
        run_study(out, **GRID, configurations_file=path, workers=1, **FAST)
    assert point_files(out) == sorted(n + ".json" for n in NAMES)
    # a changed root model concerns the joint configurations only: Lin's
    # points (a clamped blade) are kept, Mod's change is named
    soft = text.replace("k_soft = 2.771e+04", "k_soft = 3.0e+04")
    assert soft != text
    path.write_text(soft)
    kept = run_study(out, configs=["Lin"], collectives_deg=[8.0, 14.0],
                     forces_n=[150.0], configurations_file=path, workers=1,
                     **FAST)
    assert kept.computed == 0 and kept.reused == 2
    with pytest.raises(StudyError, match="configuration 'Mod' differs"):
        run_study(out, **GRID, configurations_file=path, workers=1, **FAST)
    # --restart discards the old points
    records = run_study(out, configs=["Lin"], collectives_deg=[8.0],
                        forces_n=[150.0], workers=1, restart=True,
                        periods=1.5, steps_per_period=80, progress=False)
    assert records.computed == 1
    assert point_files(out) == ["Lin_8deg_150N.json"]
    assert load_settings(out)["steps_per_period"] == 80


@pytest.mark.parametrize("argv, words", [
    (["--collective", "8:20"], ["--collective '8:20'", "start:stop:step"]),
    (["--collective", "8:60:1"], ["--collective 46 deg", "+-45"]),
    (["--force=150,0"], ["--force 0", "nonzero"]),
    (["--force", "150,abc"], ["--force '150,abc'", "list"]),
    (["--config", "Lin,Nope"], ["--config", "'Nope'", "have:"]),
    (["--configs", "Lin,Mod"], ["--configs 'Lin,Mod'", "--config Lin,Mod"]),
    (["--configs", "missing.toml"], ["missing.toml"]),
    (["--workers", "0"], ["--workers 0"]),
    (["--periods", "1"], ["--periods 1", "1.2"]),
])
def test_bad_study_arguments(capsys, tmp_path, argv, words):
    code, _, err = run(capsys, "study", "--out", str(tmp_path / "x"), *argv)
    assert code == 2
    for word in words:
        assert word in err
    assert not (tmp_path / "x").exists()


def test_scheduler_without_dask(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)
    code, _, err = run(capsys, "study", "--out", str(tmp_path / "x"),
                       "--scheduler", "tcp://127.0.0.1:8786")
    assert code == 2 and "pip install rotorlag[dask]" in err
    assert not (tmp_path / "x").exists()


def test_lin2_factor_is_resolved_once_and_kept(tmp_path, monkeypatch):
    """The "auto" factor is computed in the parent (while the workers run
    the other configurations), stored in study.json and reused by a rerun
    (no second computation)."""
    import rotorlag.analysis.lin2 as lin2
    calls = []

    def fake_factor(blade, config, n_elements=9):
        calls.append(config.name)
        return 0.5

    monkeypatch.setattr(lin2, "lin2_factor", fake_factor)
    out = tmp_path / "lin2"
    records = run_study(out, configs=["Lin2"], collectives_deg=[8.0],
                        forces_n=[150.0], workers=1, **FAST)
    assert calls == ["Lin2"]
    assert records[0]["inputs"]["root_lag_factor"] == 0.5
    assert load_settings(out)["root_lag_factors"] == {"Lin2": 0.5}
    (out / "points" / "Lin2_8deg_150N.json").unlink()
    run_study(out, configs=["Lin2"], collectives_deg=[8.0], forces_n=[150.0],
              workers=1, **FAST)
    assert calls == ["Lin2"]
    # the release ran with the stored factor: Lin2 is linear, so its
    # record is the lag mode of the blade softened by 0.5 at the root
    # (measured 0.09 % apart over 1.5 periods, held to 0.5 %), and that is
    # 4.3394 Hz (REGRESSION PIN, measured at 1e3359d; 1e-4: rounding moves
    # it by 1e-9), 0.916 of Lin's 4.7352 Hz at 8 deg
    result = records[0]["result"]
    assert result["fit"]["frequency_hz"] == pytest.approx(
        result["linearized"]["frequency_hz"], rel=5e-3)
    assert result["linearized"]["frequency_hz"] == pytest.approx(4.3394,
                                                                 rel=1e-4)


def test_lin2_factor_failure_fails_only_its_points(tmp_path, monkeypatch):
    import rotorlag.analysis.lin2 as lin2

    def broken(blade, config, n_elements=9):
        raise ValueError("no bracket")

    monkeypatch.setattr(lin2, "lin2_factor", broken)
    records = run_study(tmp_path / "x", configs=["Lin", "Lin2"],
                        collectives_deg=[8.0], forces_n=[150.0], workers=1, **FAST)
    assert [r["status"] for r in records] == ["ok", "failed"]
    assert records[1]["error"] == ("RuntimeError: root_lag_factor 'auto' of "
                                   "Lin2: ValueError: no bracket")
    assert "no bracket" in records[1]["traceback"]


def test_quick_study_and_report_end_to_end(capsys, tmp_path):
    # the README's main command: the --quick grid (30 points) on two local
    # processes, then the report
    out = tmp_path / "quick"
    code, stdout, _ = run(capsys, "study", "--quick", "--out", str(out),
                          "--workers", "2", "--no-progress")
    assert code == 0, stdout
    assert "30 points" in stdout and "ok 30, failed 0" in stdout
    with open(out / "summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 30 and all(r["status"] == "ok" for r in rows)
    at = {(r["config"], float(r["collective_deg"]), float(r["force_n"])): r
          for r in rows}
    # independent numbers: the linear configurations' releases are their
    # lag modes (3 periods of 100 steps: measured within 0.05 %, held to
    # 0.2 %; damping as in tests/test_release.py, to 10 % or, near zero
    # thrust, 2e-4: measured 1.5e-4 at 8 deg, 1000 N), and Lin2's lag mode at
    # its match point is Mod's release frequency there (matched on a
    # release of the default steps, here 100 a period: measured 0.044 %)
    for r in rows:
        if r["config"] in ("Lin", "Lin2"):
            assert float(r["fit_frequency_hz"]) == pytest.approx(
                float(r["linearized_frequency_hz"]), rel=2e-3)
            assert float(r["fit_damping_ratio"]) == pytest.approx(
                float(r["linearized_damping_ratio"]), rel=0.1, abs=2e-4)
    assert float(at[("Lin2", 8.0, 150.0)]["linearized_frequency_hz"]) == \
        pytest.approx(float(at[("Mod", 8.0, 150.0)]["fit_frequency_hz"]),
                      rel=2e-3)
    # Mod at 150 N: REGRESSION PINS (measured at 1e3359d, this command):
    # fit frequency [Hz] and friction work until decay at 8, 14, 20 deg;
    # 1e-4 and 1e-3 (rounding moves them by 1e-8)
    for deg, f, ratio in ((8.0, 3.75003, 0.79920), (14.0, 3.66433, 0.68185),
                          (20.0, 3.76721, 0.44446)):
        row = at[("Mod", deg, 150.0)]
        assert float(row["fit_frequency_hz"]) == pytest.approx(f, rel=1e-4)
        assert float(row["friction_work_ratio_decay"]) == pytest.approx(
            ratio, rel=1e-3)
    text = (out / "comparison.md").read_text()
    from rotorlag.report.findings import FINDINGS
    assert text.count("\n## ") == len(FINDINGS) + 1        # and Table 1
    # the quick grid (8, 14, 20 deg at two forces) cannot resolve the
    # 12-15 deg window or a force sweep: those six findings (10, 16, 30 and
    # 34-36) alone are not evaluated, the rest are
    unresolved = [int(line[3:].split(".")[0]) for line in text.splitlines()
                  if line.startswith("## ") and "not evaluated" in line]
    assert unresolved == [10, 16, 30, 34, 35, 36]
    # the verdicts of the whole study: a REGRESSION PIN of every number the
    # findings read (measured at 1e3359d; a change of the model moves it,
    # and docs/comparison.md with it)
    assert "Verdicts: 6 not evaluated, 6 not reproduced, 7 partly, 17 " \
        "reproduced (of 36 findings)" in text
    assert "| held-out | 5 |" in text and "- class: fitted" in text
    # Table 1 as written: the paper's angles, to which the spring is tuned
    # (tests/test_configurations.py: 3e-4 deg)
    table = list(csv.DictReader(open(out / "table1.csv")))
    for row in table:
        assert float(row["sweep_angle_deg"]) == pytest.approx(
            float(row["paper_deg"]), abs=1e-3)
    for name in ("fig16_mode_shapes.png", "fig17_18_trajectories.png",
                 "fig19_frequency.png", "fig20_damping.png",
                 "fig21_friction.png", "table1.csv"):
        assert (out / name).stat().st_size > 0


def test_dynamic_inflow_is_a_study_setting(capsys, tmp_path):
    out = tmp_path / "dyn"
    argv = ["study", "--config", "Lin", "--collective", "14", "--force",
            "150", "--periods", "1.5", "--steps-per-period", "60",
            "--workers", "1", "--out", str(out), "--no-progress",
            "--no-report"]
    code, stdout, _ = run(capsys, *argv, "--dynamic-inflow")
    assert code == 0, stdout
    record = load_points(out)[0]
    assert record["inputs"]["dynamic_inflow"] is True
    assert load_settings(out)["dynamic_inflow"] is True
    frozen = run_study(tmp_path / "frozen", configs=["Lin"],
                       collectives_deg=[14.0], forces_n=[150.0], workers=1,
                       **FAST)[0]["result"]
    # the option reaches the release test: Pitt-Peters inflow adds 8.1 %
    # to the lag damping here (0.009493 vs 0.008785) and moves the
    # frequency by -0.06 % (REGRESSION PINS, measured at 1e3359d; 1e-3 and
    # 1e-4: rounding moves them by 1e-8). The frozen record is the
    # linearization's lag mode (0.1 %, tests/test_release.py).
    dynamic = record["result"]
    assert dynamic["fit"]["damping_ratio"] / frozen["fit"][
        "damping_ratio"] == pytest.approx(1.0806, rel=1e-3)
    assert dynamic["fit"]["frequency_hz"] / frozen["fit"][
        "frequency_hz"] == pytest.approx(0.99941, rel=1e-4)
    code, stdout, err = run(capsys, *argv)          # without the option
    assert code == 2 and "dynamic_inflow" in err


def test_the_forces_of_a_collective_share_one_trim(tmp_path, monkeypatch):
    """A study task is a configuration and collective: one trim and
    locked-joint reference for all its forces (issue 14), each point
    still its own record."""
    import rotorlag.study.executors as executors
    trims = []
    real = executors.trim_reference

    def counted(blade, config, collective, *args):
        trims.append((config.name, collective))
        return real(blade, config, collective, *args)

    monkeypatch.setattr(executors, "trim_reference", counted)
    records = run_study(tmp_path / "shared", configs=["Lin", "ModNoFrict"],
                        collectives_deg=[8.0, 20.0], forces_n=[150.0, -150.0],
                        workers=1, **FAST)
    assert len(records) == 8 and all(r["status"] == "ok" for r in records)
    assert len(trims) == 4 == len(set(trims))
    # both forces report the same trim and locked-joint reference
    by = {(r["inputs"]["config"], r["inputs"]["collective_deg"],
           r["inputs"]["force_n"]): r["result"] for r in records}
    for c in ("Lin", "ModNoFrict"):
        for a in (8.0, 20.0):
            assert by[(c, a, 150.0)]["trim"] == by[(c, a, -150.0)]["trim"]
            assert by[(c, a, 150.0)]["linearized"] == by[(c, a, -150.0)][
                "linearized"]


def test_the_full_default_grid_has_the_force_sweep():
    from rotorlag.study.grid import (DEFAULT_COLLECTIVES, DEFAULT_FORCES,
                                     FORCE_SWEEP, grid)
    points = grid(["Mod", "Lin"], DEFAULT_COLLECTIVES, DEFAULT_FORCES,
                  FORCE_SWEEP)
    # 13 collectives x 2 forces, and 3 forces more at 3 collectives
    assert len(points) == 2 * (13 * 2 + 3 * 3)
    assert len({p.name for p in points}) == len(points)
    mod = [(p.force_n, p.collective_deg) for p in points if p.config == "Mod"]
    assert mod == sorted(mod)
    assert (500.0, 13.0) in mod and (500.0, 14.0) not in mod
    assert len(grid(["Mod"], DEFAULT_COLLECTIVES, DEFAULT_FORCES)) == 26


def test_points_are_reused_only_for_their_own_blade(tmp_path):
    """Every point carries the fingerprint of its blade, configuration and
    settings (issue 22, item 4): without study.json another blade in the
    same directory recomputes the points, and a blade edited in place
    under the same name is refused with study.json and recomputed
    without it."""
    from rotorlag.inputs.blade import default_blade_path
    shipped = default_blade_path().parent
    for name in ("bo105_blade.toml", "bo105_structure.csv",
                 "bo105_aero.csv", "naca23012.csv"):
        shutil.copy(shipped / name, tmp_path / name)
    path = tmp_path / "bo105_blade.toml"
    text = path.read_text()
    assert 'name = "bo105-class"' in text and "mass_kg = 1.2" in text
    out = tmp_path / "mixed"
    one = {"configs": ["Lin"], "collectives_deg": [8.0], "forces_n": [150.0],
           "workers": 1, **FAST}
    bo105 = run_study(out, **one)[0]
    assert bo105["inputs"]["fingerprint"]
    # another blade (a heavier tip), study.json deleted
    path.write_text(text.replace('name = "bo105-class"', 'name = "mine"')
                    .replace("mass_kg = 1.2", "mass_kg = 4.0"))
    (out / "study.json").unlink()
    mine = run_study(out, blade=path, **one)
    assert mine.computed == 1 and mine.reused == 0
    assert load_settings(out)["blade_name"] == "mine"
    assert mine[0]["inputs"]["fingerprint"] != bo105["inputs"]["fingerprint"]
    assert mine[0]["result"]["frequency_hz"] < \
        0.99 * bo105["result"]["frequency_hz"]
    # the same blade edited in place: refused while study.json is there
    path.write_text(path.read_text().replace("mass_kg = 4.0",
                                             "mass_kg = 2.0"))
    with pytest.raises(StudyError, match="blade_fingerprint"):
        run_study(out, blade=path, **one)
    (out / "study.json").unlink()
    edited = run_study(out, blade=path, **one)
    assert edited.computed == 1 and edited.reused == 0
    f = edited[0]["result"]["frequency_hz"]
    assert mine[0]["result"]["frequency_hz"] < 0.999 * f
    assert f < 0.999 * bo105["result"]["frequency_hz"]
    # unchanged: kept, with or without study.json
    (out / "study.json").unlink()
    again = run_study(out, blade=path, **one)
    assert again.computed == 0 and again.reused == 1


def test_summary_friction_ratio_and_share_mean_what_they_say():
    # one short real release (Mod, 14 deg, 150 N, continued until decay):
    # the summary's friction_work_ratio_decay is the friction work of the
    # whole record over the work of the tip force (int F dx, the paper's
    # estimate, not the smaller stored energy), and the friction share of
    # dissipation is the friction work over all dissipated energy:
    # friction + structural damping + aerodynamic (minus the airload
    # perturbation's work)
    import math
    from rotorlag.analysis.release import release_test
    from rotorlag.inputs.blade import default_blade
    from rotorlag.inputs.configurations import load_configurations
    res = release_test(default_blade(), load_configurations()["Mod"],
                       math.radians(14), 150.0, steps_per_period=60,
                       periods=1.5, decay_periods=6.0)
    record = {"inputs": {"config": "Mod", "collective_deg": 14.0,
                         "force_n": 150.0},
              "status": "ok", "result": res.to_dict()}
    row = summary_rows([record])[0]
    friction = float(res.friction_work[-1])
    assert friction > 0
    # the two energies differ by the loading friction: the ratio tells them
    # apart
    assert res.potential_energy > 1.01 * res.stored_energy > 0
    assert row["potential_energy_j"] == res.potential_energy
    assert row["friction_work_ratio_decay"] == pytest.approx(
        friction / res.potential_energy, rel=1e-9)
    e = res.energy
    parts = {"friction": e["friction"][-1], "damping": e["damping"][-1],
             "aerodynamic": -e["aero_perturbation"][-1]}
    assert parts["friction"] == pytest.approx(friction, rel=1e-9)
    assert parts["damping"] > 0.05 * sum(parts.values())
    assert row["friction_share_of_dissipation"] == pytest.approx(
        friction / sum(parts.values()), rel=1e-9)
