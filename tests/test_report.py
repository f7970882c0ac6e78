"""The study report: every finding of rotorlag.report.findings judged on
synthetic study rows built to satisfy all of them (shaped like the paper's
Figs. 16-21 and Table 1), and for each finding rows that break it; missing
points; the estimators judged apart; figures and the comparison file."""
import copy

import numpy as np
import pytest

from rotorlag.report.findings import (FINDINGS, NOT_EVALUATED, PAPER_TABLE_1,
                                      NOT, PARTLY, REPRODUCED, Extras,
                                      judge)
from rotorlag.report.writers import comparison_markdown, write_report

COLLECTIVES = np.arange(8.0, 21.0)
WINDOW = (COLLECTIVES >= 12) & (COLLECTIVES <= 15)


def paper_like():
    """Rows shaped like the paper's Figs. 19-21 (per rev, damping ratio,
    friction ratio) that satisfy every finding."""
    c = COLLECTIVES
    lin = 0.66 - 0.004 * (c - 8)
    lin2 = 0.59 - 0.0015 * (c - 8)
    mod = {150.0: lin2 * np.where(WINDOW, 0.97, 1.0), 1000.0: lin2 * 0.95}
    freq = {f: {"Lin": lin, "Lin2": lin2, "Mod": mod[f],
                "ModNoFrict": mod[f] * (0.9 if f == 150.0 else 1.005),
                "ModLinStiff": (np.where(WINDOW, mod[f], 0.97 * mod[f])
                                if f == 150.0 else 0.9 * mod[f])}
            for f in mod}
    z_lin = 0.005 + 0.004 * (c - 8)
    z_lin2 = z_lin * (0.9 - 0.2 * (c - 8) / 12)
    z_mod = {150.0: 0.02 + 0.0015 * (c - 8) + np.where(WINDOW, 0.004, 0.0),
             1000.0: 0.012 + 0.0025 * (c - 8)}
    zeta = {f: {"Lin": z_lin, "Lin2": z_lin2, "Mod": z_mod[f],
                "ModNoFrict": 0.5 * z_lin2,
                "ModLinStiff": z_mod[f] * (np.where(c < 16, np.where(
                    WINDOW, 1.05, 1.3), 1.05) if f == 150.0 else 1.05)}
            for f in z_mod}
    share150 = np.where(c <= 11, 0.85, np.where(WINDOW, 0.87,
                                                0.85 - 0.1 * (c - 15)))
    share = {150.0: share150, 1000.0: 0.6 * share150}
    rows = []
    for force in (150.0, 1000.0):
        for name in freq[force]:
            friction = name in ("Mod", "ModLinStiff")
            for i, deg in enumerate(c):
                f, z = freq[force][name][i], zeta[force][name][i]
                rows.append({
                    "config": name, "collective_deg": deg, "force_n": force,
                    "status": "ok", "frequency_hz": f * 7.07,
                    "frequency_per_rev": f, "fit_frequency_hz": f * 7.07,
                    "damping_ratio": z, "fit_damping_ratio": z,
                    "friction_work_ratio":
                        0.8 * share[force][i] if friction else 0.0,
                    "friction_work_ratio_decay":
                        share[force][i] if friction else None,
                    "sticking_share": 0.2 if friction else None})
    return rows


def extras():
    table1 = [{"collective_deg": d, "sweep_angle_deg": a,
               "free": {"tip_flap_per_lag": -0.02 * d / 8},
               "locked": {"tip_flap_per_lag": -0.04 * d / 8}}
              for d, a in PAPER_TABLE_1.items()]
    trajectories = {
        "fig17": {"stuck_after_periods": 4.0, "slope_sliding": -0.03,
                  "slope_stuck": -0.05, "sticking_share": 0.3,
                  "slope_window": -0.03},
        "fig18_small": {"sticking_share": 0.2, "slope_window": -0.05},
        "fig18_large": {"sticking_share": 0.02, "slope_window": -0.045,
                        "soft_share": 0.2, "beyond_soft_low": True,
                        "beyond_soft_high": True, "angle_min_deg": -0.8,
                        "angle_max_deg": 0.8, "soft_low_deg": -0.6,
                        "soft_high_deg": 0.6}}
    return Extras(table1=table1, trajectories=trajectories)


def verdicts(rows, more=None):
    return {item["key"]: item for item in judge(rows, more)}


def _set(rows, config, force, key, value, where=lambda c: True):
    """Set ``key`` of the rows of ``config`` at ``force`` (None: both) and
    the collectives ``where`` accepts to ``value`` (or ``value(row)``)."""
    for r in rows:
        if r["config"] == config and (force is None or r["force_n"] == force) \
                and where(r["collective_deg"]):
            r[key] = value(r) if callable(value) else value


def _scale(rows, config, force, key, factor, where=lambda c: True):
    _set(rows, config, force, key, lambda r: r[key] * factor, where)


def _both(rows, config, force, kind, factor, where=lambda c: True):
    """Scale a frequency or damping in the fit's and the paper's columns."""
    keys = {"f": ("fit_frequency_hz", "frequency_hz", "frequency_per_rev"),
            "z": ("fit_damping_ratio", "damping_ratio")}[kind]
    for key in keys:
        _scale(rows, config, force, key, factor, where)


def inside(c):
    return 12 <= c <= 15


#: For each finding, a change of the paper-like data that breaks it.
BREAK = {
    "table_1": lambda rows, ex: ex.table1[1].update(sweep_angle_deg=0.3),
    "joint_reduces_coupling": lambda rows, ex: [
        t.update(free=t["locked"], locked=t["free"]) for t in ex.table1],
    "fig17_sticking": lambda rows, ex: ex.trajectories["fig17"].update(
        stuck_after_periods=None, slope_stuck=None),
    "fig18_sticking_phases": lambda rows, ex: (
        ex.trajectories["fig18_small"].update(sticking_share=0.9),
        ex.trajectories["fig18_large"].update(sticking_share=0.5)),
    "fig18_soft_crossing": lambda rows, ex: ex.trajectories[
        "fig18_large"].update(beyond_soft_low=False, beyond_soft_high=False,
                              soft_share=1.0),
    "sticking_local": lambda rows, ex: _set(rows, "Mod", None,
                                            "sticking_share", 0.9),
    "lin_highest": lambda rows, ex: _both(rows, "Lin", 150.0, "f", 0.8),
    "lin2_below_lin": lambda rows, ex: _both(rows, "Lin2", 150.0, "f", 1.2),
    "mod_near_lin2": lambda rows, ex: _both(rows, "Mod", 150.0, "f", 1.1),
    "mod_dip": lambda rows, ex: _both(rows, "Mod", 150.0, "f", 1.04, inside),
    "linstiff_equals_mod": lambda rows, ex: _both(rows, "ModLinStiff", 150.0,
                                                  "f", 0.9, inside),
    "nofrict_below_small": lambda rows, ex: _both(rows, "ModNoFrict", 150.0,
                                                  "f", 1.2),
    "nofrict_equal_large": lambda rows, ex: _both(rows, "ModNoFrict", 1000.0,
                                                  "f", 0.9),
    "linear_amplitude_independent": lambda rows, ex: _both(
        rows, "Lin2", 1000.0, "f", 0.97),
    "friction_lower_at_large": lambda rows, ex: _both(rows, "Mod", 1000.0,
                                                      "f", 1.1),
    "no_dip_large": lambda rows, ex: _both(rows, "Mod", 1000.0, "f", 0.95,
                                           inside),
    "mod_four_lin": lambda rows, ex: _both(rows, "Mod", 150.0, "z", 0.4),
    "linstiff_highest": lambda rows, ex: _both(rows, "ModLinStiff", 150.0,
                                               "z", 0.5),
    "linstiff_damps_like_mod_window": lambda rows, ex: _both(
        rows, "ModLinStiff", 150.0, "z", 1.5, inside),
    "friction_advantage_kept": lambda rows, ex: _both(rows, "Lin2", 150.0,
                                                      "z", 3.0),
    "advantage_weaker_large": lambda rows, ex: _both(rows, "Mod", 1000.0,
                                                     "z", 3.0),
    "friction_models_alike_large": lambda rows, ex: _both(
        rows, "ModLinStiff", 1000.0, "z", 2.0),
    "lin_lin2_damping": lambda rows, ex: _both(rows, "Lin2", 150.0, "z", 0.5),
    "lin_above_friction_high": lambda rows, ex: _both(rows, "Lin", 150.0,
                                                      "z", 0.5),
    "nofrict_lowest": lambda rows, ex: _both(rows, "ModNoFrict", None, "z",
                                             4.0),
    "friction_damps_large": lambda rows, ex: _both(rows, "ModNoFrict",
                                                   1000.0, "z", 10.0),
    "share_level": lambda rows, ex: _scale(rows, "Mod", 150.0,
                                           "friction_work_ratio_decay", 0.4),
    "share_falls_with_collective": lambda rows, ex: _set(
        rows, "Mod", 150.0, "friction_work_ratio_decay", 0.85),
    "share_lower_large": lambda rows, ex: _scale(
        rows, "Mod", 1000.0, "friction_work_ratio_decay", 1.8),
    "bump_in_window": lambda rows, ex: (
        _both(rows, "Mod", 150.0, "z", 0.8, inside),
        _scale(rows, "Mod", 150.0, "friction_work_ratio_decay", 0.7,
               inside)),
    "share_range": lambda rows, ex: _set(rows, "Mod", None,
                                         "friction_work_ratio_decay", 0.5),
}


def test_paper_like_data_reproduce_every_finding():
    v = verdicts(paper_like(), extras())
    assert set(v) == {f.key for f in FINDINGS} == set(BREAK)
    assert {k: item["verdict"] for k, item in v.items()} == \
        {k: REPRODUCED for k in v}
    assert all(item["agree"] for item in v.values())


@pytest.mark.parametrize("key", sorted(BREAK))
def test_each_finding_fails_on_data_that_break_it(key):
    rows, more = paper_like(), extras()
    BREAK[key](rows, more)
    item = verdicts(rows, more)[key]
    assert item["verdict"] != REPRODUCED, item
    for verdict, _ in item.get("estimators", {}).values():
        assert verdict != REPRODUCED


def test_estimators_are_judged_apart():
    # only the paper's log decrement breaks "Mod about 4x Lin": the fit
    # reproduces it, the finding says the estimators differ
    rows = paper_like()
    _scale(rows, "Mod", 150.0, "damping_ratio", 0.4)
    item = verdicts(rows, extras())["mod_four_lin"]
    assert item["verdict"] == REPRODUCED and not item["agree"]
    assert item["estimators"]["FFT / log decrement"][0] != REPRODUCED
    text = comparison_markdown([item])
    assert "(the estimators differ)" in text
    assert "FFT / log decrement: not reproduced" in text


def test_a_rise_outside_the_window_is_no_depression():
    # Mod flat against Lin2 from 8 to 18 deg (no dip inside 12-15) but 3-7 %
    # stiffer at 19-20 deg: the mean of all outside collectives lies above
    # the window, yet the window is not below its neighbours, so the
    # depression is not reproduced (the old criterion, inside against the
    # mean outside, called it reproduced; the shipped "wide" set has this
    # shape)
    rows = paper_like()
    _both(rows, "Mod", 150.0, "f", 1 / 0.97, inside)   # undo the dip
    _both(rows, "Mod", 150.0, "f", 1.03, lambda c: c == 19)
    _both(rows, "Mod", 150.0, "f", 1.07, lambda c: c == 20)
    item = verdicts(rows, extras())["mod_dip"]
    assert item["verdict"] == PARTLY, item


def test_far_more_than_four_times_is_not_about_four():
    # "about four times Lin's": 33x (the default study at 8 deg, where Lin
    # is near zero thrust) is not reproduced, 7x partly, 4x reproduced
    for factor, expected in ((33 / 4, NOT), (7 / 4, PARTLY), (1.0,
                                                             REPRODUCED)):
        rows = paper_like()
        _both(rows, "Mod", 150.0, "z", factor)
        assert verdicts(rows, extras())["mod_four_lin"]["verdict"] == \
            expected, factor


def test_a_smooth_trend_is_no_confined_increase():
    # Mod's damping rising and its friction share falling smoothly and
    # concavely over the whole range, with a drop at the last collective
    # (the default study's shape): above the straight line through the
    # outside values inside the window, but not above the local trend, so
    # no confined increase (the old criterion, the straight line through all
    # outside values, called it reproduced)
    rows = paper_like()
    c = np.array(COLLECTIVES)
    zeta = 0.03 + 0.0022 * (c - 8) - 0.00006 * (c - 8)**2
    zeta[-1] -= 0.007
    share = 0.83 - 0.02 * (c - 8) - 0.0006 * (c - 8)**2
    for r in rows:
        if r["config"] == "Mod" and r["force_n"] == 150.0:
            i = int(np.flatnonzero(c == r["collective_deg"])[0])
            r["damping_ratio"] = r["fit_damping_ratio"] = zeta[i]
            r["friction_work_ratio_decay"] = share[i]
    item = verdicts(rows, extras())["bump_in_window"]
    assert item["verdict"] == NOT, item


def test_friction_ratio_until_decay_is_judged_not_the_window():
    # the window ratio alone (no record until decay) is used only where the
    # decay is missing; the decay ratio decides when it is there
    rows = paper_like()
    _set(rows, "Mod", 150.0, "friction_work_ratio", 0.2)
    assert verdicts(rows, extras())["share_level"]["verdict"] == REPRODUCED
    _set(rows, "Mod", 150.0, "friction_work_ratio_decay", None)
    assert verdicts(rows, extras())["share_level"]["verdict"] != REPRODUCED


def test_missing_points_are_not_evaluated():
    v = verdicts([])
    assert {item["verdict"] for item in v.values()} == {NOT_EVALUATED}
    rows = [r for r in paper_like() if r["config"] != "ModLinStiff"
            and r["force_n"] == 150.0]
    v = verdicts(rows)
    assert v["linstiff_highest"]["verdict"] == NOT_EVALUATED
    assert v["nofrict_equal_large"]["verdict"] == NOT_EVALUATED
    assert v["joint_reduces_coupling"]["verdict"] == NOT_EVALUATED
    assert v["lin_highest"]["verdict"] == REPRODUCED
    # a dip needs two collectives inside the window and two outside
    few = [r for r in paper_like() if r["collective_deg"] in (8.0, 14.0,
                                                              20.0)]
    assert verdicts(few)["mod_dip"]["verdict"] == NOT_EVALUATED


def test_report_files_and_failed_points(tmp_path):
    rows = copy.deepcopy(paper_like())
    rows.append({"config": "Mod", "collective_deg": 21.0, "force_n": 150.0,
                 "status": "failed", "error": "SolverError"})
    paths = write_report(tmp_path, rows, settings={"steps_per_period": 200,
                                                   "trim_state": "relaxed"})
    text = paths["comparison"].read_text()
    assert text.count("\n## ") == len(FINDINGS)
    assert "steps_per_period = 200" in text and "trim_state = relaxed" in text
    assert "21 deg" not in text                   # the failed point is out
    for key in ("fig19", "fig20", "fig21"):
        assert paths[key].stat().st_size > 1000
    ex = extras()
    assert "Table 1" in comparison_markdown(judge(rows, ex), ex.table1)
