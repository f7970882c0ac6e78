"""Study speed: wall time of the five-configuration study with 1 and 2
local worker processes, per point and against the aims of issue 14 (on 2
cores: the full default study, 130 points, in at most 60 s, the quick one
in at most 15 s).

    PYTHONPATH=. python3 benchmarks/bench_study.py            # --quick grid (30 points)
    PYTHONPATH=. python3 benchmarks/bench_study.py --full     # the 130-point default study
    PYTHONPATH=. python3 benchmarks/bench_study.py --workers 2
    PYTHONPATH=. python3 benchmarks/bench_study.py --workers 2 --dask

``--dask`` also runs the study on a Dask LocalCluster of as many worker
processes (one thread each) and prints the ratio to the local processes,
the bytes a point sends back (its JSON record) and an estimate of a
10 000-point study on 100 workers from the measured per-point CPU time.

Each run starts from an empty output directory (nothing resumed); the
report (figures, Table 1) is not included.
"""
import argparse
import statistics
import tempfile
import time
from pathlib import Path

from rotorlag.study import run_study

AIM = {"full": 60.0, "quick": 15.0}         # s, on 2 cores


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--full", action="store_true")
    parser.add_argument("--workers", type=int, nargs="*", default=[1, 2])
    parser.add_argument("--dask", action="store_true")
    args = parser.parse_args()
    print(f"{'grid':6s} {'workers':>7s} {'points':>6s} {'wall [s]':>9s} "
          f"{'per point [s]':>13s} {'point CPU median [s]':>20s} "
          f"{'vs aim':>7s}")
    for workers in args.workers:
        with tempfile.TemporaryDirectory() as tmp:
            start = time.perf_counter()
            records = run_study(Path(tmp) / "study", quick=not args.full,
                                workers=workers, progress=False)
            wall = time.perf_counter() - start
        times = [r["wall_time_s"] for r in records if r.get("wall_time_s")]
        grid = "full" if args.full else "quick"
        ratio = f"{wall / AIM[grid]:.2f}x"
        print(f"{grid:6s} {workers:7d} {len(records):6d} {wall:9.1f} "
              f"{wall / len(records):13.2f} {statistics.median(times):20.2f} "
              f"{ratio:>7s}", flush=True)
        if args.dask:
            dask_study(args, workers, wall, times)


def dask_study(args, workers, local_wall, times):
    """The same study on a LocalCluster; the 10 000-point estimate."""
    import json
    from distributed import LocalCluster
    with LocalCluster(n_workers=workers, threads_per_worker=1,
                      processes=True, dashboard_address=None) as cluster, \
            tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        records = run_study(Path(tmp) / "study", quick=not args.full,
                            scheduler=cluster.scheduler_address,
                            progress=False)
        wall = time.perf_counter() - start
        sizes = [len(p.read_bytes())
                 for p in (Path(tmp) / "study" / "points").glob("*.json")]
    sent = sum(len(json.dumps(r, default=str)) for r in records) / len(records)
    print(f"dask   {workers:7d} {len(records):6d} {wall:9.1f} "
          f"{wall / len(records):13.2f}   (LocalCluster: {wall / local_wall:.2f}"
          f" x the local processes; a point's record {sent / 1e3:.1f} kB, its"
          f" file {statistics.mean(sizes) / 1e3:.1f} kB)")
    cpu = statistics.mean(times)
    # 10 000 points on 100 workers: the per-point CPU time of this run,
    # this run's Dask overhead per point and worker, and the records sent
    # to one scheduler over 100 MB/s
    overhead = max(wall * workers / len(records) - cpu, 0.0)
    estimate = 10_000 / 100 * (cpu + overhead) + 10_000 * sent / 100e6
    print(f"estimate, 10 000 points on 100 workers: {estimate / 60:.1f} min "
          f"({cpu:.2f} s CPU and {overhead:.2f} s Dask overhead a point, "
          f"{10_000 * sent / 1e6:.0f} MB of records)")


if __name__ == "__main__":
    main()
