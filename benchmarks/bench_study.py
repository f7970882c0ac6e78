"""Study speed: wall time of the five-configuration study with 1 and 2
local worker processes, per point and against the aim (the full default
study, 130 points, in under 5 minutes on 2 cores).

    PYTHONPATH=. python3 benchmarks/bench_study.py            # --quick grid (30 points)
    PYTHONPATH=. python3 benchmarks/bench_study.py --full     # the 130-point default study
    PYTHONPATH=. python3 benchmarks/bench_study.py --workers 2

Each run starts from an empty output directory (nothing resumed); the
report (figures, Table 1) is not included.
"""
import argparse
import statistics
import tempfile
import time
from pathlib import Path

from rotorlag.study import run_study

AIM = 300.0          # s, the full study on 2 cores


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--full", action="store_true")
    parser.add_argument("--workers", type=int, nargs="*", default=[1, 2])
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
        ratio = f"{wall / AIM:.2f}x" if args.full else ""
        print(f"{grid:6s} {workers:7d} {len(records):6d} {wall:9.1f} "
              f"{wall / len(records):13.2f} {statistics.median(times):20.2f} "
              f"{ratio:>7s}", flush=True)


if __name__ == "__main__":
    main()
