"""Executors: where the batches of a run are computed, as an object the runner receives.

An executor runs one function on many argument tuples and hands back each result as it completes:
:class:`LocalExecutor`, a pool of local processes; :class:`DaskExecutor`, a Dask distributed
cluster. Both pin BLAS and OpenMP to one thread per worker process: a threaded BLAS in each of
several workers oversubscribes the cores. Neither starts more than :func:`max_workers` processes
(the work is CPU-bound: more processes than cores only share them), and an existing Dask scheduler
that does not answer within :data:`SCHEDULER_TIMEOUT` is an error, not a wait.

Ctrl-C reaches every process of the terminal's group. A local worker ignores it
(:func:`interrupts_ignored`): the run's own process stops handing out batches, the workers finish
the batch they hold (its points are stored) and exit, and the command ends with one line and exit
status 130 instead of a traceback from each worker.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from typing import Any, Callable, Iterator, Protocol, Sequence

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "THREAD_VARIABLES", "WORKERS_PER_CORE", "SCHEDULER_TIMEOUT",
           "max_workers", "check_workers", "interrupts_ignored"]

#: Environment variables that pin BLAS/OpenMP/numba threads to one per worker process.
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS",
                    "NUMEXPR_NUM_THREADS", "NUMBA_NUM_THREADS")

#: Most worker processes per core of this machine (a CPU-bound run gains nothing from more; a
#: mistyped ``--jobs 10000`` would start ten thousand interpreters).
WORKERS_PER_CORE = 4
#: How long an existing Dask scheduler has to answer and to show a worker [s].
SCHEDULER_TIMEOUT = 10.0


def max_workers() -> int:
    """The most worker processes a run starts on this machine: :data:`WORKERS_PER_CORE` per core."""
    return WORKERS_PER_CORE * (os.cpu_count() or 1)


def check_workers(n: int) -> int:
    """``n`` if it is a number of worker processes this machine may start, else a ``ValueError``."""
    if not 1 <= n <= max_workers():
        raise ValueError(f"expected 1 to {max_workers()} worker processes ({WORKERS_PER_CORE} per core of this "
                         f"machine's {os.cpu_count() or 1}), found {n}")
    return n


class Executor(Protocol):
    """Runs a function on many argument tuples, yielding results in completion order."""

    name: str  #: ``local`` or ``dask``
    workers: int  #: number of worker processes

    def __enter__(self) -> "Executor": ...

    def __exit__(self, *exc) -> None: ...

    def map_unordered(self, fn: Callable, tasks: Sequence[tuple]) -> Iterator[tuple[int, Any, BaseException | None]]:
        """Yield ``(task index, result, None)`` or ``(task index, None, exception)`` as tasks finish."""
        ...


@contextmanager
def interrupts_ignored():
    """Start processes inside this block to have them ignore Ctrl-C from their first instruction: the
    process that starts them decides what stops. (An ignored SIGINT is inherited through the spawn's
    exec, and Python keeps it ignored; a handler installed by the worker itself would come too late
    for a Ctrl-C during its start-up imports.) A Ctrl-C that lands inside the block itself is lost;
    outside the main thread, where signals cannot be set, the block does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


@contextmanager
def _single_threaded_children():
    """Pin BLAS and OpenMP to one thread in processes started inside this block."""
    saved = {name: os.environ.get(name) for name in THREAD_VARIABLES}
    os.environ.update({name: "1" for name in THREAD_VARIABLES})
    try:
        yield
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


class LocalExecutor:
    """A pool of local worker processes (``concurrent.futures.ProcessPoolExecutor``, spawned).

    Parameters
    ----------
    jobs : int, optional
        Number of worker processes; default: every core of the machine.
    """

    name = "local"

    def __init__(self, jobs: int | None = None):
        self.workers = check_workers(jobs) if jobs else os.cpu_count() or 1
        self._pool = None
        self._env = None
        self._closing = None  #: the thread that shuts the pool down once every task is done

    def __enter__(self):
        self._env = _single_threaded_children()
        self._env.__enter__()
        # spawn: a clean interpreter per worker, the same on every platform, safe with threads
        self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
        return self

    def __exit__(self, *exc):
        try:
            if self._closing is not None:
                self._closing.join()
            self._pool.shutdown(wait=True, cancel_futures=True)
        finally:
            self._env.__exit__(None, None, None)

    def map_unordered(self, fn, tasks):
        from concurrent.futures import as_completed

        with interrupts_ignored():  # the pool starts its workers as tasks are submitted
            futures = {self._pool.submit(fn, *args): i for i, args in enumerate(tasks)}
        for future in as_completed(futures):
            exc = future.exception()
            yield futures[future], (None if exc else future.result()), exc
        # every task is done: the workers end (about 1 s for an interpreter that loaded the physics)
        # while the caller writes its tables; leaving the executor waits for them
        self._closing = threading.Thread(target=self._pool.shutdown, name="flighttest-pool-shutdown")
        self._closing.start()


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler, or a LocalCluster on 127.0.0.1.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running scheduler (``tcp://host:8786``). Its workers must import this
        flighttest version and see the output folder. Default: start a LocalCluster of worker
        processes, one thread each, on the loopback interface, without a dashboard.
    workers : int, optional
        Worker processes of the LocalCluster; default: every core.

    Raises
    ------
    OSError
        On entering, if the scheduler cannot be reached, does not answer within
        :data:`SCHEDULER_TIMEOUT`, or shows no worker within it.
    """

    name = "dask"

    def __init__(self, scheduler: str | None = None, workers: int | None = None):
        self.scheduler = scheduler
        self.workers = check_workers(workers) if workers else os.cpu_count() or 1
        self._cluster = None
        self._client = None

    def __enter__(self):
        import logging

        from distributed import Client, LocalCluster

        if self.scheduler:
            self._client = _connect(self.scheduler)
            try:
                self._client.wait_for_workers(1, timeout=SCHEDULER_TIMEOUT)
            except TimeoutError:
                self._client.close()
                raise OSError(f"the Dask scheduler at {self.scheduler} has no worker (waited {SCHEDULER_TIMEOUT:g} s): "
                              f"start workers with `dask worker {self.scheduler}`") from None
            self.workers = len(self._client.scheduler_info().get("workers", {}))
        else:
            self._cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                         host="127.0.0.1", dashboard_address=None, silence_logs=logging.ERROR)
            self._client = Client(self._cluster)
        return self

    def __exit__(self, *exc):
        try:
            self._client.close()
        finally:
            if self._cluster is not None:
                self._cluster.close()

    def map_unordered(self, fn, tasks):
        from distributed import as_completed

        futures = [self._client.submit(fn, *args, pure=False) for args in tasks]
        index = {f.key: i for i, f in enumerate(futures)}
        for future in as_completed(futures):
            if future.status == "error":
                yield index[future.key], None, future.exception()
            else:
                yield index[future.key], future.result(), None
            future.release()


def _connect(address: str):
    """A Dask client of the scheduler at ``address``.

    ``distributed.Client`` waits without end for a server that accepts the connection and never
    answers, whatever its ``timeout``: the client is made in a thread given
    :data:`SCHEDULER_TIMEOUT` (and two seconds more), and abandoned when it does not finish.
    """
    from distributed import Client

    made: dict = {}

    def connect():
        try:
            made["client"] = Client(address, timeout=f"{SCHEDULER_TIMEOUT}s")
        except BaseException as exc:  # noqa: BLE001 - handed to the caller below
            made["error"] = exc

    thread = threading.Thread(target=connect, name="flighttest-dask-connect", daemon=True)
    thread.start()
    thread.join(SCHEDULER_TIMEOUT + 2.0)
    if thread.is_alive():
        raise OSError(f"the Dask scheduler at {address} accepted the connection but did not answer within "
                      f"{SCHEDULER_TIMEOUT:g} s (is it a Dask scheduler, of a compatible version?)")
    if "error" in made:
        raise made["error"]
    return made["client"]
