"""The describing-function map of a study: lag frequency and damping of
every configuration over collective x tip lead amplitude
(:func:`rotorlag.analysis.backbone.backbone`), in seconds, beside the
time-domain study (``rotorlag study --backbone``). Written to
``backbone.csv`` and ``backbone_map.png`` in the study's directory.
"""
from __future__ import annotations

import csv
import math
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from rotorlag.analysis.backbone import backbone
from rotorlag.physics.linear import one_blas_thread

#: Default tip lead amplitudes of the map [m] (the release tests' cycles
#: span about 0.004-0.23 m at 150 and 1000 N).
AMPLITUDES = tuple(float(a) for a in np.geomspace(0.002, 0.2, 12))

COLUMNS = ["config", "collective_deg", "amplitude_m", "frequency_hz",
           "frequency_per_rev", "damping_ratio", "joint_amplitude_deg",
           "sticking_fraction", "status"]


def _one(task):
    with one_blas_thread():
        return _rows(*task)


def _rows(blade, config, collective_deg, amplitudes, n_elements):
    try:
        result = backbone(blade, config, math.radians(collective_deg),
                          amplitudes, n_elements)
    except Exception as err:        # recorded, the map goes on
        return [{"config": config.name, "collective_deg": collective_deg,
                 "amplitude_m": a, "status": f"failed: "
                 f"{type(err).__name__}: {err}"} for a in amplitudes]
    d = result.to_dict()
    rows = []
    for i, a in enumerate(d["amplitude_m"]):
        rows.append({
            "config": config.name, "collective_deg": collective_deg,
            "amplitude_m": a, "frequency_hz": d["frequency_hz"][i],
            "frequency_per_rev": d["frequency_per_rev"][i],
            "damping_ratio": d["damping_ratio"][i],
            "joint_amplitude_deg": (d["joint_amplitude_deg"] or [None] *
                                    len(d["amplitude_m"]))[i],
            "sticking_fraction": (d["sticking_fraction"] or [None] *
                                  len(d["amplitude_m"]))[i],
            "status": "ok"})
    return rows


def backbone_map(blade, configs, collectives_deg, amplitudes=AMPLITUDES,
                 n_elements=9, workers=None):
    """Rows (:data:`COLUMNS`) of every configuration in ``configs`` (a list
    of :class:`Configuration` with numeric factors) at every collective
    [deg] and tip amplitude [m]; ``workers`` local processes (default the
    CPU count, 1 in this process). A configuration and collective that
    fails is recorded with its error in ``status``."""
    tasks = [(blade, config, float(c), list(amplitudes), n_elements)
             for config in configs for c in collectives_deg]
    workers = os.cpu_count() if workers is None else workers
    if workers == 1 or len(tasks) == 1:
        parts = [_one(t) for t in tasks]
    else:
        with ProcessPoolExecutor(min(workers, len(tasks))) as pool:
            parts = list(pool.map(_one, tasks))
    return [row for part in parts for row in part]


def write_backbone_map(out, rows):
    """``backbone.csv`` and ``backbone_map.png`` (frequency and damping
    over collective, one line per amplitude, a panel pair per
    configuration) in the directory ``out``; returns their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = out / "backbone.csv"
    with open(table, "w", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k) for k in COLUMNS})
    from rotorlag.plots import finish, pyplot
    plt = pyplot()
    names = list(dict.fromkeys(r["config"] for r in rows))
    fig, axes = plt.subplots(2, len(names), figsize=(3.2 * len(names), 6),
                             sharey="row", squeeze=False)
    amplitudes = sorted({r["amplitude_m"] for r in rows})
    colours = plt.get_cmap("viridis")(np.linspace(0, 1, len(amplitudes)))
    for k, name in enumerate(names):
        for a, colour in zip(amplitudes, colours):
            sel = [r for r in rows if r["config"] == name and
                   r["amplitude_m"] == a and r["status"] == "ok"]
            x = [r["collective_deg"] for r in sel]
            axes[0, k].plot(x, [r["frequency_per_rev"] for r in sel],
                            color=colour, label=f"{a:.3g} m")
            axes[1, k].plot(x, [r["damping_ratio"] for r in sel],
                            color=colour)
        axes[0, k].set_title(name)
        axes[1, k].set_xlabel("collective [deg]")
    axes[0, 0].set_ylabel("lag frequency [/rev]")
    axes[1, 0].set_ylabel("damping ratio [-]")
    axes[0, -1].legend(title="tip lead amplitude", fontsize=7,
                       loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.suptitle("describing-function map of the lag mode")
    figure = out / "backbone_map.png"
    finish(fig, figure)
    return {"table": table, "figure": figure}
