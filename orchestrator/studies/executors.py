"""Where the runs of a study execute: spawned local processes, or a Dask cluster.

Each run solves small matrix problems; a multi-threaded BLAS in every worker only oversubscribes
the cores (measured: 1.07x from a second worker with threads, 2.03x without) and may change the
summation order between executors. Workers are spawned (a fork would inherit the parent's pools)
with single-threaded BLAS in their environment.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Generator, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from contextlib import contextmanager
from typing import TypeVar

from orchestrator import procs
from orchestrator.errors import SweepError

_Task = TypeVar("_Task")
_Row = TypeVar("_Row")

WORKER_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


@contextmanager
def _worker_environment() -> Iterator[None]:
    saved = {k: os.environ.get(k) for k in WORKER_ENV}
    os.environ.update(WORKER_ENV)
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


def local(run: Callable[[_Task], _Row], tasks: list[_Task], workers: int) -> Generator[_Row, None, None]:
    """``run(task)`` for every task on ``workers`` spawned processes, results as they finish."""
    ctx = multiprocessing.get_context("spawn")
    with (
        _worker_environment(),
        ProcessPoolExecutor(  # the initializer: no orphan after a SIGKILL
            max_workers=workers, mp_context=ctx, initializer=procs.worker_setup, initargs=(os.getpid(),)
        ) as pool,
    ):
        pending = {pool.submit(run, t) for t in tasks}
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    yield future.result()
        except BaseException:
            # interrupted (or the caller stopped early): the runs in flight are abandoned, not awaited
            for future in pending:
                future.cancel()
            for process in list(getattr(pool, "_processes", {}).values()):
                process.kill()
            raise


def dask(
    run: Callable[[_Task], _Row], tasks: list[_Task], scheduler: str | None, n_local: int | None
) -> Generator[_Row, None, None]:
    """``run(task)`` for every task on a Dask scheduler, or on a local Dask cluster of ``n_local`` workers."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise SweepError("the Dask executor needs the 'distributed' package: pip install 'dask[distributed]'") from None
    cluster = None
    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except OSError as exc:  # unreachable or not a scheduler; the runs done so far stay in the table
            raise SweepError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
    else:
        with _worker_environment():
            cluster = LocalCluster(
                n_workers=n_local, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
            )
        client = Client(cluster)
    try:
        futures = client.map(run, tasks, pure=False)
        for future in as_completed(futures):
            yield future.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
