"""Timing helper shared by the benchmark scripts (they run as
``PYTHONPATH=. python3 benchmarks/bench_*.py``, so this directory is on the
path)."""
import time


def best(function, repeat):
    """The fastest of ``repeat`` calls of ``function`` [s] (the machine's
    timing noise is +-30 %)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def timed(function, key, spent):
    """``function`` wrapped to add its wall time [s] to ``spent[key]``
    (the benchmarks' shares of Python callbacks)."""
    def wrapper(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return function(*args, **kwargs)
        finally:
            spent[key] += time.perf_counter() - t0
    return wrapper
