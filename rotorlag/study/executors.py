"""Where a study's points run: in this process, on local worker processes
(``concurrent.futures.ProcessPoolExecutor`` with ``spawn``: fresh
interpreters, nothing inherited from the parent's Exudyn systems) or on a
Dask cluster (``distributed.Client(address).get_executor()``), and the work
of one point: its release test, whose failure becomes a record with status
``failed``."""
from __future__ import annotations

import concurrent.futures
import datetime
import json
import math
import multiprocessing
import os
import signal
import socket
import sys
import threading
import time
import traceback

import numpy as np

from rotorlag.analysis.release import release_test, trim_reference
from rotorlag.errors import StudyError
from rotorlag.physics.linear import one_blas_thread


# one Exudyn solve at a time per process (a Dask worker with several
# threads would otherwise run them concurrently)
SOLVE_LOCK = threading.Lock()
INTERRUPTED = threading.Event()


def jsonable(value):
    def default(obj):
        if isinstance(obj, np.generic):
            return obj.item()
        if isinstance(obj, np.ndarray):
            return obj.tolist()
        raise TypeError(f"{type(obj).__name__} is not JSON serializable")
    return json.loads(json.dumps(value, default=default))


def now():
    return datetime.datetime.now(datetime.timezone.utc).isoformat(
        timespec="seconds")


def run_points(task):
    """Run the points of one configuration and collective (in a worker):
    the trim once (:func:`rotorlag.analysis.release.trim_reference`), then
    the release test of each force from it; returns their records. Any
    exception becomes the record of its point with status ``failed`` (a
    failed trim fails the point that tried it; the next one tries again;
    the trim's time counts to the first point's wall time). ``task`` is
    ``(inputs of each point, blade, config)``."""
    inputs_list, blade, config = task
    with one_blas_thread():
        return _run_points(inputs_list, blade, config)


def _run_points(inputs_list, blade, config):
    reference = None
    records = []
    for inputs in inputs_list:
        start = time.perf_counter()
        record = {"inputs": inputs, "status": "ok", "result": None,
                  "error": None, "traceback": None}
        collective = math.radians(inputs["collective_deg"])
        with SOLVE_LOCK:
            try:
                if reference is None:
                    reference = trim_reference(
                        blade, config, collective, inputs["n_elements"],
                        inputs.get("dynamic_inflow", False),
                        inputs["trim_state"])
                result = release_test(
                    blade, config, collective, inputs["force_n"],
                    periods=inputs["periods"],
                    steps_per_period=inputs["steps_per_period"],
                    n_elements=inputs["n_elements"],
                    dynamic_inflow=inputs.get("dynamic_inflow", False),
                    trim_state=inputs["trim_state"],
                    decay_periods=inputs["decay_periods"],
                    trimmed=reference)
                record["result"] = jsonable(result.to_dict())
            except Exception as err:
                if INTERRUPTED.is_set():  # Ctrl-C inside an Exudyn callback
                    raise KeyboardInterrupt from None
                record.update(status="failed",
                              error=f"{type(err).__name__}: {err}",
                              traceback=traceback.format_exc())
        record["wall_time_s"] = time.perf_counter() - start
        record["worker"] = f"{socket.gethostname()}:{os.getpid()}"
        record["finished"] = now()
        records.append(record)
    return records


def failed_record(inputs, err):
    text = f"{type(err).__name__}: {err}"
    if isinstance(err, concurrent.futures.process.BrokenProcessPool):
        text += " (a worker process died: crash or killed; rerun to retry)"
    return {"inputs": inputs, "status": "failed", "result": None,
            "error": text,
            "traceback": "".join(traceback.format_exception(err)),
            "wall_time_s": None, "worker": None, "finished": now()}


def worker_init():
    # Ctrl-C in a terminal reaches the whole process group: the parent
    # decides (cancels and stops the pool), the workers ignore it
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class Pool:
    """Local processes (spawn: a fresh interpreter, no state inherited from
    the parent's Exudyn systems), a Dask cluster, or in-process (None)."""

    def __init__(self, workers, scheduler):
        self.client = None
        self.executor = None
        self.queued, self.futures = [], {}
        if scheduler:
            try:
                import distributed
            except ImportError:
                raise StudyError("--scheduler needs Dask: pip install "
                                 "rotorlag[dask]") from None
            try:
                self.client = distributed.Client(scheduler, timeout="20s")
            except Exception as err:       # OSError, TimeoutError, bad URL
                raise StudyError(f"--scheduler {scheduler}: cannot connect "
                                 f"({type(err).__name__}: {err})") from None
            self.executor = self.client.get_executor(pure=False)
            self.description = f"on the Dask scheduler {scheduler}"
        elif workers > 1:
            main = getattr(sys.modules.get("__main__"), "__file__", None)
            if main is not None and not os.path.exists(main):
                # spawn re-imports the main script in every worker
                raise StudyError(
                    f"the main script {main} cannot be re-imported by "
                    f"worker processes (a script read from stdin?): run it "
                    f"from a file, or use workers=1")
            self.executor = concurrent.futures.ProcessPoolExecutor(
                workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=worker_init)
            self.description = f"on {workers} local processes"
        else:
            self.description = "in this process"

    def submit(self, tasks):
        """Start ``tasks`` (:func:`run_points`; in this process they run
        in :meth:`results`)."""
        for task in tasks:
            if self.executor is None:
                self.queued.append(task)
            else:
                self.futures[self.executor.submit(run_points, task)] = task

    def results(self):
        """Yield (task, records of its points) of the submitted tasks as
        they finish."""
        while self.queued:
            task = self.queued.pop(0)
            yield task, run_points(task)
        for future in concurrent.futures.as_completed(list(self.futures)):
            task = self.futures.pop(future)
            err = future.exception()
            yield task, ([failed_record(inputs, err) for inputs in task[0]]
                         if err is not None else future.result())

    def close(self, abort=False):
        if self.client is not None:
            try:
                self.executor.shutdown(wait=not abort)
            finally:
                self.client.close()
        elif self.executor is not None:
            if abort:
                # stop the running points too (Python < 3.14 has no public
                # terminate_workers)
                for proc in multiprocessing.active_children():
                    proc.terminate()
            self.executor.shutdown(wait=True, cancel_futures=abort)
