"""Run a campaign: test points in batches on an executor, each result stored as soon as it is done.

Execution and physics are separate objects. :func:`run_campaign` receives

- an **executor** (:class:`LocalExecutor`: a pool of local processes; :class:`DaskExecutor`: a Dask
  distributed cluster), which runs batches of points and hands back each batch as it completes;
- an **evaluator**, ``evaluate(aircraft, point) -> Evaluation``
  (default :func:`flighttest.evaluate.evaluate_point`).

Workers write each point to the run directory the moment it is finished (history first, then the
record, both atomically; see :mod:`flighttest.store`), so killing a run loses at most the points
being computed (with the Rerun log on, the batches being computed: a batch's records follow its
log part). With a remote Dask scheduler the output folder must therefore be on a filesystem
the workers see. A point whose physics raises is stored with ``status: error`` and its message;
the other points go on.

``resume=True`` reuses every stored point whose input hash (conditions, aircraft data,
flighttest version) matches and whose status is not ``error``.
"""

from __future__ import annotations

import datetime as _dt
import functools
import importlib.metadata
import math
import multiprocessing
import os
import platform
import shutil
import sys
import time
import uuid
from concurrent.futures import Future, ProcessPoolExecutor
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Protocol, Sequence

from . import __version__
from .aircraft import Aircraft
from .campaign import Campaign, TestPoint
from .evaluate import Evaluation, evaluate_point
from .results import VmcaResult
from .store import RunDirectory

__all__ = [
    "Executor",
    "LocalExecutor",
    "DaskExecutor",
    "RunOutcome",
    "run_campaign",
    "run_batch",
    "point_record",
    "make_batches",
]

Evaluator = Callable[[Aircraft, TestPoint], Evaluation]

#: Environment variables that pin BLAS/OpenMP/numba threads to one per worker process.
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "VECLIB_MAXIMUM_THREADS",
                    "NUMEXPR_NUM_THREADS", "NUMBA_NUM_THREADS")
#: Largest batch per kind: V_MCG points take tenths of a second, V_MCA points microseconds.
MAX_BATCH = {"vmcg": 8, "vmca": 500}
#: Batches per worker aimed at, for load balance and a live progress bar.
BATCHES_PER_WORKER = 8
#: Distributions whose versions go into the manifest.
VERSIONED = ("numpy", "scipy", "pandas", "pyarrow", "pydantic", "pint", "PyYAML", "numba", "dask",
             "distributed", "rerun-sdk", "matplotlib", "jinja2", "weasyprint", "rich")


# --- executors --------------------------------------------------------------------------------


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
        self.workers = jobs or os.cpu_count() or 1
        self._pool = None
        self._env = None

    def __enter__(self):
        self._env = _single_threaded_children()
        self._env.__enter__()
        # spawn: a clean interpreter per worker, the same on every platform, safe with threads
        self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
        return self

    def __exit__(self, *exc):
        try:
            self._pool.shutdown(wait=True, cancel_futures=True)
        finally:
            self._env.__exit__(None, None, None)

    def map_unordered(self, fn, tasks):
        from concurrent.futures import as_completed

        futures = {self._pool.submit(fn, *args): i for i, args in enumerate(tasks)}
        for future in as_completed(futures):
            exc = future.exception()
            yield futures[future], (None if exc else future.result()), exc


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
    """

    name = "dask"

    def __init__(self, scheduler: str | None = None, workers: int | None = None):
        self.scheduler = scheduler
        self.workers = workers or os.cpu_count() or 1
        self._cluster = None
        self._client = None

    def __enter__(self):
        import logging

        from distributed import Client, LocalCluster

        if self.scheduler:
            self._client = Client(self.scheduler, timeout="10s")
            self.workers = max(1, len(self._client.scheduler_info().get("workers", {})))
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


# --- the work of one batch (runs in a worker) --------------------------------------------------


def point_record(point: TestPoint, evaluation: Evaluation | None = None, error: str | None = None) -> dict:
    """The stored record of one point (``docs/contracts.md``, "Point record")."""
    return {
        "point_id": point.point_id,
        "kind": point.kind,
        "status": "error" if error is not None else evaluation.status,
        "input_hash": point.input_hash,
        "label": point.label,
        "conditions": point.conditions_record(),
        "vmcg": evaluation.vmcg.to_dict() if evaluation and evaluation.vmcg else None,
        "balance": evaluation.balance.to_dict() if evaluation and evaluation.balance else None,
        "vmca": evaluation.vmca.to_dict() if evaluation and evaluation.vmca else None,
        "reference": point.reference,
        "error": error,
    }


def run_batch(aircraft: Aircraft, points: Sequence[TestPoint], evaluate: Evaluator, out_dir: str,
              rerun_log: tuple[str, str] | None = None) -> list[dict]:
    """Evaluate ``points`` one after the other, storing each as soon as it is done.

    Parameters
    ----------
    rerun_log : (str, str), optional
        ``(run id, part file name)``: write what the Rerun log needs of the batch (the runs' time
        histories, :func:`flighttest.rerunlog.save_points`) to ``OUT/rerun/<part>``. The batch's
        points are then stored together once their part is written, so that a stored point always
        has its log (one file per batch: a file per point costs more than the writing itself).

    Returns
    -------
    list of dict
        Per point: ``record`` (as stored, without history) and ``seconds`` (evaluation time [s]).
    """
    run = RunDirectory(out_dir)
    done, evaluations = [], []
    for point in points:
        start = time.perf_counter()
        try:
            evaluation = evaluate(aircraft, point)
            record = point_record(point, evaluation)
        except Exception as exc:  # a numerical failure of one point must not stop the others
            evaluation, record = None, point_record(point, error=f"{type(exc).__name__}: {exc}")
        seconds = time.perf_counter() - start
        if rerun_log is None:
            run.write_point(record, evaluation.history_frame() if evaluation else None)
        else:
            evaluations.append(evaluation)
        done.append({"record": record, "seconds": seconds})
    if rerun_log is not None:
        from .rerunlog import save_points

        # V_MCA points are logged by the merge from their records (a sweep spans batches)
        logged = [(item["record"], evaluation.result if evaluation else None) for item, evaluation in zip(done, evaluations)
                  if not (evaluation and isinstance(evaluation.result, VmcaResult))]
        if logged:
            part = run.rerun / rerun_log[1]
            tmp = part.with_name(f".{part.name}.tmp")
            for record, _ in logged:
                record["rerun_part"] = part.name
            save_points(tmp, rerun_log[0], logged)
            os.replace(tmp, part)
        for item, evaluation in zip(done, evaluations):
            run.write_point(item["record"], evaluation.history_frame() if evaluation else None)
    return done


def _stored_or_failed(run: RunDirectory, point: TestPoint, exc: BaseException) -> dict:
    """After a worker failure: the point as stored before the failure, else an error record."""
    record = run.read_point(point.point_id)
    if record is None or record.get("input_hash") != point.input_hash:
        record = point_record(point, error=f"worker failed: {type(exc).__name__}: {exc}")
        run.write_point(record)
    return {"record": record, "seconds": float("nan")}


def make_batches(points: Sequence[TestPoint], workers: int, batch_size: int | None = None) -> list[list[TestPoint]]:
    """Consecutive points of one kind, grouped so that each worker gets several batches.

    ``batch_size`` fixes the size; by default it is ``ceil(n / (BATCHES_PER_WORKER * workers))``,
    at most :data:`MAX_BATCH` of the kind.
    """
    batches: list[list[TestPoint]] = []
    for kind in ("vmcg", "vmca"):
        of_kind = [p for p in points if p.kind == kind]
        if not of_kind:
            continue
        size = batch_size or max(1, min(MAX_BATCH[kind], math.ceil(len(of_kind) / (BATCHES_PER_WORKER * workers))))
        batches.extend(of_kind[i : i + size] for i in range(0, len(of_kind), size))
    return batches


# --- progress ---------------------------------------------------------------------------------


class _LineProgress:
    """A few plain lines for logs and CI: at most one per 10 % or per 10 s."""

    def __init__(self, total: int, stream):
        self.total, self.stream, self.done, self.errors = total, stream, 0, 0
        self.start = self.last_time = time.monotonic()
        self.last_fraction = 0.0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        pass

    def advance(self, n: int, errors: int) -> None:
        self.done += n
        self.errors += errors
        now = time.monotonic()
        fraction = self.done / self.total
        if self.done == self.total or fraction - self.last_fraction >= 0.1 or now - self.last_time >= 10.0:
            elapsed = now - self.start
            eta = elapsed / self.done * (self.total - self.done) if self.done else float("nan")
            failed = f", {self.errors} failed" if self.errors else ""
            print(f"flighttest: {self.done}/{self.total} points{failed}, {elapsed:.1f} s elapsed, ETA {eta:.0f} s",
                  file=self.stream, flush=True)
            self.last_time, self.last_fraction = now, fraction


class _RichProgress:
    """A rich progress bar with counts and ETA, for a terminal."""

    def __init__(self, total: int, stream):
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, \
            TimeRemainingColumn

        self.errors = 0
        self._progress = Progress(TextColumn("points"), BarColumn(), MofNCompleteColumn(),
                                  TextColumn("{task.fields[failed]}"), TimeElapsedColumn(), TextColumn("ETA"),
                                  TimeRemainingColumn(), console=Console(file=stream))
        self._task = self._progress.add_task("points", total=total, failed="")

    def __enter__(self):
        self._progress.__enter__()
        return self

    def __exit__(self, *exc):
        self._progress.__exit__(*exc)

    def advance(self, n: int, errors: int) -> None:
        self.errors += errors
        self._progress.update(self._task, advance=n, failed=f"{self.errors} failed" if self.errors else "")


def make_progress(total: int, stream=None):
    """A progress bar on a terminal, plain lines otherwise (or when ``CI`` is set)."""
    stream = stream or sys.stderr
    if stream.isatty() and not os.environ.get("CI") and total:
        return _RichProgress(total, stream)
    return _LineProgress(max(total, 1), stream)


# --- the campaign -----------------------------------------------------------------------------


@dataclass
class RunOutcome:
    """What a run produced."""

    run: RunDirectory
    records: list[dict]  #: every point of the campaign, in campaign order
    computed: list[str]  #: ids computed in this run
    reused: list[str]  #: ids taken from an earlier run (``resume``)
    timings: dict[str, float] = field(default_factory=dict)  #: evaluation time per computed point [s]
    #: The merge of the Rerun log when it runs in the background: ``.result()`` is the merged file's
    #: path once it is written (or raises what the merge raised); None when merged already or not logged.
    rerun_merge: Future | None = None

    @property
    def failed(self) -> list[str]:
        """Ids of the points with ``status: error``."""
        return [r["point_id"] for r in self.records if r["status"] == "error"]


def _versions() -> dict[str, str]:
    versions = {"flighttest": __version__, "python": platform.python_version(), "platform": platform.platform()}
    for name in VERSIONED:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            pass
    return versions


def _lower_priority() -> None:
    """Run this process after the others (the merge yields to the report it runs beside)."""
    if hasattr(os, "nice"):
        os.nice(10)


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def run_campaign(campaign: Campaign, out_dir: str | Path, executor: Executor | None = None, *,
                 evaluate: Evaluator = evaluate_point, resume: bool = False, force: bool = False,
                 rerun: bool = False, merge_in_background: bool = False, batch_size: int | None = None,
                 command: Sequence[str] | None = None, progress_stream=None) -> RunOutcome:
    """Run every point of ``campaign`` into the run directory ``out_dir``.

    Parameters
    ----------
    campaign : Campaign
        From :func:`flighttest.campaign.load_campaign`.
    out_dir : str or Path
        The run directory; refused if it exists, unless ``resume`` or ``force``.
    executor : Executor, optional
        Default: a :class:`LocalExecutor` on every core. Entered and left here.
    evaluate : callable, optional
        ``evaluate(aircraft, point) -> Evaluation``; must be importable by the workers.
    resume : bool
        Reuse the stored points whose input hash matches (failed points are computed again).
    force : bool
        Replace an existing run directory.
    rerun : bool
        Log every point to Rerun in the workers and merge the parts into ``timehistories.rrd``.
    merge_in_background : bool
        Merge in a child process and return at once (:attr:`RunOutcome.rerun_merge`), so that the
        merge overlaps what the caller does next (the report). Not a thread: the merge holds the GIL.
    batch_size : int, optional
        Points per task; default from :func:`make_batches`.
    command : sequence of str, optional
        The command line, for the manifest.
    progress_stream : file, optional
        Where progress goes (default stderr).

    Returns
    -------
    RunOutcome
    """
    wall = time.perf_counter()
    created = not Path(out_dir).exists()
    run = RunDirectory.prepare(out_dir, force=force, resume=resume)
    executor = executor or LocalExecutor()
    previous = run.read_manifest() if resume else None
    run_id = (previous or {}).get("run_id") or uuid.uuid4().hex

    reused = {}
    if resume:
        for point in campaign.points:
            record = run.reusable(point.point_id, point.input_hash)
            if record is not None:
                reused[point.point_id] = record
    todo = [p for p in campaign.points if p.point_id not in reused]

    records = dict(reused)
    timings: dict[str, float] = {}
    with ExitStack() as stack:
        if todo:
            try:
                stack.enter_context(executor)
            except BaseException:  # e.g. no scheduler at that address: leave no half-made folder
                if created:
                    shutil.rmtree(run.path, ignore_errors=True)
                raise
        run.copy_inputs(campaign.path, campaign.aircraft_path)
        manifest = {
            "format": "flighttest-manifest/1",
            "run_id": run_id,
            "title": campaign.title,
            "campaign": {"path": str(campaign.path), "sha256": campaign.campaign_sha256},
            "aircraft": {"path": str(campaign.aircraft_path), "sha256": campaign.aircraft_sha256,
                         "name": campaign.aircraft.name},
            "versions": _versions(),
            "input_hashes": {p.point_id: p.input_hash for p in campaign.points},  # campaign order
            "runs": list((previous or {}).get("runs", [])),
        }
        batches = make_batches(todo, executor.workers, batch_size)
        entry = {"command": list(command) if command is not None else list(sys.argv), "executor": executor.name,
                 "workers": executor.workers, "batches": len(batches), "started": _now(), "finished": None,
                 "wall_s": None, "computed": [], "reused": sorted(reused), "failed": [], "timings_s": {}}
        manifest["runs"].append(entry)
        run.write_manifest(manifest)

        if rerun and evaluate is evaluate_point:  # the Rerun log shows every run of each search
            evaluate = functools.partial(evaluate_point, keep_histories=True)
        # part names unique over the run's sessions (a resumed run keeps the parts of the earlier ones)
        tasks = [(campaign.aircraft, batch, evaluate, str(run.path),
                  (run_id, f"part-{len(manifest['runs']):03d}-{i:05d}.ftpart") if rerun else None)
                 for i, batch in enumerate(batches)]
        with make_progress(len(todo), progress_stream) as progress:
            for i, done, exc in executor.map_unordered(run_batch, tasks) if tasks else ():
                if exc is not None:  # the worker itself failed (killed, out of memory, ...)
                    done = [_stored_or_failed(run, point, exc) for point in batches[i]]
                for item in done:
                    records[item["record"]["point_id"]] = item["record"]
                    timings[item["record"]["point_id"]] = item["seconds"]
                progress.advance(len(done), sum(item["record"]["status"] == "error" for item in done))
    ordered = [records[p.point_id] for p in campaign.points]
    run.write_results(ordered)
    merging = None
    if rerun:
        from .rerunlog import merge_parts

        if merge_in_background:
            pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"), initializer=_lower_priority)
            merging = pool.submit(merge_parts, str(run.path), run_id)
            pool.shutdown(wait=False)  # the pool ends with its one task
        else:
            merge_parts(run.path, run_id)

    entry.update(finished=_now(), wall_s=time.perf_counter() - wall, computed=sorted(timings),
                 failed=sorted(r["point_id"] for r in ordered if r["status"] == "error"),
                 timings_s=dict(sorted(timings.items())))
    run.write_manifest(manifest)
    return RunOutcome(run, ordered, sorted(timings), sorted(reused), timings, merging)
