"""Run jobs on N workers: one process per job (``local``) or Ray tasks of one CPU each
(``ray``), each job's outcome handed back as it finishes, a failed job retried if the caller
says so. Nothing here knows what a job is: a sweep's runs are one user.

* ``fn(job)`` runs in a worker; an exception it raises (or a worker that dies) becomes a
  :class:`Failed` outcome, so one job never stops the others.
* ``on_done(job, outcome) -> bool`` runs in the caller as each job finishes; True submits
  the job again.
* Ctrl-C or SIGTERM (when called from the main thread) stops the local workers too, so none
  is left orphaned, and raises KeyboardInterrupt.
"""

from __future__ import annotations

import signal
import threading
import traceback
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass
from multiprocessing import get_context
from typing import Any, Literal

from passnav.core.errors import PassnavError


@dataclass
class Failed:
    """The outcome of a job that raised (``error``: ``Type: message``) or whose worker died."""

    error: str
    traceback: str = ""


def _call(fn: Callable[[Any], Any], job: Any) -> Any:
    """``fn(job)``, an exception turned into :class:`Failed` (so a worker never dies)."""
    try:
        return fn(job)
    except BaseException as exc:  # noqa: BLE001  (report every failure, then carry on)
        return Failed(f"{type(exc).__name__}: {exc}", "".join(traceback.format_exception(exc)))


def run_jobs(fn: Callable[[Any], Any], jobs: Iterable[Any],
             on_done: Callable[[Any, Any], bool], workers: int,
             backend: Literal["local", "ray"] = "local", address: str | None = None) -> None:
    """Run ``fn`` on every job, ``workers`` at a time (``fn`` and the jobs picklable);
    ``address``: a Ray cluster to join (else a local Ray instance is started)."""
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _raise_interrupt)
    try:
        if backend == "local":
            _local(fn, list(jobs), workers, on_done)
        else:
            _ray(fn, list(jobs), workers, address, on_done)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


def _local(fn: Callable, jobs: list, workers: int, on_done: Callable) -> None:
    pool = ProcessPoolExecutor(workers, mp_context=get_context("spawn"))
    try:
        pending = {pool.submit(_call, fn, j): j for j in jobs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                job = pending.pop(fut)
                try:
                    outcome = fut.result()
                except Exception as exc:  # the worker process itself died
                    outcome = Failed(f"worker died: {exc}")
                if on_done(job, outcome):
                    pending[pool.submit(_call, fn, job)] = job
    except BaseException:
        # interrupted (Ctrl-C, SIGTERM): stop the workers too, so none is left orphaned
        for proc in list(getattr(pool, "_processes", {}).values()):
            proc.terminate()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _ray(fn: Callable, jobs: list, workers: int, address: str | None,
         on_done: Callable) -> None:
    try:
        import ray
    except ImportError:
        raise PassnavError("backend ray needs Ray: pip install 'passnav[ray]'") from None
    if not ray.is_initialized():
        ray.init(address=address, num_cpus=None if address else workers,
                 include_dashboard=False, log_to_driver=False)
    task = ray.remote(num_cpus=1, max_retries=0)(_call)
    pending = {task.remote(fn, j): j for j in jobs}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            job = pending.pop(ref)
            if on_done(job, ray.get(ref)):
                pending[task.remote(fn, job)] = job
