"""The five-configuration study's report (paper section 5): figures 19, 20
and 21 from the study's points, Table 1 and Fig. 16 from trims and
linearizations, and the written comparison of the paper's findings with
ours.

The figures and findings use the damped-sine fit of the release record
(the better short-record estimator, :mod:`rotorlag.identification`); the
paper's own estimators (interpolated FFT and three-period logarithmic
decrement) are drawn as thin markers beside it and tabulated in
``summary.csv``.
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

#: The paper's forces: small and large amplitude [N].
SMALL, LARGE = 150.0, 1000.0
#: Plot order and colours of the configurations.
STYLE = {"Lin": "C0", "Lin2": "C1", "Mod": "C3", "ModNoFrict": "C2",
         "ModLinStiff": "C4"}
#: The paper's soft-regime window of collective [deg] (Mod's frequency
#: depression, ModLinStiff equal to Mod).
WINDOW = (12.0, 15.0)
#: Relative difference within which two configurations tie.
TIE = 1e-3


def _fit_per_rev(row):
    f, fhz = row.get("frequency_per_rev"), row.get("frequency_hz")
    fit = row.get("fit_frequency_hz")
    if f is None or not fhz or fit is None:
        return None
    return fit * f / fhz


class Curves:
    """Study rows indexed by (config, force) -> sorted arrays over
    collective of a quantity."""

    def __init__(self, rows):
        self.rows = [r for r in rows if r.get("status") == "ok"]

    def series(self, config, force, key):
        pts = sorted((float(r["collective_deg"]), self.value(r, key))
                     for r in self.rows
                     if r["config"] == config and float(r["force_n"]) == force)
        pts = [(c, v) for c, v in pts if v is not None]
        if not pts:
            return np.zeros(0), np.zeros(0)
        c, v = zip(*pts)
        return np.array(c), np.array(v, float)

    @staticmethod
    def value(row, key):
        if key == "fit_frequency_per_rev":
            return _fit_per_rev(row)
        v = row.get(key)
        return None if v in (None, "") else float(v)

    def at(self, config, force, key, collectives):
        """Values at the given collectives (nan where missing)."""
        c, v = self.series(config, force, key)
        lookup = dict(zip(np.round(c, 6), v))
        return np.array([lookup.get(round(float(x), 6), np.nan)
                         for x in collectives])

    def collectives(self, force, configs):
        """Collectives where every one of ``configs`` has a point."""
        sets = [set(np.round(self.series(name, force, "frequency_hz")[0], 6))
                for name in configs]
        return np.array(sorted(set.intersection(*sets))) if sets else []

    def configs(self):
        names = {r["config"] for r in self.rows}
        return [n for n in STYLE if n in names] + sorted(names - set(STYLE))

    def forces(self):
        return sorted({float(r["force_n"]) for r in self.rows})


# -- figures -------------------------------------------------------------------

def _figure(curves, key, paper_key, ylabel, title, path):
    from .plots import _finish, _pyplot
    plt = _pyplot()
    forces = curves.forces()
    fig, axes = plt.subplots(1, max(len(forces), 1), figsize=(
        5.2 * max(len(forces), 1), 4.0), squeeze=False)
    for ax, force, letter in zip(axes[0], forces, "abcd"):
        for name in curves.configs():
            color = STYLE.get(name)
            c, v = curves.series(name, force, key)
            if len(c):
                ax.plot(c, v, "o-", ms=3, color=color, label=name)
            if paper_key:
                c, v = curves.series(name, force, paper_key)
                if len(c):
                    ax.plot(c, v, "x", ms=4, color=color, alpha=0.5)
        ax.set_xlabel("collective pitch [deg]")
        ax.set_ylabel(ylabel)
        ax.set_title(f"{title} ({letter}) tip force {force:g} N", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return _finish(fig, path)


def plot_frequency(curves, path=None):
    """Fig. 19: lag frequency [/rev] over collective, one panel a force
    (lines: fit; crosses: the paper's interpolated FFT)."""
    return _figure(curves, "fit_frequency_per_rev", "frequency_per_rev",
                   "lead-lag frequency [1/rev]", "Fig. 19", path)


def plot_damping(curves, path=None):
    """Fig. 20: lag damping ratio over collective (lines: fit; crosses:
    three-period log decrement)."""
    return _figure(curves, "fit_damping_ratio", "damping_ratio",
                   "damping ratio [-]", "Fig. 20", path)


def plot_friction(curves, path=None):
    """Fig. 21: friction work over the initial energy (lines), and the
    friction share of the energy dissipated in the record (dashed)."""
    from .plots import _finish, _pyplot
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for name in curves.configs():
        for force, marker in ((SMALL, "o"), (LARGE, "s")):
            c, v = curves.series(name, force, "friction_work_ratio")
            if len(c) and np.any(v > 0):
                color = STYLE.get(name)
                ax.plot(c, v, marker + "-", ms=3, color=color,
                        label=f"{name} {force:g} N")
                c2, v2 = curves.series(name, force,
                                       "friction_share_of_dissipation")
                ax.plot(c2, v2, marker + "--", ms=2, color=color, alpha=0.5)
    ax.set_xlabel("collective pitch [deg]")
    ax.set_ylabel("friction work / initial energy [-]")
    ax.set_title("Fig. 21 (dashed: friction share of the energy "
                 "dissipated)", fontsize=9)
    ax.set_ylim(0, 1)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    fig.tight_layout()
    return _finish(fig, path)


# -- Table 1 and Fig. 16: trims and linearizations ------------------------------

def sweep_and_modes(blade, configurations, collectives=(8.0, 14.0, 20.0),
                    n_elements=9):
    """Table 1 and Fig. 16: for each collective [deg], the hover trim of
    the frictionless joint model (ModNoFrict), its joint (sweep) angle, and
    the fundamental lag mode with the joint free (spring tangent) and
    locked at that angle (ModLocked). Returns a list of dicts."""
    from .aero import AeroSettings
    from .modal import modal_analysis
    from .trim import hover_trim
    out = []
    for deg in collectives:
        theta = math.radians(deg)
        free = configurations["ModNoFrict"].model(
            blade, None, theta, n_elements, aero=AeroSettings())
        hover_trim(blade, theta, model=free)
        angle = free.root.angle(free)
        locked = configurations["ModLocked"].model(
            blade, None, theta, n_elements, aero=AeroSettings(),
            lock_angle=angle)
        hover_trim(blade, theta, model=locked)
        row = {"collective_deg": float(deg),
               "sweep_angle_deg": math.degrees(angle)}
        for name, model in (("free", free), ("locked", locked)):
            res = modal_analysis(blade, model=model)
            i = res.index("lag1")
            row[name] = {"frequency_per_rev": float(res.frequency_per_rev[i]),
                         "damping_ratio": float(res.damping_ratio[i]),
                         "shape": {k: np.asarray(v).tolist() for k, v in
                                   res.shape("lag1", "lag").items()
                                   if k in ("r", "flap", "lag")}}
            row[name]["tip_flap_per_lag"] = row[name]["shape"]["flap"][-1]
        out.append(row)
    return out


def plot_mode_shapes(rows, path=None):
    """Fig. 16: flap deflection of the fundamental lag mode at unit tip
    lag, joint free (a) and locked at the trim angle (b)."""
    from .plots import _finish, _pyplot
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, name, letter in zip(axes, ("free", "locked"), "ab"):
        for row in rows:
            s = row[name]["shape"]
            ax.plot(s["r"], s["flap"], label=f"{row['collective_deg']:g} deg")
        ax.set_xlabel("radius [m]")
        ax.set_title(f"Fig. 16 ({letter}) joint {name}", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel("flap per unit tip lag [-]")
    fig.tight_layout()
    return _finish(fig, path)


# -- the findings ------------------------------------------------------------

PAPER_TABLE_1 = {8.0: 0.509, 14.0: 0.046, 20.0: -0.515}


def _verdict(ok, partly=False):
    return "reproduced" if ok else ("partly" if partly else "not reproduced")


def _fmt(values, digits=3):
    return ", ".join(f"{v:.{digits}f}" for v in values)


def findings(curves, table1=None):
    """The paper's findings of section 5, each checked against the study
    (and, with ``table1`` from :func:`sweep_and_modes`, the mode-shape
    finding of Fig. 16): a list of dicts (``finding``, ``verdict``,
    ``ours``, ``criterion``). A finding whose points are missing is ``not
    evaluated``."""
    out = []

    def add(finding, criterion, compute):
        try:
            verdict, ours = compute()
        except _Missing as missing:
            verdict, ours = "not evaluated", f"missing points: {missing}"
        out.append({"finding": finding, "criterion": criterion,
                    "verdict": verdict, "ours": ours})

    f, z = "fit_frequency_per_rev", "fit_damping_ratio"

    def grid(force, names, window=None):
        c = curves.collectives(force, names)
        if window is not None:
            c = np.array([x for x in c if window[0] <= x <= window[1]])
        if len(c) == 0:
            raise _Missing(f"{', '.join(names)} at {force:g} N"
                           + (f", {window[0]:g}-{window[1]:g} deg"
                              if window else ""))
        return c

    def lin_highest():
        names = curves.configs()
        if "Lin" not in names or len(names) < 2:
            raise _Missing("Lin and the other configurations")
        c = grid(SMALL, names)
        lin = curves.at("Lin", SMALL, f, c)
        others = np.nanmax([curves.at(n, SMALL, f, c) for n in names
                            if n != "Lin"], axis=0)
        highest = bool(np.all(lin > others))
        falling = bool(np.all(np.diff(lin) < 1e-4))
        return (_verdict(highest and falling, highest or falling),
                f"Lin {_fmt(lin)} /rev at {_fmt(c, 0)} deg; highest "
                f"everywhere: {highest}; falling: {falling}")

    add("Lin has the highest frequency, falling with collective (150 N)",
        "Lin above every other configuration at every collective, and "
        "non-increasing", lin_highest)

    def mod_near_lin2():
        c = grid(SMALL, ["Mod", "Lin2"])
        rel = curves.at("Mod", SMALL, f, c) / curves.at("Lin2", SMALL, f, c) \
            - 1
        near = bool(np.all(np.abs(rel) < 0.02))
        inside = np.array([WINDOW[0] <= x <= WINDOW[1] for x in c])
        # a dip needs at least two collectives inside and two outside
        if inside.sum() >= 2 and (~inside).sum() >= 2:
            dip = float(rel[inside].mean() - rel[~inside].mean())
            depression = dip < -0.005
            dip_text = f"; mean Mod/Lin2 - 1 inside minus outside " \
                       f"{WINDOW[0]:g}-{WINDOW[1]:g} deg: {100 * dip:+.2f} %"
        else:
            depression, dip_text = False, ("; the grid does not resolve the "
                                           "window (two points inside and "
                                           "two outside needed)")
        return (_verdict(near and depression, near),
                f"Mod/Lin2 - 1 = {_fmt(100 * rel, 2)} % at {_fmt(c, 0)} deg"
                f"{dip_text}")

    add("Mod near Lin2, with a frequency depression at 12-15 deg (150 N)",
        "|Mod/Lin2 - 1| < 2 % everywhere; depression: Mod/Lin2 inside the "
        "window at least 0.5 % below its mean outside", mod_near_lin2)

    def linstiff_equal():
        c = grid(SMALL, ["Mod", "ModLinStiff"], WINDOW)
        rel = curves.at("ModLinStiff", SMALL, f, c) / curves.at(
            "Mod", SMALL, f, c) - 1
        return (_verdict(bool(np.all(np.abs(rel) < 0.01))),
                f"ModLinStiff/Mod - 1 = {_fmt(100 * rel, 2)} % at "
                f"{_fmt(c, 0)} deg")

    add("ModLinStiff equals Mod in frequency at 12-15 deg (150 N)",
        "within 1 %", linstiff_equal)

    def nofrict():
        c = grid(SMALL, ["Mod", "ModNoFrict"])
        small = curves.at("ModNoFrict", SMALL, f, c) / curves.at(
            "Mod", SMALL, f, c) - 1
        cl = grid(LARGE, ["Mod", "ModNoFrict"])
        large = curves.at("ModNoFrict", LARGE, f, cl) / curves.at(
            "Mod", LARGE, f, cl) - 1
        below = bool(np.all(small < 0))
        equal = bool(np.all(np.abs(large) < 0.02))
        return (_verdict(below and equal, below or equal),
                f"ModNoFrict/Mod - 1: 150 N {_fmt(100 * small, 1)} %, "
                f"1000 N {_fmt(100 * large, 1)} %")

    add("ModNoFrict below Mod for the small force, equal for the large",
        "below at every collective (150 N); within 2 % (1000 N)", nofrict)

    def mod_four_lin():
        c = grid(SMALL, ["Mod", "Lin"])
        low = c[0]
        ratio = float(curves.at("Mod", SMALL, z, [low])[0]
                      / curves.at("Lin", SMALL, z, [low])[0])
        return (_verdict(3.0 <= ratio <= 5.0, 2.0 <= ratio),
                f"zeta Mod / zeta Lin = {ratio:.2f} at {low:g} deg")

    add("Mod damping about four times Lin at low collective (150 N)",
        "ratio 3-5 at the lowest collective (partly: >= 2)", mod_four_lin)

    def extreme(name, pick, label):
        def compute():
            shares, texts = [], []
            names = curves.configs()
            if name not in names or len(names) < 2:
                raise _Missing(f"{name} and the other configurations")
            for force in curves.forces():
                c = grid(force, names)
                values = np.array([curves.at(n, force, z, c) for n in names])
                # ties count (ModLinStiff is Mod where the spring is soft)
                mine = values[names.index(name)]
                share = float(np.mean(np.abs(mine - pick(values, axis=0))
                                      <= TIE * np.abs(mine)))
                shares.append(share)
                texts.append(f"{force:g} N: {label} at "
                             f"{100 * share:.0f} % of {len(c)} collectives "
                             f"(zeta {_fmt(values[names.index(name)])})")
            return (_verdict(min(shares) > 0.5, max(shares) > 0.5),
                    "; ".join(texts))
        return compute

    add("ModLinStiff has the highest damping",
        "highest of all (ties within 0.1 % included) at most collectives "
        "(> 50 %) at both forces (partly: at one)",
        extreme("ModLinStiff", np.max, "highest"))
    add("ModNoFrict has the lowest damping",
        "lowest of all (ties within 0.1 % included) at most collectives "
        "(> 50 %) at both forces (partly: at one)",
        extreme("ModNoFrict", np.min, "lowest"))

    def friction_share():
        c = grid(SMALL, ["Mod"], (8.0, 14.0))
        ratio = curves.at("Mod", SMALL, "friction_work_ratio", c)
        level = bool(np.all((ratio > 0.75) & (ratio < 0.95)))
        call = grid(SMALL, ["Mod"])
        rall = curves.at("Mod", SMALL, "friction_work_ratio", call)
        falls_collective = bool(rall[-1] < rall[0])
        cl = grid(LARGE, ["Mod"])
        rl = curves.at("Mod", LARGE, "friction_work_ratio", cl)
        common = [x for x in cl if x in set(call)]
        falls_force = bool(np.all(
            curves.at("Mod", LARGE, "friction_work_ratio", common)
            < curves.at("Mod", SMALL, "friction_work_ratio", common)))
        share = curves.at("Mod", SMALL, "friction_share_of_dissipation", c)
        return (_verdict(level and falls_collective and falls_force,
                         falls_collective or falls_force),
                f"friction work / initial energy (Mod, 150 N) "
                f"{_fmt(ratio, 2)} at {_fmt(c, 0)} deg, {_fmt(rall, 2)} over "
                f"{_fmt(call, 0)} deg; 1000 N {_fmt(rl, 2)}; falls with "
                f"collective: {falls_collective}, with force: {falls_force}; "
                f"friction share of the energy dissipated in the record "
                f"{_fmt(share, 2)}")

    add("Friction takes 80-90 % of the energy at 8-14 deg (150 N), less at "
        "higher collective and at the larger force",
        "Mod's friction work / initial energy in 0.75-0.95 at 8-14 deg, "
        "lower at the highest collective than the lowest, lower at 1000 N "
        "(partly: one of the trends)", friction_share)

    def lin_above():
        c = grid(SMALL, ["Lin", "Mod", "ModLinStiff"], (16.0, 90.0))
        lin = curves.at("Lin", SMALL, z, c)
        fr = np.nanmax([curves.at(n, SMALL, z, c)
                        for n in ("Mod", "ModLinStiff")], axis=0)
        above = lin > fr
        return (_verdict(bool(np.all(above)), bool(np.any(above))),
                f"zeta Lin {_fmt(lin, 4)} vs friction models (max) "
                f"{_fmt(fr, 4)} at {_fmt(c, 0)} deg")

    add("Lin damping above the friction models beyond about 16 deg (150 N)",
        "Lin above Mod and ModLinStiff at every collective >= 16 deg",
        lin_above)

    def coupling():
        if not table1:
            raise _Missing("Table 1 / Fig. 16 trims")
        free = np.array([abs(r["free"]["tip_flap_per_lag"]) for r in table1])
        locked = np.array([abs(r["locked"]["tip_flap_per_lag"])
                           for r in table1])
        c = [r["collective_deg"] for r in table1]
        return (_verdict(bool(np.all(free < locked)),
                         bool(np.any(free < locked))),
                f"|tip flap/lag| of the lag mode, free {_fmt(free)} vs "
                f"locked {_fmt(locked)} at {_fmt(c, 0)} deg")

    add("The joint reduces the flap-lag coupling of the fundamental lag "
        "mode (Fig. 16)", "|tip flap per tip lag| smaller with the joint "
        "free than locked at its trim angle, at every collective", coupling)
    return out


class _Missing(LookupError):
    pass


def comparison_markdown(items, table1=None):
    """The written comparison: one section per finding, and Table 1."""
    lines = ["# The paper's findings against this study", "",
             "Generated by rotorlag.report from the study's points. "
             "Frequencies "
             "and damping ratios are the damped-sine fit of the release "
             "record; the paper's FFT and log-decrement values are in "
             "summary.csv.", ""]
    counts = {}
    for item in items:
        counts[item["verdict"]] = counts.get(item["verdict"], 0) + 1
    lines.append("Verdicts: " + ", ".join(f"{v} {k}" for k, v in
                                          sorted(counts.items())))
    lines.append("")
    for i, item in enumerate(items, 1):
        lines += [f"## {i}. {item['finding']}: **{item['verdict']}**", "",
                  f"- criterion: {item['criterion']}",
                  f"- ours: {item['ours']}", ""]
    if table1:
        lines += ["## Table 1: static sweep angle of the joint in hover trim "
                  "(ModNoFrict)", "",
                  "| collective [deg] | ours [deg] | paper [deg] | lag mode "
                  "tip flap/lag, free | locked |", "|---|---|---|---|---|"]
        for row in table1:
            paper = PAPER_TABLE_1.get(row["collective_deg"])
            lines.append(
                f"| {row['collective_deg']:g} | {row['sweep_angle_deg']:+.3f}"
                f" | {'' if paper is None else f'{paper:+.3f}'} | "
                f"{row['free']['tip_flap_per_lag']:+.3f} | "
                f"{row['locked']['tip_flap_per_lag']:+.3f} |")
        lines.append("")
    return "\n".join(lines)


def write_table1(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["collective_deg", "sweep_angle_deg", "paper_deg",
                    "free_frequency_per_rev", "free_tip_flap_per_lag",
                    "locked_frequency_per_rev", "locked_tip_flap_per_lag"])
        for r in rows:
            w.writerow([r["collective_deg"], f"{r['sweep_angle_deg']:.5f}",
                        PAPER_TABLE_1.get(r["collective_deg"], ""),
                        f"{r['free']['frequency_per_rev']:.5f}",
                        f"{r['free']['tip_flap_per_lag']:.5f}",
                        f"{r['locked']['frequency_per_rev']:.5f}",
                        f"{r['locked']['tip_flap_per_lag']:.5f}"])


def write_report(out_dir, rows, blade=None, configurations=None,
                 table1_collectives=(8.0, 14.0, 20.0)):
    """Figures 19-21 from ``rows`` (:func:`rotorlag.study.summary_rows`),
    Table 1 and Fig. 16 (when ``blade`` and ``configurations`` are given:
    they need the ModNoFrict and ModLocked configurations), and
    ``comparison.md``. Returns the paths written."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    curves = Curves(rows)
    paths = {"fig19": out / "fig19_frequency.png",
             "fig20": out / "fig20_damping.png",
             "fig21": out / "fig21_friction.png",
             "comparison": out / "comparison.md"}
    from .plots import _pyplot
    close = _pyplot().close
    close(plot_frequency(curves, paths["fig19"]))
    close(plot_damping(curves, paths["fig20"]))
    close(plot_friction(curves, paths["fig21"]))
    table1 = None
    if blade is not None and configurations is not None \
            and {"ModNoFrict", "ModLocked"} <= set(configurations):
        table1 = sweep_and_modes(blade, configurations, table1_collectives)
        paths["table1"] = out / "table1.csv"
        paths["fig16"] = out / "fig16_mode_shapes.png"
        write_table1(paths["table1"], table1)
        close(plot_mode_shapes(table1, paths["fig16"]))
    paths["comparison"].write_text(comparison_markdown(
        findings(curves, table1), table1))
    return paths


# -- case scripts ---------------------------------------------------------------

#: The fast setting of the case scripts (what the tests run).
FAST = {"collectives": (8.0, 20.0), "forces": (SMALL,), "periods": 1.5,
        "steps_per_period": 60}


def run_case(configs, description, argv=None, table1=False):
    """Command line of a case script: the study of ``configs`` (default
    grid, or the fast one with ``--fast``) into ``--out``, then its
    figures, comparison and (``table1``) Table 1 and Fig. 16."""
    import argparse
    from .blade import default_blade
    from .configurations import load_configurations
    from .study import run_study, summary_rows
    parser = argparse.ArgumentParser(description=description)
    name = configs[0].lower() if len(configs) == 1 else "compare"
    parser.add_argument("--out", default=f"out/{name}")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--fast", action="store_true",
                        help="8 and 20 deg at 150 N, 1.5 periods, 60 steps "
                             "a period (for the tests)")
    args = parser.parse_args(argv)
    grid = FAST if args.fast else {}
    records = run_study(args.out, configs=list(configs),
                        collectives=grid.get("collectives"),
                        forces=grid.get("forces"),
                        periods=grid.get("periods"),
                        steps_per_period=grid.get("steps_per_period"),
                        workers=1 if args.fast else args.workers,
                        progress=False)
    rows = summary_rows(records)
    paths = write_report(args.out, rows, default_blade() if table1 else None,
                         load_configurations() if table1 else None,
                         grid.get("collectives", (8.0, 14.0, 20.0)))
    failed = [r for r in rows if r["status"] != "ok"]
    for row in rows:
        print(f"{row['config']:12s} {row['collective_deg']:5g} deg "
              f"{row['force_n']:6g} N: {row['status']}, "
              + (f"{_fit_per_rev(row):.4f}/rev, zeta "
                 f"{row['fit_damping_ratio']:.4f}" if row["status"] == "ok"
                 else str(row["error"])))
    print("wrote " + ", ".join(str(p) for p in paths.values()))
    return 1 if failed else 0
