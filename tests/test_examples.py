"""Case scripts and notebooks run (fast settings), so they never rot."""
import ast
import csv
import json
import re
import runpy
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

TOP = Path(__file__).resolve().parents[1]


def run_case(script, out, monkeypatch):
    """Run a case script in its fast setting as ``__main__``."""
    monkeypatch.setattr(sys, "argv", [script, "--fast", "--out", str(out)])
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(TOP / "cases" / script), run_name="__main__")
    assert done.value.code == 0


def test_case_campbell_default(tmp_path, monkeypatch, capsys):
    run_case("campbell_default.py", tmp_path, monkeypatch)
    # at zero collective and nominal speed, in vacuo, the modes are the
    # published Bo105 values the blade is tuned to (lag1 0.67, flap1 1.12,
    # torsion1 3.50/rev, REFERENCES section 2; tuned to 1e-5), printed to
    # three decimals
    out = capsys.readouterr().out
    at_zero = out.split("collective 0 deg")[1].split("collective 10 deg")[0]
    nu = {m: float(v) for m, v in re.findall(r"(\w+\d)\s+\S+ Hz\s+(\S+)/rev",
                                             at_zero)}
    assert [nu["lag1"], nu["flap1"], nu["torsion1"]] == pytest.approx(
        [0.67, 1.12, 3.50], abs=5e-4)
    # the table: the five speeds of --fast, 0 to 1.2 x nominal
    table = np.loadtxt(tmp_path / "campbell_10deg.csv", delimiter=",",
                       skiprows=1)
    assert table[:, 0] == pytest.approx(np.linspace(0, 1.2 * 44.4, 5))


def test_case_lin_validation(tmp_path, monkeypatch):
    run_case("lin_validation.py", tmp_path, monkeypatch)
    table = np.loadtxt(tmp_path / "lin_validation.csv", delimiter=",",
                       skiprows=1)
    # fit within 1 % of the linearized lag frequency (the validation)
    assert np.allclose(table[:, 3], table[:, 1], rtol=0.01)
    assert (tmp_path / "lin_validation.png").exists()


#: The --fast sweep (8 and 20 deg, 150 N, 1.5 periods of 60 steps, until
#: decay for 6 periods at most) of each case: fit frequency [Hz], fit
#: damping ratio, friction work ratio until decay at 8 and 20 deg.
#: REGRESSION PINS, measured at 1e3359d (the case scripts as below); the
#: numpy kernels (ROTORLAG_COMPILED=0) move them by 1e-9: held to 1e-4 in
#: frequency, 1e-3 in damping and friction work.
SWEEP = {"Lin": ((4.72894, 0.00080263, None), (4.52321, 0.038940, None)),
         "Lin2": ((3.74764, 0.0024074, None), (3.69135, 0.020069, None)),
         "Mod": ((3.70784, 0.055181, 0.76565), (3.77057, 0.050820, 0.43776)),
         "ModNoFrict": ((3.23171, 0.0034825, None),
                        (3.38757, 0.019616, None)),
         "ModLinStiff": ((3.62059, 0.074723, 0.73349),
                         (3.60092, 0.080217, 0.53681))}


@pytest.mark.parametrize("script,config", [
    ("lin.py", "Lin"), ("lin2.py", "Lin2"), ("mod.py", "Mod"),
    ("mod_nofrict.py", "ModNoFrict"), ("mod_linstiff.py", "ModLinStiff")])
def test_case_configuration_sweep(script, config, tmp_path, monkeypatch):
    run_case(script, tmp_path, monkeypatch)
    rows = list(csv.DictReader(open(tmp_path / "summary.csv")))
    assert [r["config"] for r in rows] == [config, config]
    assert all(r["status"] == "ok" for r in rows)
    for row, (f, zeta, ratio) in zip(rows, SWEEP[config]):
        assert float(row["fit_frequency_hz"]) == pytest.approx(f, rel=1e-4)
        assert float(row["fit_damping_ratio"]) == pytest.approx(zeta,
                                                                rel=1e-3)
        if ratio is None:
            assert row["friction_work_ratio_decay"] == ""
        else:
            assert float(row["friction_work_ratio_decay"]) == \
                pytest.approx(ratio, rel=1e-3)
            # continued until decay: the 6-period cap ends it (to a step)
            assert row["decay_stop"] == "cap"
            assert float(row["decay_periods"]) == pytest.approx(6.0,
                                                                abs=0.02)
    if config in ("Lin", "Lin2"):
        # linear: the release is the linearization's lag mode (the time
        # domain against the eigenvalue: measured 0.07-0.13 % over 1.5
        # periods, held to 0.5 %)
        for row in rows:
            assert float(row["fit_frequency_hz"]) == pytest.approx(
                float(row["linearized_frequency_hz"]), rel=5e-3)
    if config == "Lin2":
        # Lin2's lag mode at its match point (8 deg) is Mod's three-period
        # release frequency at 8 deg, 150 N (tests/test_configurations.py
        # checks the match to 1e-3): 3.7517 Hz, a REGRESSION PIN (1e-4)
        assert float(rows[0]["linearized_frequency_hz"]) == pytest.approx(
            3.7517, rel=1e-4)
    assert (tmp_path / "fig19_frequency.png").exists()
    assert (tmp_path / "table1.csv").exists() == (config == "ModNoFrict")


def test_case_compare(tmp_path, monkeypatch):
    run_case("compare.py", tmp_path, monkeypatch)
    text = (tmp_path / "comparison.md").read_text()
    from rotorlag.report.findings import FINDINGS
    assert text.count("\n## ") == len(FINDINGS) + 1     # and Table 1
    assert (tmp_path / "fig17_18_trajectories.png").exists()
    assert "Lin has the highest frequency" in text
    table = list(csv.DictReader(open(tmp_path / "table1.csv")))
    # Table 1 (ModNoFrict trim sweep angle) as the report writes it:
    # regression pins at the paper's values, to which the spring is tuned
    # (not validation, tests/test_configurations.py: measured 3e-4 deg off)
    assert float(table[0]["sweep_angle_deg"]) == pytest.approx(0.5089,
                                                               abs=1e-3)
    assert float(table[-1]["sweep_angle_deg"]) == pytest.approx(-0.5152,
                                                                abs=1e-3)


NOTEBOOKS = sorted((TOP / "notebooks").glob("*.ipynb"))
NUMBER = re.compile(r"-?\d+\.\d+(?:e-?\d+)?")


def printed(notebook):
    """The text a notebook's cells printed, cell by cell."""
    return ["".join("".join(out.get("text", "")) for out in cell.get("outputs", [])
                    if out["output_type"] == "stream")
            for cell in notebook["cells"] if cell["cell_type"] == "code"]


@pytest.fixture(scope="module")
def executed():
    """Every notebook executed afresh through a Jupyter kernel (as a user
    runs it), by the same function that stores the shipped outputs."""
    run = runpy.run_path(str(TOP / "tools" / "run_notebooks.py"))["execute"]
    fresh = {}
    for path in NOTEBOOKS:
        with tempfile.TemporaryDirectory() as workdir:
            fresh[path.name] = run(path, workdir)
    return fresh


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_outputs_are_current(path, executed):
    """The shipped outputs show figures and the numbers a fresh run prints
    (rel 1e-3: the integration is deterministic; the slack is for the
    last printed digit), so the repository page never shows stale ones."""
    shipped = json.loads(path.read_text())
    cells = [c for c in shipped["cells"] if c["cell_type"] == "code"]
    fresh = [c for c in executed[path.name]["cells"] if c["cell_type"] == "code"]
    assert [bool(c["outputs"]) for c in cells] == \
        [bool(c["outputs"]) for c in fresh], "run tools/run_notebooks.py"
    assert any("image/png" in out.get("data", {})
               for c in cells for out in c["outputs"])
    for old, new in zip(printed(shipped), printed(executed[path.name])):
        old_numbers = [float(x) for x in NUMBER.findall(old)]
        new_numbers = [float(x) for x in NUMBER.findall(new)]
        assert NUMBER.sub("#", old) == NUMBER.sub("#", new)
        assert np.allclose(new_numbers, old_numbers, rtol=1e-3, atol=1e-3)


def test_notebook_default_blade_physics(executed):
    text = "".join(printed(executed["01_default_blade.ipynb"]))
    # the default blade at nominal speed, 8 deg, in vacuo: the Bo105's
    # soft-in-plane lag mode below flap1, at the published values the
    # blade is tuned to at zero collective (lag1 0.67, flap1 1.12,
    # torsion1 3.50/rev, docs/references.md; tuned to 1e-5); at 8 deg the
    # collective's flap-lag coupling moves lag1 by -0.3 %, flap1 by +0.1 %
    # (printed 0.668, 1.121, 3.502): held to 0.5 %
    nu = {m: float(re.search(m + r"\s+(\S+)/rev", text).group(1))
          for m in ("lag1", "flap1", "torsion1")}
    assert [nu["lag1"], nu["flap1"], nu["torsion1"]] == pytest.approx(
        [0.67, 1.12, 3.50], rel=5e-3)


def test_notebook_release_and_study_physics(executed):
    release, study, report = printed(executed["02_release_and_study.ipynb"])[1:]
    # the energy balance closes (the release test's own check is 2 %)
    residual = float(re.search(r"balance residual (\S+)%", release).group(1))
    assert abs(residual) < 1.0
    log_dec, fit = map(float, re.search(r"log dec\) (\S+), fit zeta (\S+)",
                                        release).groups())
    assert fit == pytest.approx(log_dec, rel=0.05)
    rows = [line.split() for line in study.splitlines()]
    assert len(rows) == 6 and all(row[2] == "ok" for row in rows)
    from rotorlag.report.findings import FINDINGS
    assert len(report.splitlines()) == len(FINDINGS)


def test_notebook_backbone_physics(executed):
    """Notebook 03: the backbone against the first four cycles of the
    150 N release (docs/backbone.md: 2 % frequency, 20 % damping while the
    joint slides over most of the cycle); sliders stick less of the cycle
    as the amplitude grows."""
    backbone_text, comparison = printed(executed["03_backbone.ipynb"])[:2]
    stuck = [float(x) for x in re.findall(r"stuck (\S+) of the cycle",
                                          backbone_text)]
    assert stuck[0] == 1.0 and all(np.diff(stuck) < 0)
    rows = re.findall(r"release (\S+) Hz, zeta (\S+); backbone (\S+) Hz, "
                      r"zeta (\S+)", comparison)
    assert len(rows) == 4
    for f_rel, z_rel, f_bb, z_bb in (map(float, r) for r in rows):
        assert f_bb == pytest.approx(f_rel, rel=0.02)
        assert z_bb == pytest.approx(z_rel, rel=0.2)


def test_notebook_own_rotor_physics(executed):
    """Notebook 04: a blade of the user's own making reads, converges with
    elements in its first modes (lag1 and flap1 within 0.3 % from 18 to 36
    elements) and runs the friction configuration's release test with a
    closed energy balance (< 1 %)."""
    text = "".join(printed(executed["04_own_rotor.ipynb"]))
    by_count = {int(n): dict(re.findall(r"(\w+\d) (\d\.\d+)", rest))
                for n, rest in re.findall(r"(\d+) elements: (.*)", text)}
    for mode in ("lag1", "flap1"):
        assert float(by_count[36][mode]) == pytest.approx(
            float(by_count[18][mode]), rel=3e-3)
    assert float(by_count[36]["lag1"]) < float(by_count[36]["flap1"])
    residual = float(re.search(r"balance residual (\S+)%", text).group(1))
    assert abs(residual) < 1.0
    lag = float(re.search(r"lag (\S+)/rev", text).group(1))
    # the joint softens it: 0.4845/rev against the clamped 0.588
    # (REGRESSION PIN, measured at 1e3359d, to the printed digit)
    assert lag < float(by_count[36]["lag1"])
    assert lag == pytest.approx(0.4845, abs=1e-4)


def test_notebook_root_attachment_physics(executed):
    """Notebook 05: the component test's loop areas equal the sliders'
    work (1 %: the loop is closed, the spring stores and returns) and grow
    with amplitude; the calibration fits its data (R^2 > 0.999) and the
    file it writes is a configurations file the package reads."""
    text = "".join(printed(executed["05_root_attachment.ipynb"]))
    loops = [tuple(map(float, m)) for m in re.findall(
        r"loop area (\S+) J, friction work (\S+) J", text)]
    assert len(loops) == 3
    for area, work in loops:
        assert area == pytest.approx(work, rel=0.01)
    assert loops[0][0] < loops[1][0] < loops[2][0]
    r2 = [float(x) for x in re.findall(r"R\^2 ([0-9.]+)", text)]
    assert min(r2) > 0.999
    assert "'Mod'" in text


def test_notebook_release_end_to_end_physics(executed):
    """Notebook 06: the estimators agree (fit and pencil with the FFT
    within 1 %, damping within 10 %), the frictional joint oscillates below
    the locked linearization, and energy is accounted for: what the decay
    dissipated is the energy stored at the release (the work of the force
    less the sliders' loading work) within 5 % (the motion left when the
    record stops holds about 1 %), with a balance residual below 1 %."""
    text = "".join(printed(executed["06_release_end_to_end.ipynb"]))
    est = {name: tuple(map(float, m)) for name, *m in re.findall(
        r"(FFT \+ log decrement|damped-sine fit|matrix pencil|linearized "
        r"\(locked\))\s+(\S+) Hz, zeta (\S+)", text)}
    fft = est["FFT + log decrement"]
    for name in ("damped-sine fit", "matrix pencil"):
        assert est[name][0] == pytest.approx(fft[0], rel=0.01)
        assert est[name][1] == pytest.approx(fft[1], rel=0.1)
    assert fft[0] < est["linearized (locked)"][0]
    initial, loading = map(float, re.search(
        r"initial energy .* (\S+) J, of it (\S+) J", text).groups())
    dissipated = sum(float(v) for v in re.findall(
        r"'\w+': (\S+?)[,}]", re.search(r"dissipated \[J\]: (\{.*\})",
                                         text).group(1)))
    assert dissipated == pytest.approx(initial - loading, rel=0.05)
    residual = float(re.search(r"balance residual (\S+)%", text).group(1))
    assert abs(residual) < 1.0


def test_notebook_study_and_report_physics(executed):
    """Notebook 07: every point ok, a rerun computes nothing, the point
    with too large a force is recorded as failed while the other runs;
    Mod's friction work until decay falls with collective at 150 N and is
    lower at 1000 N at 8 and 14 deg (the paper's Fig. 21 trends); verdicts
    counted."""
    study, summary, rerun, report = printed(
        executed["07_study_and_report.ipynb"])
    assert study.startswith("18 points, 18 ok")
    assert "computed 0 reused 18" in rerun
    assert re.search(r"150\.0 ok", rerun) and \
        re.search(r"12000\.0 failed InputError", rerun)
    decay = {}
    for line in summary.splitlines()[1:]:
        cols = line.split()
        if cols[0] == "Mod":
            decay[(float(cols[1]), float(cols[2]))] = float(cols[7])
    assert decay[(8, 150)] > decay[(14, 150)] > decay[(20, 150)]
    # lower at 1000 N where the default's share falls with force (up to 16
    # deg; at 17-20 deg it does not, finding 29 partly: docs/attachment.md)
    assert all(decay[(c, 1000)] < decay[(c, 150)] for c in (8, 14))
    counts = ast.literal_eval(report.splitlines()[0])
    from rotorlag.report.findings import FINDINGS
    assert sum(counts.values()) == len(FINDINGS)


def test_notebook_ground_resonance_physics(executed):
    """Notebook 08: the classical rotor's zone edges equal Coleman and
    Feingold's closed form (5 printed digits), Deutsch's damping product
    separates growth from decay, and the default rotor's Lin is unstable
    around the skid gear's coincidences near its nominal speed."""
    text = "".join(printed(executed["08_ground_resonance.ipynb"]))
    for side in ("lower", "upper"):
        exact, ours = map(float, re.search(
            side + r" edge: closed form (\S+) rad/s, rotorlag (\S+) rad/s",
            text).groups())
        assert ours == pytest.approx(exact, rel=1e-6)
    low, high = (float(x) for x in re.findall(
        r"Deutsch's \d+ N m s/rad: largest real part (\S+) 1/s", text))
    assert low > 0 > high
    lo, hi = map(float, re.search(r"Lin\s+.*unstable (\S+)-(\S+) rad/s",
                                  text).groups())
    assert lo < 44.4 < hi


def test_notebook_limit_cycles_physics(executed):
    """Notebook 09: at 36 rad/s the map has a stable cycle near 0.0117 deg
    in the body x mode and an unstable one above it; the time domain
    started at 1.5 times the stable one ends within 15 % of it, at 0.7
    times the unstable one below half of it, at 1.3 times above 1.5 times
    it (as tests/test_limit_cycle.py)."""
    text = "".join(printed(executed["09_limit_cycles.ipynb"]))
    cycle = {kind: float(re.search(r"36\.0 rad/s: " + kind +
                                   r"\s+cycle at (\S+) deg", text).group(1))
             for kind in ("stable", "unstable")}
    assert cycle["stable"] == pytest.approx(0.01168, rel=0.01)
    ends = {(float(f), kind): float(end) for f, kind, end in re.findall(
        r"from (\S+) x the (\w+) cycle.*?(\S+) deg per second", text)}
    assert ends[1.5, "stable"] == pytest.approx(cycle["stable"], rel=0.15)
    assert ends[0.7, "unstable"] < 0.5 * cycle["unstable"]
    assert ends[1.3, "unstable"] > 1.5 * cycle["unstable"]
