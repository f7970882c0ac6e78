"""Tune the root attachment model (ROM) to the paper's published outcomes.

The paper parameterized its ROM from a 3D contact FE model of the loop
attachment whose data are not published. What is published are the
outcomes of the ROM in the rotor: Table 1 (the static sweep angle of the
joint in hover trim) and the findings of section 5 (Figs. 19-21). This
tool fits the ROM's parameters to those outcomes as a weighted objective,
so the shipped default is *tuned to outcomes*, not identified from a
component.

Stage 1, Table 1 (static, cheap): for a spring shape (k_stiff, transition,
width) the soft stiffness and the chordwise pivot offset are solved from the
8 and 20 deg sweep angles of ModNoFrict's hover trim (two equations, two
unknowns; 14 deg is the check). Friction does not enter (the trim is
relaxed: :data:`rotorlag.physics.friction.TRIM_STATES`).

Stage 2, the dynamic findings (costly): release tests of Mod and
ModLinStiff at a few collectives and both forces, each recorded until decay
(:func:`rotorlag.analysis.release.release_test`), against Lin (computed once) and
Lin2, whose frequency over collective is interpolated in the root lag
factor from linearizations computed once; Lin2's factor matches Mod's
release frequency at :data:`MATCH` (outside the 12-15 deg soft window, so
that the window's depression shows against Lin2). :func:`objective` turns
the metrics into a weighted sum of squared, normalized misses
(:data:`TARGETS`).

Usage (every evaluation is appended to ``OUT/evaluations.jsonl``; a rerun
skips the candidates already there)::

    PYTHONPATH=. python tools/tune_rom.py table1 --transition 0.6 --width 0.22
    PYTHONPATH=. python tools/tune_rom.py search --out tune --workers 2
    PYTHONPATH=. python tools/tune_rom.py show --out tune
    PYTHONPATH=. python tools/tune_rom.py table1 --transition 0.7 --width 0.3 --center
    PYTHONPATH=. python tools/tune_rom.py studies 0.75,0.4,1.5e6 1.0,0.4,1.5e6,0.3
    PYTHONPATH=. python tools/tune_rom.py studies 0.35,0.2,6e4,0.157 --sliders 1.5e5,6e4,80,150

The search is coarse to fine: a grid of slider sets on the spring of
today's default, then spring shapes around the best slider sets, then a
Nelder-Mead refinement of the best candidate in log parameters. The second
search (``studies``) judges spring shapes with the soft region's centre
fitted to all three Table 1 angles by the verdicts of full studies instead
of the objective.
docs/attachment.md records the search and the trade-off.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import dataclasses
import hashlib
import itertools
import json
import math
import multiprocessing
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import least_squares, minimize

from rotorlag.inputs.blade import default_blade
from rotorlag.analysis.lin2 import lag_mode
from rotorlag.inputs.configurations import load_configurations
from rotorlag.physics.friction import Iwan, NonlinearSpring
from rotorlag.analysis.release import release_test
from rotorlag.analysis.trim import hover_trim
from rotorlag.model.build import build_model

TABLE_1 = {8.0: 0.5089, 14.0: 0.0456, 20.0: -0.5152}
#: Lin2 matches Mod's release frequency here: (collective [deg], force [N]).
MATCH = (8.0, 150.0)
#: The release tests of a candidate: (configuration, collective, force).
POINTS = (("Mod", 8.0, 150.0), ("Mod", 14.0, 150.0), ("Mod", 20.0, 150.0),
          ("Mod", 8.0, 1000.0), ("Mod", 14.0, 1000.0), ("Mod", 20.0, 1000.0),
          ("ModLinStiff", 8.0, 150.0), ("ModLinStiff", 8.0, 1000.0),
          ("ModNoFrict", 8.0, 150.0))
STEPS_PER_PERIOD = 100
DECAY_PERIODS = 60.0
#: Root lag factors of the Lin2 table (interpolated in log factor).
FACTORS = np.exp(np.linspace(math.log(0.02), 0.0, 13))
COLLECTIVES = (8.0, 14.0, 20.0)


# -- candidates -------------------------------------------------------------------

def candidate_config(name, cand, configs=None):
    """Configuration ``name`` (Mod, ModNoFrict, ModLinStiff, ...) with the
    ROM of ``cand`` (dict: k_soft, k_stiff [N m/rad], transition_deg,
    width_deg, pivot_offset_m, k [N m/rad], slip_nm [N m])."""
    configs = configs or load_configurations()
    base = configs[name]
    spring = NonlinearSpring(cand["k_soft"], cand["k_stiff"],
                             math.radians(cand["transition_deg"]),
                             math.radians(cand["width_deg"]),
                             math.radians(cand.get("center_deg", 0.0)))
    rom = dataclasses.replace(
        base.rom, spring=spring, pivot_offset=cand["pivot_offset_m"],
        friction=Iwan(cand["k"], cand["slip_nm"]), friction_coefficients=None,
        lever=0.0)
    return dataclasses.replace(base, rom=rom)


def key_of(cand):
    text = json.dumps({k: cand[k] for k in sorted(cand)}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


# -- stage 1: Table 1 -----------------------------------------------------------------

def sweep_angles(blade, cand, collectives=(8.0, 20.0)):
    """ModNoFrict's trimmed joint angles [deg] at ``collectives``."""
    config = candidate_config("ModNoFrict", cand)
    return np.array([hover_trim(blade, math.radians(c), config)
                     .joint_angle_deg for c in collectives])


def fit_table1(blade, cand, start=(2.8e4, 0.0126, 0.0), center=False):
    """``cand`` with k_soft and pivot_offset_m solved from Table 1 at 8 and
    20 deg, and with ``center`` the soft region's centre too, from all
    three angles (a symmetric spring cannot give the 14 deg angle: it lies
    off the straight line through the other two by more than the soft
    regime's linear law allows); adds ``table1_deg`` (8, 14, 20)."""
    collectives = (8.0, 14.0, 20.0) if center else (8.0, 20.0)
    target = np.array([TABLE_1[c] for c in collectives])

    def trial(x):
        out = dict(cand, k_soft=float(math.exp(x[0])),
                   pivot_offset_m=float(x[1] * 1e-3))
        if center:
            out["center_deg"] = float(x[2])
        return out

    def residual(x):
        return sweep_angles(blade, trial(x), collectives) - target

    x0 = [math.log(start[0]), start[1] * 1e3] + ([start[2]] if center else [])
    # the centre inside the soft regime (NonlinearSpring's rule)
    reach = 0.95 * (cand["transition_deg"] - 0.5 * cand["width_deg"])
    lower = [math.log(2e3), -40.0] + ([-reach] if center else [])
    upper = [math.log(5e5), 60.0] + ([reach] if center else [])
    fit = least_squares(residual, x0, diff_step=1e-3, xtol=1e-6,
                        bounds=(lower, upper))
    out = trial(fit.x)
    out["table1_deg"] = sweep_angles(blade, out, (8.0, 14.0, 20.0)).tolist()
    return out


# -- stage 2: the dynamics ----------------------------------------------------------

def _release(task):
    name, deg, force, cand = task
    blade = default_blade()
    config = candidate_config(name, cand) if cand else \
        load_configurations()[name]
    decay = DECAY_PERIODS if config.has_friction else None
    r = release_test(blade, config, math.radians(deg), force,
                     steps_per_period=STEPS_PER_PERIOD, decay_periods=decay)
    d = r.to_dict()
    return {"config": name, "collective_deg": deg, "force_n": force,
            "frequency_hz": d["fit"]["frequency_hz"],
            "damping_ratio": d["fit"]["damping_ratio"],
            "fft_frequency_hz": d["frequency_hz"],
            "logdec_damping_ratio": d["damping_ratio"],
            "ratio_window": d["friction_work_ratio"],
            "ratio_decay": d["friction_work_ratio_decay"],
            "ratio_decay_stored": d["friction_work_ratio_decay_stored"],
            "sticking_share": d["sticking_share"],
            "joint_range_deg": d["joint_angle_range_deg"],
            "decay": d["decay"]}


def _map(tasks, workers):
    if workers <= 1:
        return [_release(t) for t in tasks]
    with concurrent.futures.ProcessPoolExecutor(
            workers, mp_context=multiprocessing.get_context("spawn")) as ex:
        return list(ex.map(_release, tasks))


def references(out, workers=2):
    """Lin's releases and Lin2's linearized frequency over root lag factor
    and collective (ROM independent; cached in ``OUT/references.json``,
    the Lin2 table recomputed when :data:`FACTORS` changed)."""
    path = Path(out) / "references.json"
    ref = json.loads(path.read_text()) if path.exists() else {}
    if ref.get("lin2_factors") == FACTORS.tolist():
        return ref
    lin = ref.get("lin") or _map([("Lin", d, f, None) for d in COLLECTIVES
                                  for f in (150.0, 1000.0)], workers)
    blade = default_blade()
    lin2 = load_configurations()["Lin2"]
    table = {str(d): [lag_mode(blade, lin2, math.radians(d),
                               factor=float(f))["frequency_hz"]
                      for f in FACTORS] for d in COLLECTIVES}
    ref = {"lin": lin, "lin2_factors": FACTORS.tolist(),
           "lin2_frequency_hz": table}
    Path(out).mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(ref, indent=1))
    return ref


def lin2_frequency(ref, deg, target_at_match):
    """Lin2's frequency at ``deg`` [Hz] with the factor that gives
    ``target_at_match`` at :data:`MATCH` (log-log interpolation)."""
    logf = np.log(ref["lin2_factors"])
    match = np.log(ref["lin2_frequency_hz"][str(MATCH[0])])
    x = np.interp(math.log(target_at_match), match, logf)
    return float(np.exp(np.interp(x, logf,
                                  np.log(ref["lin2_frequency_hz"][str(deg)]))))


def metrics(results, ref):
    """The outcomes the objective compares, from the releases of a
    candidate and the references."""
    at = {(r["config"], r["collective_deg"], r["force_n"]): r
          for r in results + ref["lin"]}

    def f(name, deg, force=150.0):
        return at[(name, deg, force)]["frequency_hz"]

    def z(name, deg, force=150.0):
        return at[(name, deg, force)]["damping_ratio"]

    def share(deg, force=150.0):
        return at[("Mod", deg, force)]["ratio_decay"]

    target = f("Mod", *MATCH)
    mod_lin2 = {d: f("Mod", d) / lin2_frequency(ref, d, target) - 1
                for d in COLLECTIVES}
    return {
        "share_150": [share(d) for d in COLLECTIVES],
        "share_1000": [share(d, 1000.0) for d in COLLECTIVES],
        "mod_lin2_150": [mod_lin2[d] for d in COLLECTIVES],
        "dip": mod_lin2[14.0] - 0.5 * (mod_lin2[8.0] + mod_lin2[20.0]),
        "mod_over_lin_damping_150": z("Mod", 8.0) / z("Lin", 8.0),
        "mod_over_lin_damping_1000": z("Mod", 8.0, 1000.0)
        / z("Lin", 8.0, 1000.0),
        "linstiff_over_mod_damping_1000": z("ModLinStiff", 8.0, 1000.0)
        / z("Mod", 8.0, 1000.0),
        "linstiff_over_mod_damping_150": z("ModLinStiff", 8.0)
        / z("Mod", 8.0),
        "nofrict_over_mod_frequency_150": f("ModNoFrict", 8.0)
        / f("Mod", 8.0),
        "nofrict_over_mod_frequency_1000": None,
        "mod_large_over_small_frequency": [
            f("Mod", d, 1000.0) / f("Mod", d) for d in COLLECTIVES],
        "damping_mod_150": [z("Mod", d) for d in COLLECTIVES],
        "sticking_share_mod": [at[("Mod", d, F)]["sticking_share"]
                               for F in (150.0, 1000.0)
                               for d in COLLECTIVES],
    }


def _hinge(value, limit, upper=True):
    """How far ``value`` lies beyond ``limit`` (0 inside)."""
    return max(0.0, value - limit) if upper else max(0.0, limit - value)


def _log_miss(ratio, target, factor):
    """Miss of a ratio in units of ``factor`` (log scale)."""
    return math.log(ratio / target) / math.log(factor)


#: (name, weight, miss) of each term of the objective; each miss is
#: normalized by the tolerance the paper's wording allows (ratios on a log
#: scale).
TARGETS = (
    ("share 0.8-0.9 at 8, 14 deg / 150 N", 3.0,
     lambda m, c: [(s - 0.85) / 0.05 for s in m["share_150"][:2]]),
    ("share at 20 deg below 0.6 of 8-14 deg", 1.0,
     lambda m, c: [_hinge(m["share_150"][2],
                          0.6 * np.mean(m["share_150"][:2])) / 0.05]),
    ("share lower at 1000 N", 1.0,
     lambda m, c: [_hinge(a, b - 0.05) / 0.05 for a, b in
                   zip(m["share_1000"], m["share_150"])]),
    ("frequency depression at 14 deg (2-6 %)", 1.0,
     lambda m, c: [_hinge(m["dip"], -0.02) / 0.01,
                   _hinge(m["dip"], -0.06, upper=False) / 0.01]),
    ("Mod within 2 % of Lin2 at 20 deg", 1.0,
     lambda m, c: [_hinge(abs(m["mod_lin2_150"][2]), 0.02) / 0.01]),
    ("Mod damping 4x Lin at 8 deg / 150 N", 1.0,
     lambda m, c: [_log_miss(m["mod_over_lin_damping_150"], 4.0, 2.0)]),
    ("weaker advantage at 1000 N", 1.0,
     lambda m, c: [_hinge(1.0, m["mod_over_lin_damping_1000"]) / 0.2,
                   _hinge(math.log(m["mod_over_lin_damping_1000"]
                                   / m["mod_over_lin_damping_150"]), 0.0)
                   / 0.2]),
    ("friction models alike at 1000 N", 1.0,
     lambda m, c: [_hinge(abs(math.log(m["linstiff_over_mod_damping_1000"])),
                          math.log(1.15)) / 0.1]),
    ("ModLinStiff damps at least as Mod at 150 N", 0.5,
     lambda m, c: [_hinge(1.0, m["linstiff_over_mod_damping_150"]) / 0.1]),
    ("ModNoFrict below Mod at 150 N", 0.5,
     lambda m, c: [_hinge(m["nofrict_over_mod_frequency_150"], 0.99)
                   / 0.01]),
    ("Table 1 at 14 deg", 1.0,
     lambda m, c: [(c["table1_deg"][1] - TABLE_1[14.0]) / 0.05]),
)


def objective(m, cand):
    """Weighted sum of squared misses, and each term's share."""
    terms = {name: weight * float(np.sum(np.square(miss(m, cand))))
             for name, weight, miss in TARGETS}
    return float(sum(terms.values())), terms


def evaluate(cand, ref, workers=2):
    results = _map([(n, d, f, cand) for n, d, f in POINTS], workers)
    m = metrics(results, ref)
    total, terms = objective(m, cand)
    return {"key": key_of(cand), "candidate": cand, "objective": total,
            "terms": terms, "metrics": m, "results": results}


# -- the search ----------------------------------------------------------------------

def _log(out):
    return Path(out) / "evaluations.jsonl"


def load_log(out, ref=None):
    """The evaluations of a search by key, their metrics and objective
    recomputed from the stored releases and ``ref`` (so that a changed
    objective or reference table needs no new simulations)."""
    path = _log(out)
    if not path.exists():
        return {}
    ref = ref or references(out)
    rows = [json.loads(line) for line in path.read_text().splitlines()
            if line.strip()]
    for row in rows:
        if "results" in row:
            row["metrics"] = metrics(row["results"], ref)
            row["objective"], row["terms"] = objective(row["metrics"],
                                                       row["candidate"])
    return {row["key"]: row for row in rows}


def run(cands, out, ref, workers, done):
    """Evaluate the candidates not yet in the log; returns all rows."""
    rows = []
    for cand in cands:
        key = key_of(cand)
        if key in done:
            rows.append(done[key])
            continue
        try:
            row = evaluate(cand, ref, workers)
        except Exception as err:           # a failed candidate is recorded
            row = {"key": key, "candidate": cand, "objective": math.inf,
                   "error": f"{type(err).__name__}: {err}"}
        with open(_log(out), "a") as fh:
            fh.write(json.dumps(row) + "\n")
        done[key] = row
        rows.append(row)
        print(f"{len(done):4d} {row['objective']:10.2f} {_brief(cand)}",
              flush=True)
    return rows


def _brief(c):
    return (f"spring {c['k_soft']:.3g}/{c['k_stiff']:.3g} "
            f"{c['transition_deg']:.3f}+-{c['width_deg'] / 2:.3f} deg, "
            f"offset {1e3 * c['pivot_offset_m']:.2f} mm; sliders k "
            f"{', '.join(f'{k:.3g}' for k in c['k'])}, slip "
            f"{', '.join(f'{t:.3g}' for t in c['slip_nm'])} N m")


def spring_shapes(blade, shapes, cache):
    """Table-1 fits of spring shapes (k_stiff, transition_deg, width_deg),
    cached by shape."""
    out = []
    for k_stiff, transition, width in shapes:
        key = f"{k_stiff:.4g}_{transition:.4g}_{width:.4g}"
        if key not in cache:
            base = {"k_stiff": k_stiff, "transition_deg": transition,
                    "width_deg": width, "k_soft": 2.8e4,
                    "pivot_offset_m": 0.0126, "k": [1e5], "slip_nm": [0.0]}
            cache[key] = fit_table1(blade, base)
        out.append(cache[key])
    return out


def with_sliders(spring, k, slip):
    return dict({key: spring[key] for key in
                 ("k_soft", "k_stiff", "transition_deg", "width_deg",
                  "pivot_offset_m", "table1_deg")},
                k=[float(v) for v in k], slip_nm=[float(v) for v in slip])


def search(out, workers=2):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    blade = default_blade()
    ref = references(out, workers)
    done = load_log(out, ref)
    shape_file = out / "springs.json"
    cache = json.loads(shape_file.read_text()) if shape_file.exists() else {}
    # stage 2a: slider sets on today's spring shape
    today = spring_shapes(blade, [(1.50e6, 0.600, 0.224)], cache)[0]
    shape_file.write_text(json.dumps(cache, indent=1))
    # slider 1 a damper (small slip torque), slider 2 a stiffener that
    # holds at the small force and slides at the large one (or none)
    grid = [with_sliders(today, (k1, k2), (t1, t2))
            for t1, t2 in itertools.product((5.0, 12.0, 25.0),
                                            (0.0, 60.0, 150.0, 300.0))
            for k1, k2 in itertools.product((5e4, 1.5e5), (6e4, 1.5e5))
            if not (t2 == 0.0 and k2 != 6e4)]
    rows = run(grid, out, ref, workers, done)
    best = sorted((r for r in rows if math.isfinite(r["objective"])),
                  key=lambda r: r["objective"])[:3]
    # stage 2b: spring shapes around the best slider sets (the soft
    # region's extent sets the depression, its width the transition)
    shapes = [(1.5e6, tr, w) for tr in (0.6, 0.65, 0.7, 0.75)
              for w in (0.1, 0.3)]
    springs = spring_shapes(blade, shapes, cache)
    shape_file.write_text(json.dumps(cache, indent=1))
    run([with_sliders(s, b["candidate"]["k"], b["candidate"]["slip_nm"])
         for b in best for s in springs], out, ref, workers, done)
    champion = min((r for r in done.values()
                    if math.isfinite(r["objective"])),
                   key=lambda r: r["objective"])
    # stage 2c: Nelder-Mead from the best candidate on the sliders (log k,
    # log slip) and the spring's transition and width [deg]; every spring
    # shape gets its Table-1 fit
    c0 = champion["candidate"]
    n = len(c0["k"])
    x0 = np.concatenate([np.log(c0["k"]),
                         np.log(np.maximum(c0["slip_nm"], 1.0)),
                         [c0["transition_deg"], c0["width_deg"]]])

    def f(x):
        transition = float(np.clip(x[-2], 0.3, 1.2))
        width = float(np.clip(x[-1], 0.02, 1.9 * transition))
        spring = spring_shapes(blade, [(c0["k_stiff"], round(transition, 4),
                                        round(width, 4))], cache)[0]
        shape_file.write_text(json.dumps(cache, indent=1))
        cand = with_sliders(spring, np.exp(x[:n]), np.exp(x[n:2 * n]))
        return run([cand], out, ref, workers, done)[0]["objective"]

    steps = np.concatenate([np.full(2 * n, 0.4), [0.05, 0.08]])
    minimize(f, x0, method="Nelder-Mead",
             options={"maxfev": 50, "xatol": 0.02, "fatol": 0.5,
                      "initial_simplex": np.vstack(
                          [x0, x0 + np.diag(steps)])})
    show(out)


def show(out, top=10):
    rows = sorted((r for r in load_log(out).values()
                   if math.isfinite(r["objective"])),
                  key=lambda r: r["objective"])
    for r in rows[:top]:
        m = r["metrics"]
        print(f"{r['objective']:8.2f} {_brief(r['candidate'])}")
        print(f"         share 150 N {np.round(m['share_150'], 2)}, 1000 N "
              f"{np.round(m['share_1000'], 2)}; Mod/Lin2-1 "
              f"{np.round(100 * np.array(m['mod_lin2_150']), 1)} %, dip "
              f"{100 * m['dip']:+.1f} %; zeta Mod/Lin "
              f"{m['mod_over_lin_damping_150']:.2f} (150 N), "
              f"{m['mod_over_lin_damping_1000']:.2f} (1000 N); LS/Mod "
              f"1000 N {m['linstiff_over_mod_damping_1000']:.2f}; Table 1 "
              f"{np.round(r['candidate']['table1_deg'], 3)}")
        worst = sorted(r["terms"].items(), key=lambda kv: -kv[1])[:3]
        print("         largest terms: " + "; ".join(
            f"{k} {v:.1f}" for k, v in worst))
    return rows


def attachment_toml(cand, lever=0.04):
    """The ``[attachment.default]`` table of a candidate, its slip torques
    as friction coefficients ``mu = T / (N lever)`` at the centrifugal
    force N at the pivot at the nominal speed (so that they scale with it,
    as the loop is pressed into its casing)."""
    blade = default_blade()
    model = build_model(blade, candidate_config("ModNoFrict", cand))
    axial = model.root.axial_force(model)
    mu = [t / (axial * lever) for t in cand["slip_nm"]]
    base = load_configurations()["Mod"].rom
    return "\n".join([
        "[attachment.default]",
        f"pivot_m = {base.pivot:.2f}",
        f"pivot_offset_m = {cand['pivot_offset_m']:.5f}",
        f"root_end_m = {base.root_end:.2f}",
        f"n_root_elements = {base.n_root}",
        f"spring = {{ k_soft = {cand['k_soft']:.4g}, k_stiff = "
        f"{cand['k_stiff']:.4g}, transition_deg = "
        f"{cand['transition_deg']:.4f}, width_deg = "
        f"{cand['width_deg']:.4f}, center_deg = "
        f"{cand.get('center_deg', 0.0):.4f} }}",
        f"friction = {{ k = [{', '.join(f'{k:.4g}' for k in cand['k'])}], "
        f"mu = [{', '.join(f'{m:.5g}' for m in mu)}], lever_m = "
        f"{lever:g} }}",
        f"# slip torques {', '.join(f'{t:.4g}' for t in cand['slip_nm'])} "
        f"N m at N = {axial:.6g} N (44.4 rad/s)"])


# -- judged by full studies (the second search) ---------------------------------

def configurations_file(cand, path):
    """The shipped configurations file with the candidate's attachment
    table, written to ``path``."""
    from rotorlag.inputs.configurations import default_configurations_path
    text = default_configurations_path().read_text()
    start = text.index("[attachment.default]")
    end = text.index("[config.", start)
    Path(path).write_text(text[:start] + attachment_toml(cand) + "\n\n"
                          + text[end:])


def studies(springs, out, steps=STEPS_PER_PERIOD, sliders=None):
    """The second and third searches: for each spring (transition, width
    [deg], k_stiff [N m/rad], optional fixed centre [deg]) with the
    default's sliders or ``sliders`` ((k1, k2) [N m/rad], (T1, T2) [N m]),
    Table 1 solved (with the centre, unless fixed), then a full default
    study at ``steps`` a period whose verdicts of the 31 findings are the
    judgement. One line per candidate in ``OUT/studies.jsonl`` (resumable);
    about 65 s a candidate on 2 cores."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "studies.jsonl"
    done = ({json.loads(line)["name"] for line in log.read_text().splitlines()}
            if log.exists() else set())
    mod = load_configurations()["Mod"]
    model = build_model(default_blade(), mod)
    if sliders is None:
        sliders = {"k": [float(k) for k in mod.rom.friction.k],
                   "slip_nm": [float(t) for t in model.root.attachment
                               .slip_torques(model.root.axial_force(model))]}
        tag = ""
    else:
        sliders = {"k": list(sliders[0]), "slip_nm": list(sliders[1])}
        tag = "_s" + "_".join(f"{v:g}" for v in sliders["k"]
                              + sliders["slip_nm"])
    for spring in springs:
        transition, width, k_stiff = spring[:3]
        fixed = spring[3] if len(spring) > 3 else None
        name = f"t{transition:g}_w{width:g}_k{k_stiff:g}" + (
            "" if fixed is None else f"_c{fixed:g}") + tag
        if name in done:
            continue
        cand = dict(sliders, k_stiff=k_stiff, transition_deg=transition,
                    width_deg=width)
        if fixed is None:
            cand = fit_table1(default_blade(), cand,
                              start=(3.0e4, 0.0090, 0.09), center=True)
        else:
            cand = fit_table1(default_blade(), dict(cand, center_deg=fixed),
                              start=(3.4e4, 0.0091))
        configurations_file(cand, out / f"{name}.toml")
        subprocess.run(["rotorlag", "study", "--configs",
                        str(out / f"{name}.toml"), "--out", str(out / name),
                        "--steps-per-period", str(steps)],
                       capture_output=True, check=False)
        report = out / name / "comparison.md"
        text = report.read_text() if report.exists() else ""
        verdicts = [line.split("**")[1] for line in text.splitlines()
                    if line.startswith("## ") and "**" in line]
        counts = re.search(r"(\d+) not reproduced, (\d+) partly, (\d+) "
                           r"reproduced", text)
        record = {"name": name, "candidate": cand, "verdicts": verdicts,
                  "not_partly_reproduced": ([int(c) for c in counts.groups()]
                                            if counts else None)}
        with log.open("a") as f:
            f.write(json.dumps(record) + "\n")
        print(name, record["not_partly_reproduced"],
              np.round(cand["table1_deg"], 4), flush=True)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)
    t = sub.add_parser("table1", help="solve k_soft and the offset")
    t.add_argument("--k-stiff", type=float, default=1.5e6)
    t.add_argument("--transition", type=float, default=0.6)
    t.add_argument("--width", type=float, default=0.224)
    s = sub.add_parser("search", help="coarse-to-fine search")
    s.add_argument("--out", default="tune")
    s.add_argument("--workers", type=int, default=2)
    t.add_argument("--center", action="store_true",
                   help="fit the soft region's centre too (all three angles)")
    v = sub.add_parser("studies", help="springs judged by full studies")
    v.add_argument("springs", nargs="+", metavar="T,W,KSTIFF[,CENTRE]",
                   help="transition and width [deg], k_stiff [N m/rad], a "
                        "fixed centre [deg] (default: fitted)")
    v.add_argument("--out", default="tune-studies")
    v.add_argument("--steps", type=int, default=STEPS_PER_PERIOD)
    v.add_argument("--sliders", metavar="K1,K2,T1,T2",
                   help="slider stiffnesses [N m/rad] and slip torques [N m] "
                        "(default: the default set's)")
    w = sub.add_parser("show", help="the best candidates of a search")
    w.add_argument("--out", default="tune")
    w.add_argument("--top", type=int, default=10)
    w.add_argument("--toml", action="store_true",
                   help="print the best one as a configurations table")
    args = p.parse_args(argv)
    if args.command == "table1":
        c = fit_table1(default_blade(), {
            "k_stiff": args.k_stiff, "transition_deg": args.transition,
            "width_deg": args.width, "k_soft": 2.8e4,
            "pivot_offset_m": 0.0126, "k": [1e5], "slip_nm": [0.0]},
            start=(2.8e4, 0.0126, 0.09), center=args.center)
        print(f"k_soft {c['k_soft']:.5g} N m/rad, pivot offset "
              f"{1e3 * c['pivot_offset_m']:.3f} mm, centre "
              f"{c.get('center_deg', 0.0):+.4f} deg; sweep angles "
              f"{np.round(c['table1_deg'], 4)} deg at 8, 14, 20 deg (Table "
              f"1: {list(TABLE_1.values())})")
    elif args.command == "search":
        search(args.out, args.workers)
    elif args.command == "studies":
        sliders = None
        if args.sliders:
            k1, k2, t1, t2 = (float(x) for x in args.sliders.split(","))
            sliders = ((k1, k2), (t1, t2))
        studies([[float(x) for x in text.split(",")] for text in args.springs],
                args.out, args.steps, sliders)
    else:
        rows = show(args.out, args.top)
        if args.toml and rows:
            print(attachment_toml(rows[0]["candidate"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
