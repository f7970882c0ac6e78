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
             1000.0: 0.012 + 0.0012 * (c - 8)}
    zeta = {f: {"Lin": z_lin, "Lin2": z_lin2, "Mod": z_mod[f],
                "ModNoFrict": 0.5 * z_lin2,
                "ModLinStiff": z_mod[f] * (np.where(c < 16, np.where(
                    WINDOW, 1.05, 1.3), 1.05) if f == 150.0 else 1.05)}
            for f in z_mod}
    share150 = np.where(c <= 11, 0.85, np.where(WINDOW, 0.87,
                                                0.85 - 0.1 * (c - 15)))
    share = {150.0: share150, 1000.0: 0.8 * share150}
    # the joint's rotation grows by 2 where the tip's lead grows by 6.67
    joint = {150.0: 0.5, 1000.0: 1.0}
    tip = {150.0: 0.03, 1000.0: 0.2}
    rows = []
    for force in (150.0, 1000.0):
        for name in freq[force]:
            friction = name in ("Mod", "ModLinStiff")
            for i, deg in enumerate(c):
                f, z = freq[force][name][i], zeta[force][name][i]
                soft = 0.7 if force == 150.0 and WINDOW[i] else 0.3
                rows.append({
                    "config": name, "collective_deg": deg, "force_n": force,
                    "status": "ok", "frequency_hz": f * 7.07,
                    "frequency_per_rev": f, "fit_frequency_hz": f * 7.07,
                    "damping_ratio": z, "fit_damping_ratio": z,
                    "friction_work_ratio":
                        0.8 * share[force][i] if friction else 0.0,
                    "friction_work_ratio_decay":
                        share[force][i] if friction else None,
                    "tip_lead_range_m": tip[force],
                    "joint_range_deg": joint[force] if "Mod" in name
                    else None,
                    "soft_share": soft if "Mod" in name else None,
                    "sticking_share": 0.2 if friction else None})
    return rows + force_sweep(rows)


#: The force sweep's collectives and its forces between the two.
SWEEP_COLLECTIVES, SWEEP_FORCES = (9.0, 13.0, 17.0), (300.0, 500.0, 700.0)
NUMBERS = ("frequency_hz", "frequency_per_rev", "fit_frequency_hz",
           "damping_ratio", "fit_damping_ratio", "friction_work_ratio",
           "friction_work_ratio_decay", "tip_lead_range_m",
           "joint_range_deg", "soft_share", "sticking_share")


def force_sweep(rows):
    """Rows at the forces between 150 and 1000 N at the sweep's
    collectives, every number interpolated linearly in force (so every
    trend from the small to the large force is monotone)."""
    at = {(r["config"], r["collective_deg"], r["force_n"]): r for r in rows}
    out = []
    for (name, deg, force), small in at.items():
        if force != 150.0 or deg not in SWEEP_COLLECTIVES:
            continue
        large = at[(name, deg, 1000.0)]
        for f in SWEEP_FORCES:
            w = (f - 150.0) / 850.0
            row = dict(small, force_n=f)
            for key in NUMBERS:
                if small.get(key) is not None:
                    row[key] = (1 - w) * small[key] + w * large[key]
            out.append(row)
    return out


def _sweep_set(rows, config, key, values, collectives=SWEEP_COLLECTIVES):
    """Set ``key`` of ``config`` over the forces 150, 300, 500, 700, 1000 N
    to ``values`` at every sweep collective (or at ``collectives``)."""
    forces = (150.0,) + SWEEP_FORCES + (1000.0,)
    for f, v in zip(forces, values):
        _set(rows, config, f, key, v, lambda c: c in collectives)


def extras():
    table1 = [{"collective_deg": d, "sweep_angle_deg": a,
               "free": {"tip_flap_per_lag": -0.02 * d / 8},
               "locked": {"tip_flap_per_lag": -0.04 * d / 8}}
              for d, a in PAPER_TABLE_1.items()]
    trajectories = {
        "fig17": {"stuck_after_periods": 4.0, "slope_sliding": -0.03,
                  "slope_stuck": -0.05, "sticking_share": 0.3,
                  "slope_window": -0.03},
        "fig18_small": {"sticking_share": 0.2, "slope_window": -0.05,
                        "longest_stuck_periods": 0.1},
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
    # the mechanism: the joint growing with the tip, the spring stiff in the
    # window, the trends over force reversed (the default study's shapes,
    # issue 21: damping and share peaking near 300-500 N, the frequency
    # rising once the stiff side takes over)
    "joint_growth_below_tip": lambda rows, ex: _set(
        rows, "Mod", 1000.0, "joint_range_deg", 0.5 * 6.67),
    "soft_regime_in_window": lambda rows, ex: _set(rows, "Mod", 150.0,
                                                   "soft_share", 0.3),
    "sweep_share_falls": lambda rows, ex: _sweep_set(
        rows, "Mod", "friction_work_ratio_decay",
        (0.79, 0.79, 0.80, 0.78, 0.76)),
    "sweep_advantage_weakens": lambda rows, ex: [
        _sweep_set(rows, n, k, (0.042, 0.071, 0.051, 0.040, 0.026))
        for n in ("Mod", "ModLinStiff")
        for k in ("fit_damping_ratio", "damping_ratio")],
    "sweep_frequency_falls": lambda rows, ex: [
        _sweep_set(rows, n, k, tuple(7.07 * v for v in
                                     (0.47, 0.48, 0.50, 0.53, 0.56))
                   if k.endswith("hz") else (0.47, 0.48, 0.50, 0.53, 0.56))
        for n in ("Mod", "ModLinStiff")
        for k in ("fit_frequency_hz", "frequency_hz", "frequency_per_rev")],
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
    for key in ("fig19", "fig20", "fig21", "force_sweep"):
        assert paths[key].stat().st_size > 1000
    # without the sweep's forces there is no sweep figure
    plain = [r for r in rows if r["force_n"] in (150.0, 1000.0)]
    assert "force_sweep" not in write_report(tmp_path / "plain", plain)
    ex = extras()
    assert "Table 1" in comparison_markdown(judge(rows, ex), ex.table1)


# -- the criteria made as strict as the sentences they judge (issue 21) ------

def test_lowest_damping_needs_both_estimators():
    # "ModNoFrict lowest": the fit says so, the paper's log decrement does
    # not (the default study: 46 % / 0 % of collectives); the verdict is
    # the worse of the two
    rows = paper_like()
    _scale(rows, "ModNoFrict", None, "damping_ratio", 4.0)
    item = verdicts(rows, extras())["nofrict_lowest"]
    assert item["estimators"]["fit"][0] == REPRODUCED
    assert item["verdict"] == NOT, item


def _mod_share(rows, values_by_collective):
    for r in rows:
        if r["config"] == "Mod" and r["force_n"] == 150.0:
            r["friction_work_ratio_decay"] = values_by_collective(
                r["collective_deg"])


def test_a_steady_fall_is_no_plateau():
    # the default study's shape: 0.80 at 8 deg falling 0.02 a degree to
    # 0.68 at 14, then 0.04 a degree to 0.44 at 20: the drop below 0.6 of
    # the 8-14 deg mean is there, the level "between 80 and 90 %" is not
    rows = paper_like()
    _mod_share(rows, lambda c: 0.80 - 0.02 * (c - 8) if c <= 14
               else 0.68 - 0.04 * (c - 14))
    assert verdicts(rows, extras())["share_falls_with_collective"][
        "verdict"] == PARTLY


def test_a_monotone_fall_has_no_local_maximum():
    # the reviewer's half-degree reading of the default: 0.760, 0.747, ...
    # falling through the window; no increase, however the chord is drawn
    rows = paper_like()
    _mod_share(rows, lambda c: 0.79 - 0.026 * (c - 8) - 0.001 * (c - 8)**2)
    item = verdicts(rows, extras())["bump_in_window"]
    assert item["verdict"] == PARTLY, item          # the damping's bump only
    assert "friction share -" in item["ours"]


def test_the_range_must_reach_both_ends():
    # 0.44-0.80 (the default study) is not "from 30 % up to 90 %"
    rows = paper_like()
    _set(rows, "Mod", None, "friction_work_ratio_decay",
         lambda r: 0.44 + 0.36 * (20 - r["collective_deg"]) / 12)
    assert verdicts(rows, extras())["share_range"]["verdict"] == NOT
    # one end reached: partly
    _set(rows, "Mod", None, "friction_work_ratio_decay", 0.30,
         lambda c: c == 20)
    assert verdicts(rows, extras())["share_range"]["verdict"] == PARTLY


@pytest.mark.parametrize("share, longest", [(0.55, 0.2), (0.2, 1.5)])
def test_long_sticking_is_no_short_phases(share, longest):
    # stuck in 55 % of the window, or in one phase of 1.5 periods: not the
    # short phases of Fig. 18 a (the other two parts hold: partly)
    ex = extras()
    ex.trajectories["fig18_small"].update(sticking_share=share,
                                          longest_stuck_periods=longest)
    assert verdicts(paper_like(), ex)["fig18_sticking_phases"][
        "verdict"] == PARTLY


def test_the_sweep_needs_two_collectives_of_four_forces():
    rows = [r for r in paper_like() if r["force_n"] in (150.0, 1000.0)]
    v = verdicts(rows, extras())
    for key in ("sweep_share_falls", "sweep_advantage_weakens",
                "sweep_frequency_falls"):
        assert v[key]["verdict"] == NOT_EVALUATED


def test_classes_follow_the_provenance():
    from rotorlag.report.findings import (FITTED, HELD_OUT, IN_SAMPLE,
                                          UNSTATED, class_counts, classify)
    items = judge(paper_like(), extras())
    provenance = {"fitted": ["table_1"], "in_sample": ["paper"]}
    classify(items, provenance)
    by = {i["key"]: i["class"] for i in items}
    assert by["table_1"] == FITTED and by["mod_four_lin"] == IN_SAMPLE
    assert by["joint_growth_below_tip"] == HELD_OUT
    n = class_counts(items)
    assert sum(sum(v.values()) for v in n.values()) == len(FINDINGS)
    assert n[HELD_OUT] == {REPRODUCED: 5}
    assert {i["class"] for i in classify(items)} == {UNSTATED}
    text = comparison_markdown(items, provenance={"summary": "Tuned.",
                                                  **provenance})
    assert "| held-out | 5 | 5 reproduced |" in text
    assert "- class: held-out (mechanism)" in text


def test_shipped_sets_state_their_provenance():
    from rotorlag.inputs.configurations import SHIPPED, load_provenance
    keys = {f.key for f in FINDINGS}
    for name in SHIPPED:
        p = load_provenance(name)
        assert p["summary"] and p["candidates"] >= 1
        assert set(p["fitted"]) <= keys
    assert load_provenance("default")["in_sample"] == ["paper"]


def test_a_bad_provenance_field_is_named(tmp_path):
    from rotorlag.errors import BladeDataError
    from rotorlag.inputs.configurations import load_provenance
    path = tmp_path / "c.toml"
    path.write_text('[provenance]\nsumary = "x"\n')
    with pytest.raises(BladeDataError, match="c.toml: provenance: unknown "
                       "field 'sumary'"):
        load_provenance(path)
    path.write_text('[provenance]\ncandidates = "many"\n')
    with pytest.raises(BladeDataError, match="'candidates' = 'many'"):
        load_provenance(path)


def test_longest_sticking_phase_of_known_flags():
    from rotorlag.report.runs import longest_run
    t = np.arange(10) * 0.1
    flags = [0, 1, 1, 0, 1, 1, 1, 1, 0, 0]
    assert longest_run(flags, t) == pytest.approx(0.4)
    assert longest_run(np.zeros(10), t) == 0.0


def synthetic_release():
    """A release record with known flags (three sliders, samples every
    0.25 s, period 0.5 s, window 5 s = samples 0-20):

    samples  0-7  (t 0-1.75)  no slider stuck
    samples  8-15 (t 2-3.75)  slider 0 stuck only
    samples 16-19 (t 4-4.75)  all stuck
    samples 20-23 (t 5-5.75)  slider 1 stuck only
    samples 24-39 (t 6-9.75)  all stuck (for good)

    The tip's flap is 0.3 x lead up to t = 5.75, -0.5 x lead + 0.01 after;
    the joint angle (i - 10) x 0.002 rad against a soft region of
    -+0.009 rad."""
    import types
    i = np.arange(40)
    t = 0.25 * i
    sticking = np.zeros((40, 3), bool)
    sticking[8:16, 0] = True
    sticking[16:20] = True
    sticking[20:24, 1] = True
    sticking[24:] = True
    lead = 0.01 * np.sin(1.3 * t) + 0.002 * t
    flap = np.where(t <= 5.75, 0.3 * lead, -0.5 * lead + 0.01)
    tip = np.column_stack([np.full(40, 4.9), lead, flap])
    return types.SimpleNamespace(
        time=t, tip=tip, window=5.0, sticking=sticking, joint_times=t,
        joint_angle=(i - 10) * 0.002, period=0.5, decay={"stop": "stuck"},
        soft_region=(-0.009, 0.009))


def test_trajectory_metrics_of_known_flags():
    # "stuck" means all three sliders stuck (Figs. 17-18): by hand, in the
    # window (21 samples) only samples 16-19 are all stuck: share 4/21
    # (any slider stuck would be 13/21), the longest phase 4 x 0.25 s =
    # 2 periods (any: 6.5); the last sample with a slider sliding is
    # t = 5.75 s = 11.5 periods (any: 1.75 s = 3.5 periods)
    from rotorlag.report.runs import trajectory_metrics
    m = trajectory_metrics(synthetic_release())
    assert m["sticking_share"] == pytest.approx(4 / 21, rel=1e-12)
    assert m["longest_stuck_periods"] == pytest.approx(2.0, rel=1e-12)
    assert m["stuck_after_periods"] == pytest.approx(11.5, rel=1e-12)
    assert m["slope_window"] == pytest.approx(0.3, rel=1e-9)
    assert m["slope_sliding"] == pytest.approx(0.3, rel=1e-9)
    assert m["slope_stuck"] == pytest.approx(-0.5, rel=1e-9)
    # joint angles -0.02 ... 0.02 rad in the window, -0.008 ... 0.008
    # inside the soft region: 9 of 21
    assert m["soft_share"] == pytest.approx(9 / 21, rel=1e-12)
    assert m["soft_low_deg"] == pytest.approx(np.degrees(-0.009))
    assert m["soft_high_deg"] == pytest.approx(np.degrees(0.009))
    assert m["beyond_soft_low"] and m["beyond_soft_high"]
    assert m["angle_min_deg"] == pytest.approx(np.degrees(-0.02))
    assert m["angle_max_deg"] == pytest.approx(np.degrees(0.02))


def test_trajectory_metrics_without_a_final_stick():
    # the record ends sliding: no onset of sticking for good, no stuck slope
    from rotorlag.report.runs import trajectory_metrics
    record = synthetic_release()
    record.sticking[-1] = False
    record.decay = None
    m = trajectory_metrics(record)
    assert m["stuck_after_periods"] is None
    assert m["slope_stuck"] is None
    assert m["sticking_share"] == pytest.approx(4 / 21, rel=1e-12)


# -- another rotor is judged against the paper for reference only (issue 22
# item 11) -------------------------------------------------------------------

def test_another_rotor_is_judged_for_reference_only():
    items = judge(paper_like(), extras())
    settings = {"blade_name": "my-seven-metre-rotor", "steps_per_period": 200}
    text = comparison_markdown(copy.deepcopy(items), settings=settings)
    top = text.split("\n## ")[0]
    assert "For reference only: another rotor" in top
    assert "'my-seven-metre-rotor', not the shipped bo105-class rotor" in top
    assert "shown for reference" in top
    headings = [line for line in text.splitlines() if line.startswith("## ")
                and not line.startswith("## Table 1")]
    assert len(headings) == len(items)
    assert all("(for reference)" in h for h in headings)
    # the shipped rotor (and a study without recorded settings) has no caveat
    for plain in ({"blade_name": "bo105-class"}, None, {}):
        text = comparison_markdown(copy.deepcopy(items), settings=plain)
        assert "for reference" not in text.lower()


# -- figures a rotor engineer reads alone (issue 22) -------------------------

def test_figures_name_the_shaft_collective_and_a_quick_grid():
    from rotorlag.plots import pyplot
    from rotorlag.report.figures import (SHARE, plot_damping,
                                         plot_friction)
    from rotorlag.report.findings import StudyCurves
    rows = paper_like()
    full = StudyCurves(rows)
    fig = plot_damping(full)
    assert all(ax.get_xlabel() == "collective pitch at the shaft [deg]"
               for ax in fig.axes)
    assert fig.axes[0].get_ylim() == fig.axes[1].get_ylim()
    assert "grid" not in fig._suptitle.get_text()
    assert any("4x Lin" in t.get_text() for t in fig.axes[0].texts)
    pyplot().close(fig)
    quick = StudyCurves([r for r in rows
                         if float(r["collective_deg"]) in (8.0, 14.0, 20.0)])
    fig = plot_friction(quick)
    ax = fig.axes[0]
    assert "3-collective grid" in ax.get_title() and SHARE in ax.get_title()
    assert SHARE in ax.get_ylabel()
    assert ax.get_legend().get_title().get_text().replace("\n", " ") == SHARE
    assert any("80-90 %" in t.get_text() for t in ax.get_legend().texts)
    pyplot().close(fig)


def test_fig16_and_trajectory_figures_written(tmp_path):
    """Figs. 16-18 from synthetic rows and releases (stuck and sliding
    parts, Table 1 panel) still get written."""
    from types import SimpleNamespace

    from rotorlag.report.figures import plot_fig16, plot_trajectories
    shape = {"r": [0.0, 1.0, 2.0], "flap": [0.0, 0.01, 0.03]}
    rows = [{"collective_deg": c, "sweep_angle_deg": a + 0.01,
             "free": {"shape": shape}, "locked": {"shape": shape}}
            for c, a in PAPER_TABLE_1.items()]
    t = np.linspace(0.0, 2.0, 201)
    tip = np.column_stack((t, 0.01 * np.cos(9 * t) * np.exp(-t),
                           0.002 * np.sin(9 * t)))
    jt = t[::2]
    release = SimpleNamespace(
        time=t, tip=tip, joint_times=jt, joint_angle=0.01 * np.cos(9 * jt),
        sticking=np.column_stack((jt > 1.0, jt > 1.2)), soft_region=(-0.01,
                                                                    0.01),
        window=1.5)
    plot_fig16(rows, tmp_path / "fig16.png")
    plot_trajectories({"fig17": release, "fig18_small": release},
                      tmp_path / "fig17_18.png")
    for name in ("fig16.png", "fig17_18.png"):
        assert (tmp_path / name).stat().st_size > 1000


def test_a_failed_force_sweep_backbone_is_said_not_dropped(monkeypatch):
    """sweep_backbones leaves out a backbone that fails, with a warning
    naming the configuration, the collective and the reason."""
    import numpy as np

    import rotorlag.analysis.backbone as bb
    from rotorlag.inputs.configurations import load_configurations
    from rotorlag.report import writers

    class Curves:
        def configs(self):
            return ["Mod"]

        def collectives(self, force, names):
            return [13.0]

        def over_force(self, name, deg, column):
            return np.array([150.0, 300, 500, 700]), np.full(4, 0.02)

    def fails(*args, **kwargs):
        raise RuntimeError("no equilibrium at 1 m")
    monkeypatch.setattr(bb, "backbone", fails)
    configs = {"Mod": load_configurations()["Mod"]}
    with pytest.warns(UserWarning, match="backbone of Mod at 13 deg failed "
                                         "\\(no equilibrium at 1 m\\)"):
        assert writers.sweep_backbones(None, configs, Curves()) == {}


# -- every limit of every finding, just inside and just outside (issue 22:
# moving a limit, e.g. finding 9's 2 % to 5 %, finding 4's "hardly sticks"
# 0.1 to 0.6 or finding 11's partly 3 % to 30 %, passed the suite) --------
#
# Each case starts from the paper-like data (every finding reproduced),
# moves the one quantity a limit reads to just inside or just outside it
# (a margin of 1e-4 to 2e-3 relative: far above round-off, far below any
# moved limit) and asserts the verdict that side of the limit gives.

FREQ = ("fit_frequency_hz", "frequency_hz", "frequency_per_rev")
DAMP = ("fit_damping_ratio", "damping_ratio")


def _like(rows, config, reference, force, keys, factor,
          where=lambda c: True):
    """Set ``keys`` of ``config`` to ``reference``'s at the same force and
    collective times ``factor`` (at ``force``, None: every force; at the
    collectives ``where`` accepts)."""
    at = {(r["config"], r["force_n"], r["collective_deg"]): r for r in rows}
    for r in rows:
        if r["config"] == config and (force is None or r["force_n"] == force) \
                and where(r["collective_deg"]):
            ref = at[(reference, r["force_n"], r["collective_deg"])]
            for key in keys:
                r[key] = ref[key] * factor


def _first(rows, config, key, value, count):
    """Set ``key`` of the first ``count`` rows of ``config``."""
    mine = [r for r in rows if r["config"] == config]
    for r in mine[:count]:
        r[key] = value


def _table1(i, offset):
    def change(rows, ex):
        for j in i:
            ex.table1[j]["sweep_angle_deg"] = PAPER_TABLE_1[
                ex.table1[j]["collective_deg"]] + offset
    return change


def _traj(name, **values):
    return lambda rows, ex: ex.trajectories[name].update(values)


def _grows(x):
    """Mod's joint growth from 150 to 1000 N ``x`` times the tip's."""
    return lambda rows, ex: _set(rows, "Mod", 1000.0, "joint_range_deg",
                                 0.5 * (0.2 / 0.03) * x)


def _mod_share_at(values, force=150.0):
    """Mod's friction ratio until decay: ``values`` {collective: value}."""
    def change(rows, ex):
        for r in rows:
            if r["config"] == "Mod" and r["force_n"] == force and \
                    r["collective_deg"] in values:
                r["friction_work_ratio_decay"] = values[r["collective_deg"]]
    return change


def _plateau(first, last, at20):
    """Mod 150 N: the ratio linear from ``first`` at 8 deg to ``last`` at
    14 deg, ``at20`` at 20 deg (15-19 deg between)."""
    values = {c: first + (last - first) * (c - 8) / 6 for c in range(8, 15)}
    values.update({c: last + (at20 - last) * (c - 14) / 6
                   for c in range(15, 21)})
    return _mod_share_at({float(c): v for c, v in values.items()})


def _range(top, bottom):
    """Mod's ratios all 0.5 but ``top`` at 150 N / 8 deg and ``bottom`` at
    1000 N / 20 deg."""
    def change(rows, ex):
        _set(rows, "Mod", None, "friction_work_ratio_decay", 0.5)
        _mod_share_at({8.0: top})(rows, ex)
        _mod_share_at({20.0: bottom}, 1000.0)(rows, ex)
    return change


def _bumps(x, y):
    """Mod 150 N: damping 0.03 and ratio 0.8 everywhere, 1 + x and 1 + y
    times that at 13 deg."""
    def change(rows, ex):
        for key in DAMP:
            _set(rows, "Mod", 150.0, key,
                 lambda r: 0.03 * (1 + x if r["collective_deg"] == 13 else 1))
        _set(rows, "Mod", 150.0, "friction_work_ratio_decay",
             lambda r: 0.8 * (1 + y if r["collective_deg"] == 13 else 1))
    return change


def _sweep_advantage(adv, bad=()):
    """ModNoFrict's damping 0.01 over the sweep, Mod's and ModLinStiff's
    0.01 + ``adv``, but ``bad`` ((config, collective) pairs) with an
    advantage growing with the force."""
    def change(rows, ex):
        for key in DAMP:
            _sweep_set(rows, "ModNoFrict", key, (0.01,) * 5)
            for name in ("Mod", "ModLinStiff"):
                _sweep_set(rows, name, key, tuple(0.01 + a for a in adv))
            for name, c in bad:
                _sweep_set(rows, name, key, tuple(0.01 + a for a in adv[::-1]),
                           (c,))
    return change


def _sweep_frequency(values, bad=()):
    """Mod's and ModLinStiff's frequency over the sweep ``values``, but
    ``bad`` ((config, collective) pairs) rising with the force."""
    def change(rows, ex):
        for name in ("Mod", "ModLinStiff"):
            for key in FREQ:
                _sweep_set(rows, name, key, tuple(
                    7.07 * v if key.endswith("hz") else v for v in values))
        for name, c in bad:
            for key in FREQ:
                _sweep_set(rows, name, key, tuple(
                    7.07 * v if key.endswith("hz") else v
                    for v in values[::-1]), (c,))
    return change


#: Three of the force sweep's six cases (its collectives, both models), and
#: four.
HALF = [("ModLinStiff", c) for c in SWEEP_COLLECTIVES]
MORE = HALF + [("Mod", SWEEP_COLLECTIVES[0])]


def _above_lowest(factor, force=None, where=lambda c: True):
    """ModNoFrict's damping ``factor`` times the lowest of the others' at
    each collective (at ``force``, None: both; at the collectives ``where``
    accepts)."""
    def change(rows, ex):
        lowest = {}
        for r in rows:
            if r["config"] != "ModNoFrict":
                at = (r["force_n"], r["collective_deg"])
                lowest[at] = min(lowest.get(at, 1.0), r["damping_ratio"])
        for key in DAMP:
            _set(rows, "ModNoFrict", force, key, lambda r: factor * lowest[
                (r["force_n"], r["collective_deg"])], where)
    return change


def outside(c):
    return not inside(c)


def _extra_collective(config, force, deg, **values):
    """A row of ``config`` at ``force`` and the collective ``deg`` (a copy
    of its 8 deg row with ``values``)."""
    def change(rows, ex):
        row = next(r for r in rows if r["config"] == config
                   and r["force_n"] == force and r["collective_deg"] == 8.0)
        rows.append(dict(row, collective_deg=deg, **values))
    return change


def _over_force(rows, config, keys, source, force, factor,
                where=lambda c: True):
    """Set ``keys`` of ``config`` at ``force`` to its values at the force
    ``source`` times ``factor`` (at the collectives ``where`` accepts)."""
    at = {(r["config"], r["force_n"], r["collective_deg"]): r for r in rows}
    for r in rows:
        if r["config"] == config and r["force_n"] == force and \
                where(r["collective_deg"]):
            for key in keys:
                r[key] = at[(config, source, r["collective_deg"])][key] * \
                    factor


def _coupling(indices, factor):
    """Table 1's free joint's |tip flap per lag| ``factor`` times the
    locked one's at the rows ``indices``."""
    def change(rows, ex):
        for i in indices:
            ex.table1[i]["free"]["tip_flap_per_lag"] = factor * \
                ex.table1[i]["locked"]["tip_flap_per_lag"]
    return change


def _lin2_fall(factor):
    """Lin2's fall from 8 to 20 deg ``factor`` times Lin's (0.048 / 0.66;
    Lin2 falls 0.018 / 0.59 here)."""
    target = 0.59 * (1 - factor * 0.048 / 0.66)
    return lambda rows, ex: _both(rows, "Lin2", 150.0, "f",
                                  target / (0.59 - 0.018),
                                  lambda c: c == 20)


def _below_neighbours_only(x):
    """Mod/Lin2 - 1 at 150 N: -0.0051 inside the window, -0.006 at its
    neighbours (10, 11, 16, 17 deg: the window is not below them), ``x``
    at 8, 9, 18-20 deg."""
    def change(rows, ex):
        rel = {10.0: -0.006, 11.0: -0.006, 16.0: -0.006, 17.0: -0.006}
        _like(rows, "Mod", "Lin2", 150.0, FREQ, 1.0)
        for r in rows:
            if r["config"] == "Mod" and r["force_n"] == 150.0:
                c = r["collective_deg"]
                factor = 1 + (-0.0051 if inside(c) else rel.get(c, x))
                for key in FREQ:
                    r[key] *= factor
    return change


R, P, N = REPRODUCED, PARTLY, NOT
BOUNDARIES = [
    # 1 Table 1: 0.05 deg at each of three (partly: two)
    ("table_1", "8 deg 0.049 off", _table1([0], 0.049), R),
    ("table_1", "8 deg 0.051 off", _table1([0], 0.051), P),
    ("table_1", "two 0.051 off", _table1([0, 2], -0.051), N),
    # 3 Fig. 17: stuck for good from 2.5-6 periods, steeper once stuck
    ("fig17_sticking", "onset 2.51", _traj("fig17", stuck_after_periods=2.51),
     R),
    ("fig17_sticking", "onset 2.49", _traj("fig17", stuck_after_periods=2.49),
     P),
    ("fig17_sticking", "onset 5.99", _traj("fig17", stuck_after_periods=5.99),
     R),
    ("fig17_sticking", "onset 6.01", _traj("fig17", stuck_after_periods=6.01),
     P),
    ("fig17_sticking", "stuck slope -0.0301",
     _traj("fig17", slope_stuck=-0.0301), R),
    ("fig17_sticking", "stuck slope -0.0299",
     _traj("fig17", slope_stuck=-0.0299), P),
    ("fig17_sticking", "both", _traj("fig17", stuck_after_periods=6.01,
                                     slope_stuck=-0.0299), N),
    # 4 Fig. 18: 150 N stuck 2-30 % of the window, no phase over 0.25
    # period; 1000 N below 10 %; slopes within 30 % (partly: two of three)
    ("fig18_sticking_phases", "share 0.021",
     _traj("fig18_small", sticking_share=0.021), R),
    ("fig18_sticking_phases", "share 0.019",
     _traj("fig18_small", sticking_share=0.019), P),
    ("fig18_sticking_phases", "share 0.299",
     _traj("fig18_small", sticking_share=0.299), R),
    ("fig18_sticking_phases", "share 0.301",
     _traj("fig18_small", sticking_share=0.301), P),
    ("fig18_sticking_phases", "longest 0.249",
     _traj("fig18_small", longest_stuck_periods=0.249), R),
    ("fig18_sticking_phases", "longest 0.251",
     _traj("fig18_small", longest_stuck_periods=0.251), P),
    ("fig18_sticking_phases", "1000 N share 0.099",
     _traj("fig18_large", sticking_share=0.099), R),
    ("fig18_sticking_phases", "1000 N share 0.101",
     _traj("fig18_large", sticking_share=0.101), P),
    ("fig18_sticking_phases", "slopes 29.8 % apart",
     _traj("fig18_small", slope_window=-0.045 * 1.298), R),
    ("fig18_sticking_phases", "slopes 30.2 % apart",
     _traj("fig18_small", slope_window=-0.045 * 1.302), P),
    ("fig18_sticking_phases", "two broken", lambda rows, ex: (
        _traj("fig18_small", longest_stuck_periods=0.251)(rows, ex),
        _traj("fig18_large", sticking_share=0.101)(rows, ex)), N),
    # 5 Fig. 18 b: beyond the soft region on both sides, in it < 35 %
    ("fig18_soft_crossing", "in it 0.349",
     _traj("fig18_large", soft_share=0.349), R),
    ("fig18_soft_crossing", "in it 0.351",
     _traj("fig18_large", soft_share=0.351), P),
    ("fig18_soft_crossing", "beyond one side",
     _traj("fig18_large", beyond_soft_low=False), P),
    ("fig18_soft_crossing", "beyond neither",
     _traj("fig18_large", beyond_soft_low=False, beyond_soft_high=False), N),
    # 6 sticking < 0.5 of the window at >= 75 % of Mod's 35 points
    # (partly: 50 %)
    ("sticking_local", "all 0.499", lambda rows, ex: _set(
        rows, "Mod", None, "sticking_share", 0.499), R),
    ("sticking_local", "all 0.5", lambda rows, ex: _set(
        rows, "Mod", None, "sticking_share", 0.5), N),
    ("sticking_local", "27 of 35", lambda rows, ex: _first(
        rows, "Mod", "sticking_share", 0.5, 8), R),
    ("sticking_local", "26 of 35", lambda rows, ex: _first(
        rows, "Mod", "sticking_share", 0.5, 9), P),
    ("sticking_local", "18 of 35", lambda rows, ex: _first(
        rows, "Mod", "sticking_share", 0.5, 17), P),
    ("sticking_local", "17 of 35", lambda rows, ex: _first(
        rows, "Mod", "sticking_share", 0.5, 18), N),
    # 7 Lin falling: steps up below 1e-4 /rev
    ("lin_highest", "step up 0.9e-4", lambda rows, ex: _set(
        rows, "Lin", 150.0, "frequency_per_rev", lambda r: r[
            "frequency_per_rev"] + (0.004 + 0.9e-4 if r["collective_deg"]
                                    >= 14 else 0)), R),
    ("lin_highest", "step up 1.1e-4", lambda rows, ex: _set(
        rows, "Lin", 150.0, "frequency_per_rev", lambda r: r[
            "frequency_per_rev"] + (0.004 + 1.1e-4 if r["collective_deg"]
                                    >= 14 else 0)), P),
    # 2 free below locked at every collective (partly: at some)
    ("joint_reduces_coupling", "free 0.9995 of locked", _coupling(
        [0, 1, 2], 0.9995), R),
    ("joint_reduces_coupling", "free 1.0005 of locked at 8 deg", _coupling(
        [0], 1.0005), P),
    ("joint_reduces_coupling", "free 1.0005 of locked", _coupling(
        [0, 1, 2], 1.0005), N),
    # 8 Lin2 below Lin, falling less (partly: one)
    ("lin2_below_lin", "0.999 of Lin's fall", _lin2_fall(0.999), R),
    ("lin2_below_lin", "1.001 of Lin's fall", _lin2_fall(1.001), P),
    ("lin2_below_lin", "1.0005 x Lin at 14 deg", lambda rows, ex: _like(
        rows, "Lin2", "Lin", 150.0, FREQ, 1.0005, lambda c: c == 14), P),
    ("lin2_below_lin", "both", lambda rows, ex: (
        _lin2_fall(1.001)(rows, ex), _like(rows, "Lin2", "Lin", 150.0, FREQ,
                                           1.0005, lambda c: c == 14)), N),
    # 9 Mod near Lin2 outside the window: 2 % (partly: 5 %)
    ("mod_near_lin2", "1.98 %", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", 1.0198, outside), R),
    ("mod_near_lin2", "2.02 %", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", 1.0202, outside), P),
    ("mod_near_lin2", "-4.98 %", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", 1 - 0.0498, outside), P),
    ("mod_near_lin2", "-5.02 %", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", 1 - 0.0502, outside), N),
    # 10 the dip: 0.5 % below both sides (partly: below by less)
    ("mod_dip", "0.51 % below", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", (1 - 0.0051) / 0.97, inside), R),
    ("mod_dip", "0.49 % below", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", (1 - 0.0049) / 0.97, inside), P),
    ("mod_dip", "0.01 % below", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", (1 - 0.0001) / 0.97, inside), P),
    ("mod_dip", "0.01 % above", lambda rows, ex: _both(
        rows, "Mod", 150.0, "f", (1 + 0.0001) / 0.97, inside), N),
    # (partly, too: 0.5 % below the mean of all outside, where the window
    # is above its neighbours; 5 of the 9 outside at x, mean inside -0.0051)
    ("mod_dip", "0.51 % below all outside", _below_neighbours_only(
        (9 * 0.0 + 4 * 0.006) / 5), P),
    ("mod_dip", "0.49 % below all outside", _below_neighbours_only(
        (9 * -0.0002 + 4 * 0.006) / 5), N),
    # 11 ModLinStiff = Mod in the window: 1 % (partly: 3 %)
    ("linstiff_equals_mod", "0.99 %", lambda rows, ex: _both(
        rows, "ModLinStiff", 150.0, "f", 1.0099, inside), R),
    ("linstiff_equals_mod", "1.01 %", lambda rows, ex: _both(
        rows, "ModLinStiff", 150.0, "f", 1.0101, inside), P),
    ("linstiff_equals_mod", "2.99 %", lambda rows, ex: _both(
        rows, "ModLinStiff", 150.0, "f", 1.0299, inside), P),
    ("linstiff_equals_mod", "3.01 %", lambda rows, ex: _both(
        rows, "ModLinStiff", 150.0, "f", 1.0301, inside), N),
    # 12 ModNoFrict below Mod at every collective (partly: at most)
    ("nofrict_below_small", "0.9995 x", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 150.0, FREQ, 0.9995), R),
    ("nofrict_below_small", "12 of 13", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 150.0, FREQ, 1.001, lambda c: c < 9), P),
    ("nofrict_below_small", "7 of 13", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 150.0, FREQ, 1.001, lambda c: c < 14), P),
    ("nofrict_below_small", "6 of 13", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 150.0, FREQ, 1.001, lambda c: c < 15), N),
    # 13 ModNoFrict = Mod at 1000 N: 2 % (partly: 5 %)
    ("nofrict_equal_large", "1.99 %", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 1000.0, FREQ, 1.0199), R),
    ("nofrict_equal_large", "2.01 %", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 1000.0, FREQ, 1.0201), P),
    ("nofrict_equal_large", "4.99 %", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 1000.0, FREQ, 1.0499), P),
    ("nofrict_equal_large", "5.01 %", lambda rows, ex: _like(
        rows, "ModNoFrict", "Mod", 1000.0, FREQ, 1.0501), N),
    # 14 linear models: frequency 0.5 %, damping 10 % (partly: frequency)
    ("linear_amplitude_independent", "f 0.49 %", lambda rows, ex: _both(
        rows, "Lin2", 1000.0, "f", 1.0049), R),
    ("linear_amplitude_independent", "f 0.51 %", lambda rows, ex: _both(
        rows, "Lin2", 1000.0, "f", 1.0051), N),
    ("linear_amplitude_independent", "zeta 9.9 %", lambda rows, ex: _both(
        rows, "Lin", 1000.0, "z", 1.099), R),
    ("linear_amplitude_independent", "zeta 10.1 %", lambda rows, ex: _both(
        rows, "Lin", 1000.0, "z", 1.101), P),
    # 15 Mod and ModLinStiff lower at 1000 N at every collective (partly:
    # at most)
    ("friction_lower_at_large", "0.9995 x", lambda rows, ex: _over_force(
        rows, "Mod", FREQ, 150.0, 1000.0, 0.9995), R),
    ("friction_lower_at_large", "1.0005 x at 8 deg", lambda rows, ex:
     _over_force(rows, "Mod", FREQ, 150.0, 1000.0, 1.0005, lambda c: c == 8),
     P),
    ("friction_lower_at_large", "1.0005 x at 6 of 13", lambda rows, ex:
     _over_force(rows, "Mod", FREQ, 150.0, 1000.0, 1.0005, lambda c: c < 14),
     P),
    ("friction_lower_at_large", "1.0005 x at 7 of 13", lambda rows, ex:
     _over_force(rows, "Mod", FREQ, 150.0, 1000.0, 1.0005, lambda c: c < 15),
     N),
    # 16 no dip at 1000 N: not 0.5 % below (partly: 1 %); Mod/Lin2 is
    # 0.95 there, a factor 1 - d / 0.95 inside puts it d below
    ("no_dip_large", "0.49 % below", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "f", 1 - 0.0049 / 0.95, inside), R),
    ("no_dip_large", "0.51 % below", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "f", 1 - 0.0051 / 0.95, inside), P),
    ("no_dip_large", "0.99 % below", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "f", 1 - 0.0099 / 0.95, inside), P),
    ("no_dip_large", "1.01 % below", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "f", 1 - 0.0101 / 0.95, inside), N),
    # 17 zeta Mod / Lin at 8 deg (4.0 here): 3-5 (partly: 2-8)
    *[("mod_four_lin", f"ratio {r:g}", (lambda r: lambda rows, ex: _both(
        rows, "Mod", 150.0, "z", r / 4, lambda c: c == 8))(r), v)
      for r, v in ((3.01, R), (2.99, P), (4.99, R), (5.01, P), (2.01, P),
                   (1.99, N), (7.99, P), (8.01, N))],
    # 18 ModLinStiff highest below 16 deg, ties within 1 % (Mod the next)
    ("linstiff_highest", "0.99 % below Mod", lambda rows, ex: _like(
        rows, "ModLinStiff", "Mod", 150.0, DAMP, 0.9901), R),
    ("linstiff_highest", "1.01 % below Mod at 3 of 8", lambda rows, ex:
     _like(rows, "ModLinStiff", "Mod", 150.0, DAMP, 0.9899,
           lambda c: c < 11), P),
    ("linstiff_highest", "1.01 % below Mod at 4 of 8", lambda rows, ex:
     _like(rows, "ModLinStiff", "Mod", 150.0, DAMP, 0.9899,
           lambda c: c < 12), N),
    ("linstiff_highest", "1.01 % below Mod", lambda rows, ex: _like(
        rows, "ModLinStiff", "Mod", 150.0, DAMP, 0.9899), N),
    # 19 ModLinStiff and Mod damp alike in the window: 10 % (partly: 25 %)
    *[("linstiff_damps_like_mod_window", f"{100 * x:g} %",
       (lambda x: lambda rows, ex: _like(rows, "ModLinStiff", "Mod", 150.0,
                                         DAMP, 1 + x, inside))(x), v)
      for x, v in ((0.0999, R), (0.1001, P), (0.2499, P), (0.2501, N))],
    # 20 Mod and ModLinStiff above Lin2 and ModNoFrict (partly: at most;
    # Mod the lower, Lin2 the higher of the pairs)
    ("friction_advantage_kept", "1.0005 x Lin2", lambda rows, ex: _like(
        rows, "Mod", "Lin2", 150.0, DAMP, 1.0005), R),
    ("friction_advantage_kept", "0.9995 x Lin2 at 6 of 13", lambda rows, ex:
     _like(rows, "Mod", "Lin2", 150.0, DAMP, 0.9995, lambda c: c < 14), P),
    ("friction_advantage_kept", "0.9995 x Lin2 at 7 of 13", lambda rows, ex:
     _like(rows, "Mod", "Lin2", 150.0, DAMP, 0.9995, lambda c: c < 15), N),
    # 21 at 8 deg, 1 < zeta / zeta Lin at 1000 N (2.4) < its 150 N value (4)
    ("advantage_weaker_large", "1000 N ratio 3.99", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "z", 3.99 / 2.4, lambda c: c == 8), R),
    ("advantage_weaker_large", "1000 N ratio 4.01", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "z", 4.01 / 2.4, lambda c: c == 8), P),
    ("advantage_weaker_large", "1000 N ratio 1.01", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "z", 1.01 / 2.4, lambda c: c == 8), R),
    ("advantage_weaker_large", "1000 N ratio 0.99", lambda rows, ex: _both(
        rows, "Mod", 1000.0, "z", 0.99 / 2.4, lambda c: c == 8), P),
    # 22 ModLinStiff / Mod at 1000 N within 15 % (partly: at most)
    ("friction_models_alike_large", "14.99 %", lambda rows, ex: _like(
        rows, "ModLinStiff", "Mod", 1000.0, DAMP, 1.1499), R),
    ("friction_models_alike_large", "15.01 % at 6 of 13", lambda rows, ex:
     _like(rows, "ModLinStiff", "Mod", 1000.0, DAMP, 1.1501,
           lambda c: c < 14), P),
    ("friction_models_alike_large", "15.01 % at 7 of 13", lambda rows, ex:
     _like(rows, "ModLinStiff", "Mod", 1000.0, DAMP, 1.1501,
           lambda c: c < 15), N),
    ("friction_models_alike_large", "15.01 %", lambda rows, ex: _like(
        rows, "ModLinStiff", "Mod", 1000.0, DAMP, 1.1501), N),
    # 23 zeta Lin2 / Lin within 25 % at 8 deg (0.9 here), below 0.8 at 20
    # deg (0.7)
    *[("lin_lin2_damping", f"{deg} deg ratio {r:g}",
       (lambda r, deg, base: lambda rows, ex: _both(
           rows, "Lin2", 150.0, "z", r / base, lambda c: c == deg))(
           r, deg, base), v)
      for deg, base, r, v in ((8, 0.9, 0.7501, R), (8, 0.9, 0.7499, P),
                              (8, 0.9, 1.2499, R), (8, 0.9, 1.2501, P),
                              (20, 0.7, 0.7999, R), (20, 0.7, 0.8001, P))],
    ("lin_lin2_damping", "both", lambda rows, ex: (
        _both(rows, "Lin2", 150.0, "z", 0.7499 / 0.9, lambda c: c == 8),
        _both(rows, "Lin2", 150.0, "z", 0.8001 / 0.7, lambda c: c == 20)),
     N),
    # 24 Lin above both friction models above 16 deg, below them at 8
    # (partly: above at some; ModLinStiff the higher)
    ("lin_above_friction_high", "1.0005 x at 17 deg", lambda rows, ex:
     _like(rows, "Lin", "ModLinStiff", 150.0, DAMP, 1.0005,
           lambda c: c == 17), R),
    ("lin_above_friction_high", "0.9995 x at 17 deg", lambda rows, ex:
     _like(rows, "Lin", "ModLinStiff", 150.0, DAMP, 0.9995,
           lambda c: c == 17), P),
    ("lin_above_friction_high", "1.0005 x at 8 deg", lambda rows, ex:
     _like(rows, "Lin", "ModLinStiff", 150.0, DAMP, 1.0005,
           lambda c: c == 8), P),
    ("lin_above_friction_high", "0.9995 x above 16 deg", lambda rows, ex:
     _like(rows, "Lin", "ModLinStiff", 150.0, DAMP, 0.9995,
           lambda c: c > 16), N),
    # 25 ModNoFrict lowest, ties within 0.1 %
    ("nofrict_lowest", "0.09 % above the lowest", _above_lowest(1.0009), R),
    ("nofrict_lowest", "0.11 % above the lowest at 150 N",
     _above_lowest(1.0011, 150.0), P),
    ("nofrict_lowest", "0.11 % above the lowest", _above_lowest(1.0011),
     N),
    # (more than half the collectives at each force)
    ("nofrict_lowest", "lowest at 7 of 13", _above_lowest(
        1.0011, where=lambda c: c < 14), R),
    ("nofrict_lowest", "lowest at 6 of 13", _above_lowest(
        1.0011, where=lambda c: c < 15), N),
    ("nofrict_lowest", "lowest at 7 of 13 at 150 N only", lambda rows, ex: (
        _above_lowest(1.0011, 150.0, lambda c: c < 14)(rows, ex),
        _above_lowest(1.0011, 1000.0)(rows, ex)), P),
    # 26 both friction models above ModNoFrict at 1000 N (partly: at most;
    # Mod the lower)
    ("friction_damps_large", "1.0005 x", lambda rows, ex: _like(
        rows, "Mod", "ModNoFrict", 1000.0, DAMP, 1.0005), R),
    ("friction_damps_large", "0.9995 x at 6 of 13", lambda rows, ex: _like(
        rows, "Mod", "ModNoFrict", 1000.0, DAMP, 0.9995, lambda c: c < 14), P),
    ("friction_damps_large", "0.9995 x at 7 of 13", lambda rows, ex: _like(
        rows, "Mod", "ModNoFrict", 1000.0, DAMP, 0.9995, lambda c: c < 15), N),
    # 27 the ratio at 8-14 deg in 0.75-0.95 (partly: the mean in 0.6-0.95)
    *[("share_level", label, _mod_share_at(values), v)
      for label, values, v in (
          ("all 0.7501", {float(c): 0.7501 for c in range(8, 15)}, R),
          ("one 0.7499", {10.0: 0.7499}, P),
          ("all 0.9499", {float(c): 0.9499 for c in range(8, 15)}, R),
          ("one 0.9501", {10.0: 0.9501}, P),
          ("all 0.6001", {float(c): 0.6001 for c in range(8, 15)}, P),
          ("all 0.5999", {float(c): 0.5999 for c in range(8, 15)}, N),
          ("all 0.9501", {float(c): 0.9501 for c in range(8, 15)}, N))],
    # 28 plateau 0.10 wide, the last below 0.6 of its mean, the fall after
    # 14 deg twice that on it (partly: the drop, or flat and steeper)
    ("share_falls_with_collective", "0.0999 wide",
     _mod_share_at({8.0: 0.87 - 0.0999}), R),
    ("share_falls_with_collective", "0.1001 wide",
     _mod_share_at({8.0: 0.87 - 0.1001}), P),
    ("share_falls_with_collective", "0.999 of 0.6 level",
     _mod_share_at({20.0: 0.999 * 0.6 * (4 * 0.85 + 3 * 0.87) / 7}), R),
    ("share_falls_with_collective", "1.001 of 0.6 level",
     _mod_share_at({20.0: 1.001 * 0.6 * (4 * 0.85 + 3 * 0.87) / 7}), P),
    ("share_falls_with_collective", "no drop, 2.01 x the fall",
     _plateau(0.90, 0.84, 0.84 - 6 * 0.0201), P),
    ("share_falls_with_collective", "no drop, 1.99 x the fall",
     _plateau(0.90, 0.84, 0.84 - 6 * 0.0199), N),
    ("share_falls_with_collective", "7 deg, off the plateau, at 0.5",
     _extra_collective("Mod", 150.0, 7.0, friction_work_ratio_decay=0.5), R),
    ("share_falls_with_collective", "rising plateau, a slight fall after",
     _plateau(0.84, 0.86, 0.86 - 6 * 0.0005), P),
    ("share_falls_with_collective", "rising plateau, level after",
     _plateau(0.84, 0.86, 0.86), N),
    # 29 lower at 1000 N at every collective (partly: at most)
    ("share_lower_large", "0.9995 x", lambda rows, ex: _over_force(
        rows, "Mod", ["friction_work_ratio_decay"], 150.0, 1000.0, 0.9995),
     R),
    ("share_lower_large", "1.0005 x at 6 of 13", lambda rows, ex:
     _over_force(rows, "Mod", ["friction_work_ratio_decay"], 150.0, 1000.0,
                 1.0005, lambda c: c < 14), P),
    ("share_lower_large", "1.0005 x at 7 of 13", lambda rows, ex:
     _over_force(rows, "Mod", ["friction_work_ratio_decay"], 150.0, 1000.0,
                 1.0005, lambda c: c < 15), N),
    # 30 local maxima of damping and ratio 1 % above both neighbours
    ("bump_in_window", "1.01 % and 1.01 %", _bumps(0.0101, 0.0101), R),
    ("bump_in_window", "0.99 % and 1.01 %", _bumps(0.0099, 0.0101), P),
    ("bump_in_window", "1.01 % and 0.99 %", _bumps(0.0101, 0.0099), P),
    ("bump_in_window", "0.99 % and 0.99 %", _bumps(0.0099, 0.0099), N),
    # 31 the largest ratio in 0.85-0.95, the smallest in 0.25-0.35
    *[("share_range", f"{top:g} to {bottom:g}", _range(top, bottom), v)
      for top, bottom, v in ((0.9499, 0.2501, R), (0.8501, 0.3499, R),
                             (0.9501, 0.3, P), (0.8499, 0.3, P),
                             (0.9, 0.2499, P), (0.9, 0.3501, P),
                             (0.9501, 0.2499, N))],
    # 32 the joint grows by less than 0.5 of the tip's factor (partly: 0.8)
    ("joint_growth_below_tip", "0.499", _grows(0.499), R),
    ("joint_growth_below_tip", "0.501", _grows(0.501), P),
    ("joint_growth_below_tip", "0.799", _grows(0.799), P),
    ("joint_growth_below_tip", "0.801", _grows(0.801), N),
    # 33 in the soft region over half the window at 12-15 deg
    ("soft_regime_in_window", "all 0.5001", lambda rows, ex: _set(
        rows, "Mod", 150.0, "soft_share", 0.5001, inside), R),
    ("soft_regime_in_window", "one 0.5", lambda rows, ex: _set(
        rows, "Mod", 150.0, "soft_share", 0.5, lambda c: c == 13), P),
    ("soft_regime_in_window", "all 0.5", lambda rows, ex: _set(
        rows, "Mod", 150.0, "soft_share", 0.5, inside), N),
    ("soft_regime_in_window", "one 0.5, the others 0.51", lambda rows, ex: (
        _set(rows, "Mod", 150.0, "soft_share", 0.51, inside),
        _set(rows, "Mod", 150.0, "soft_share", 0.5, lambda c: c == 13)), P),
    # 34 steps up of at most 0.01, at least 0.02 lower at 1000 N
    ("sweep_share_falls", "step 0.009, 0.021 lower", lambda rows, ex:
     _sweep_set(rows, "Mod", "friction_work_ratio_decay",
                (0.80, 0.79, 0.78, 0.77, 0.779)), R),
    ("sweep_share_falls", "step 0.011", lambda rows, ex: _sweep_set(
        rows, "Mod", "friction_work_ratio_decay",
        (0.80, 0.79, 0.78, 0.768, 0.779)), P),
    ("sweep_share_falls", "0.019 lower", lambda rows, ex: _sweep_set(
        rows, "Mod", "friction_work_ratio_decay",
        (0.80, 0.79, 0.78, 0.77, 0.781)), N),
    # 35 the advantage: steps up of at most 5 % of its 150 N value (0.04)
    ("sweep_advantage_weakens", "step 4.75 %",
     _sweep_advantage((0.04, 0.035, 0.0369, 0.025, 0.02)), R),
    ("sweep_advantage_weakens", "step 5.25 %",
     _sweep_advantage((0.04, 0.035, 0.0371, 0.025, 0.02)), N),
    ("sweep_advantage_weakens", "none smaller at 1000 N",
     _sweep_advantage((0.04, 0.035, 0.03, 0.025, 0.0401)), N),
    ("sweep_advantage_weakens", "3 of 6 cases", _sweep_advantage(
        (0.04, 0.035, 0.03, 0.025, 0.02), HALF), P),
    ("sweep_advantage_weakens", "2 of 6 cases", _sweep_advantage(
        (0.04, 0.035, 0.03, 0.025, 0.02), MORE), N),
    # 36 the frequency: steps up of at most 0.1 % of its 150 N value
    ("sweep_frequency_falls", "step 0.08 %",
     _sweep_frequency((0.50, 0.49, 0.4904, 0.48, 0.47)), R),
    ("sweep_frequency_falls", "step 0.12 %",
     _sweep_frequency((0.50, 0.49, 0.4906, 0.48, 0.47)), N),
    ("sweep_frequency_falls", "3 of 6 cases", _sweep_frequency(
        (0.50, 0.49, 0.48, 0.48, 0.47), HALF), P),
    ("sweep_frequency_falls", "2 of 6 cases", _sweep_frequency(
        (0.50, 0.49, 0.48, 0.48, 0.47), MORE), N),
]


@pytest.mark.parametrize("key, change, expected", [
    pytest.param(key, change, expected, id=f"{key}: {label}")
    for key, label, change, expected in BOUNDARIES])
def test_each_limit_of_each_finding(key, change, expected):
    rows, more = paper_like(), extras()
    change(rows, more)
    item = verdicts(rows, more)[key]
    assert item["verdict"] == expected, item
    # the paper's estimators see the same columns here: the same verdict
    for verdict, _ in item.get("estimators", {}).values():
        assert verdict == expected, item


def test_the_boundaries_cover_every_finding():
    assert {key for key, *_ in BOUNDARIES} == {f.key for f in FINDINGS}
    # each finding has a case of each verdict it can give
    verdicts_of = {}
    for key, _, _, expected in BOUNDARIES:
        verdicts_of.setdefault(key, set()).add(expected)
    assert all(REPRODUCED in v and len(v) >= 2
               for v in verdicts_of.values()), verdicts_of


def test_the_least_data_a_finding_needs_is_evaluated():
    # two collectives inside the window and one on either side (11, 12,
    # 13, 16 deg) are enough for the window's findings; two configurations
    # for those comparing all of them
    rows = [r for r in paper_like()
            if r["collective_deg"] in (11.0, 12.0, 13.0, 16.0)]
    v = verdicts(rows, extras())
    for key in ("mod_dip", "no_dip_large", "bump_in_window"):
        assert v[key]["verdict"] != NOT_EVALUATED, key
    # a force sweep of four forces at two collectives is enough
    rows = [r for r in paper_like() if r["force_n"] in (150.0, 1000.0)
            or (r["collective_deg"] != SWEEP_COLLECTIVES[0]
                and r["force_n"] != 500.0)]
    v = verdicts(rows, extras())
    for key in ("sweep_share_falls", "sweep_advantage_weakens",
                "sweep_frequency_falls"):
        assert v[key]["verdict"] != NOT_EVALUATED, key
    # the fall of the share needs two collectives of 8-14 deg and one
    # beyond 14 deg
    for kept, evaluated in (((8.0, 14.0, 15.0), True), ((8.0, 15.0), False),
                            ((8.0, 12.0, 14.0), False)):
        rows = [r for r in paper_like() if r["collective_deg"] in kept]
        assert (verdicts(rows, extras())["share_falls_with_collective"][
            "verdict"] != NOT_EVALUATED) == evaluated, kept
    pairs = {"lin_highest": "Lin", "linstiff_highest": "ModLinStiff",
             "nofrict_lowest": "ModNoFrict"}
    for key, name in pairs.items():
        other = "Lin2" if name != "Lin2" else "Lin"
        two = [r for r in paper_like() if r["config"] in (name, other)]
        assert verdicts(two, extras())[key]["verdict"] != NOT_EVALUATED, key
