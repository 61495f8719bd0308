"""``run_campaign``: the points of a campaign through an executor into a run directory.

It reuses the stored points on ``resume``, splits the rest into batches (:mod:`.batches`), hands
them to the executor (:mod:`.executors`), shows the progress (:mod:`.progress`), writes the
manifest before and after, the results table in campaign order, and merges the Rerun log.
"""

from __future__ import annotations

import datetime as _dt
import functools
import importlib.metadata
import multiprocessing
import os
import platform
import sys
import time
import uuid
from concurrent.futures import Future, ProcessPoolExecutor
from contextlib import ExitStack
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from .. import __version__
from ..campaign import Campaign
from ..core import sources
from ..errors import InputError
from ..plan.afm import write_afm
from ..plan.uncertainty_stats import write_uncertainty
from ..rundir.store import MANIFEST_FORMAT, RunDirectory
from .batches import Evaluator, make_batches, run_batch, stored_or_failed
from .compiled import compile_models
from .evaluate import evaluate_point
from .executors import Executor, LocalExecutor, interrupts_ignored
from .flight_tables import review_flights
from .progress import make_progress

__all__ = ["RunOutcome", "run_campaign", "VERSIONED"]

#: Distributions whose versions go into the manifest.
VERSIONED = ("numpy", "scipy", "pandas", "pyarrow", "pydantic", "pint", "PyYAML", "numba", "dask",
             "distributed", "rerun-sdk", "matplotlib", "jinja2", "weasyprint", "rich")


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
    flights: list[dict] = field(default_factory=list)  #: the flight records, in campaign order

    @property
    def failed_flights(self) -> list[dict]:
        """The flight records with ``status: error`` (a cut the review could not reduce or run)."""
        return [r for r in self.flights if r["status"] == "error"]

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
                 command: Sequence[str] | None = None, progress_stream=None,
                 inputs: dict[str, Path] | None = None) -> RunOutcome:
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
        Replace an existing run directory (what flighttest wrote there; refused when an input of
        the campaign, or one of ``inputs``, lies inside it).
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
    inputs : dict, optional
        Further files or folders the caller reads after the run (what -> path, e.g. the templates
        folder), which ``force`` must not delete either.

    Returns
    -------
    RunOutcome
    """
    wall = time.perf_counter()
    reads = {**_inputs(campaign), **(inputs or {})}
    run = RunDirectory.check(out_dir, force=force, resume=resume, inputs=reads)  # nothing changed yet
    executor = executor or LocalExecutor()
    previous = run.read_manifest() if resume else None
    if previous and not _same_campaign(previous, campaign):
        raise InputError.single(
            str(run.path), f"this run directory holds the campaign {previous.get('title')!r} "
            f"({Path(previous['campaign']['path']).name}); resume it with that campaign, or choose another folder")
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
        if todo:  # first: a scheduler that cannot be reached leaves the folder as it was
            stack.enter_context(executor)
        run = RunDirectory.prepare(out_dir, force=force, resume=resume, inputs=reads)
        run.copy_inputs(campaign.path, campaign.aircraft_path)
        manifest = {
            "format": MANIFEST_FORMAT,
            "run_id": run_id,
            "title": campaign.title,
            "campaign": {"path": str(campaign.path), "sha256": campaign.campaign_sha256},
            "aircraft": {"path": str(campaign.aircraft_path), "sha256": campaign.aircraft_sha256,
                         "name": campaign.aircraft.name},
            "versions": _versions(),
            "physics_sha256": sources.physics_digest(),  # the code the input hashes key on
            "input_hashes": {p.point_id: p.input_hash for p in campaign.points},  # campaign order
            "flight_hashes": {f.flight_id: f.input_hash for f in campaign.flights},  # campaign order
            "runs": list((previous or {}).get("runs", [])),
        }
        batches = make_batches(todo, executor.workers, batch_size, aircraft=campaign.aircraft)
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
        if getattr(evaluate, "func", evaluate) is evaluate_point:
            compile_models(campaign.aircraft, todo, progress_stream)  # once here, not in every worker at once
        with make_progress(len(todo), progress_stream) as progress:
            for i, done, exc in executor.map_unordered(run_batch, tasks) if tasks else ():
                if exc is not None:  # the worker itself failed (killed, out of memory, ...)
                    done = [stored_or_failed(run, point, exc) for point in batches[i]]
                for item in done:
                    records[item["record"]["point_id"]] = item["record"]
                    timings[item["record"]["point_id"]] = item["seconds"]
                progress.advance(len(done), sum(item["record"]["status"] == "error" for item in done))
        # the tables while the executor's workers end (LocalExecutor.map_unordered)
        ordered = [records[p.point_id] for p in campaign.points]
        run.write_results(ordered)
        flights, _ = review_flights(campaign, run, resume=resume)
        write_afm(campaign.afm, ordered, run.path)  # afm.csv: the AFM tables' cells
        write_uncertainty(campaign.uncertainty, run, ordered)
        # a section removed before a --resume leaves no table of it behind (the report would show it)
        run.remove([name for section, names in _SECTION_OUTPUTS.items() if not getattr(campaign, section)
                    for name in names], keep=reads.values())
    merging = None
    if rerun:
        from ..rerunlog import merge_parts

        if merge_in_background:
            pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"), initializer=_lower_priority)
            with interrupts_ignored():  # Ctrl-C is the command's to handle, not the merge's
                merging = pool.submit(merge_parts, str(run.path), run_id)
            pool.shutdown(wait=False)  # the pool ends with its one task
        else:
            merge_parts(run.path, run_id)

    entry.update(finished=_now(), wall_s=time.perf_counter() - wall, computed=sorted(timings),
                 failed=sorted(r["point_id"] for r in ordered if r["status"] == "error"),
                 timings_s=dict(sorted(timings.items())))
    run.write_manifest(manifest)
    return RunOutcome(run, ordered, sorted(timings), sorted(reused), timings, merging, flights)


#: The tables of each optional section of a campaign (``Campaign`` attribute -> files in OUT).
_SECTION_OUTPUTS = {"afm": ("afm.csv",), "uncertainty": ("uncertainty.json", "uncertainty.csv", "uncertainty_tornado.csv"),
                    "flights": ("flights.csv", "flight_vmcg.csv", "flight_groups.json")}


def _inputs(campaign: Campaign) -> dict[str, Path]:
    """What a run of ``campaign`` reads: its file, its aircraft file and every measured-run file."""
    reads = {"the campaign file": campaign.path, "the aircraft file": campaign.aircraft_path}
    reads.update({f"the measured-run file of flight {f.label!r}": f.path for f in campaign.flights})
    return reads


def _same_campaign(manifest: dict, campaign: Campaign) -> bool:
    """Whether a run directory's manifest is of this campaign (same file name and title; its points
    may have been edited since)."""
    stored = manifest.get("campaign") or {}
    return (manifest.get("title") == campaign.title
            and Path(str(stored.get("path", ""))).name == Path(campaign.path).name)
