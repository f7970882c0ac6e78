"""The study report: the findings' verdicts on synthetic study rows built
to satisfy or to violate each finding, figures and the comparison file."""
import numpy as np

from rotorlag.report import Curves, comparison_markdown, findings, \
    write_report

COLLECTIVES = np.arange(8.0, 21.0)


def paper_like():
    """Rows shaped like the paper's Figs. 19-21: Lin highest and falling,
    Mod = Lin2 with a dip at 12-15 deg, ModLinStiff = Mod there,
    ModNoFrict below Mod at 150 N and equal at 1000 N, damping Mod = 4x
    Lin at 8 deg, ModLinStiff highest, ModNoFrict lowest, Lin above the
    friction models from 16 deg, friction share 0.85 falling."""
    rows = []
    c = COLLECTIVES
    dip = np.where((c >= 12) & (c <= 15), -0.015, 0.0)
    for force in (150.0, 1000.0):
        small = force == 150.0
        freq = {"Lin": 0.66 - 0.004 * (c - 8),
                "Lin2": 0.59 - 0.002 * (c - 8),
                "Mod": (0.59 - 0.002 * (c - 8)) * (1 + (dip if small else 0)),
                "ModNoFrict": (0.59 - 0.002 * (c - 8)) * (0.9 if small
                                                          else 1.0)}
        freq["ModLinStiff"] = np.where((c >= 12) & (c <= 15), freq["Mod"],
                                       freq["Mod"] * 0.97)
        lin_zeta = 0.005 + 0.004 * (c - 8)
        zeta = {"Lin": lin_zeta, "Lin2": 0.8 * lin_zeta,
                "Mod": np.where(c < 16, 0.02, 0.6 * lin_zeta),
                "ModNoFrict": 0.5 * lin_zeta}
        # highest below 16 deg, Lin above it beyond
        zeta["ModLinStiff"] = np.where(c < 16, np.maximum(zeta["Mod"],
                                                          lin_zeta),
                                       zeta["Mod"]) + 0.001
        for name in freq:
            for i, deg in enumerate(c):
                has_friction = name in ("Mod", "ModLinStiff")
                share = (0.85 - 0.02 * max(deg - 14, 0)) * (1 if small
                                                             else 0.5)
                rows.append({
                    "config": name, "collective_deg": deg, "force_n": force,
                    "status": "ok", "frequency_hz": freq[name][i] * 7.07,
                    "frequency_per_rev": freq[name][i],
                    "fit_frequency_hz": freq[name][i] * 7.07,
                    "damping_ratio": zeta[name][i],
                    "fit_damping_ratio": zeta[name][i],
                    "friction_work_ratio": share if has_friction else 0.0,
                    "friction_share_of_dissipation":
                        share if has_friction else 0.0})
    return rows


def verdicts(rows, table1=None):
    return {f["finding"].split(" (")[0].split(",")[0]: f["verdict"]
            for f in findings(Curves(rows), table1)}


TABLE1 = [{"collective_deg": d, "sweep_angle_deg": 0.0,
           "free": {"tip_flap_per_lag": -0.02 * d / 8},
           "locked": {"tip_flap_per_lag": -0.04 * d / 8}} for d in (8, 20)]


def test_paper_like_rows_reproduce_every_finding():
    v = verdicts(paper_like(), TABLE1)
    assert len(v) == 10
    assert set(v.values()) == {"reproduced"}, v


def test_violations_are_detected():
    rows = paper_like()
    for r in rows:
        if r["config"] == "Lin":            # Lin now the lowest frequency
            r["fit_frequency_hz"] *= 0.5
        if r["config"] == "Mod" and r["force_n"] == 150.0:
            r["friction_work_ratio"] = 0.25 - 0.005 * (r["collective_deg"] - 8)
    swapped = [{**t, "free": t["locked"], "locked": t["free"]}
               for t in TABLE1]
    v = verdicts(rows, swapped)
    first = next(k for k in v if k.startswith("Lin has"))
    assert v[first] == "partly"                      # still falling
    share = next(k for k in v if k.startswith("Friction takes"))
    assert v[share] == "partly"                      # trends, not level
    joint = next(k for k in v if k.startswith("The joint"))
    assert v[joint] == "not reproduced"


def test_missing_points_are_not_evaluated():
    rows = [r for r in paper_like() if r["config"] != "ModLinStiff"
            and r["force_n"] == 150.0]
    v = verdicts(rows)
    assert v["ModLinStiff has the highest damping"] == "not evaluated"
    assert v["The joint reduces the flap-lag coupling of the fundamental "
             "lag mode"] == "not evaluated"
    assert verdicts([])                              # nothing to plot: ok


def test_failed_points_are_left_out(tmp_path):
    rows = paper_like()
    rows.append({"config": "Mod", "collective_deg": 21.0, "force_n": 150.0,
                 "status": "failed", "error": "SolverError"})
    paths = write_report(tmp_path, rows)
    text = paths["comparison"].read_text()
    assert text.count("## ") == 10 and "reproduced" in text
    for key in ("fig19", "fig20", "fig21"):
        assert paths[key].stat().st_size > 1000
    assert "Table 1" in comparison_markdown(findings(Curves(rows)), [
        {**t, "sweep_angle_deg": 0.5} for t in TABLE1])
