"""The work of one batch, in a worker: evaluate its points, store each record, and the batching.

A point's record (``docs/contracts.md``, "Point record") holds its conditions, the evaluation's
results and, for a V_MCA point, the mass at which the rudder-limited and aileron-limited branches
of its conditions cross (:func:`flighttest.air.crossover_mass`), stored so that the report reads
it rather than calling the physics. The crossover depends on the conditions without the mass: a
batch computes it once per such set (once per sweep), not once per weight. A worker loads the compiled
air model of the simulated V_MCA once, before the first batch that needs it (:mod:`.compiled`).
"""

from __future__ import annotations

import dataclasses
import math
import os
import time
from typing import Callable, Sequence

from ..air import crossover_mass
from ..aircraft import Aircraft
from ..campaign import TestPoint
from ..core.results import VmcaResult, VmclResult
from ..rundir.store import RunDirectory
from .compiled import has_dynamic_data, warm_air_model
from .evaluate import Evaluation, evaluate_point

__all__ = ["Evaluator", "MAX_BATCH", "BATCHES_PER_WORKER", "point_record", "run_batch", "stored_or_failed",
           "make_batches"]

#: ``evaluate(aircraft, point) -> Evaluation``: the physics of one point.
Evaluator = Callable[[Aircraft, TestPoint], Evaluation]
#: Largest batch per kind: V_MCG points take tenths of a second, an uncertainty sample (``vmcg_sample``:
#: a hinted search, no balance or peaks) milliseconds, static V_MCA points microseconds, a simulated V_MCA
#: (``vmca_dynamic``: a vmca point whose aircraft has its data) tenths of a second, V_MCL (a few roll
#: runs) hundredths. A task costs about a millisecond to hand out (the aircraft travels with it).
MAX_BATCH = {"vmcg": 8, "vmcg_sample": 250, "vmca": 500, "vmca_dynamic": 8, "vmcl": 8}
#: Batches per worker aimed at, for load balance and a live progress bar.
BATCHES_PER_WORKER = 8


def point_record(point: TestPoint, evaluation: Evaluation | None = None, error: str | None = None,
                 crossover: float | None = None) -> dict:
    """The stored record of one point (``docs/contracts.md``, "Point record").

    ``crossover`` is the crossover mass of a V_MCA point's conditions [kg], or None.
    """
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
        "vmca_dynamic": evaluation.vmca_dynamic.to_dict() if evaluation and evaluation.vmca_dynamic else None,
        "vmcl": evaluation.vmcl.to_dict() if evaluation and evaluation.vmcl else None,
        "crossover_mass": crossover,
        "reference": point.reference,
        "error": error,
    }


def _crossover(aircraft: Aircraft, point: TestPoint, known: dict) -> float | None:
    """The crossover mass [kg] of a V_MCA point, from ``known`` (conditions without the mass ->
    mass) when its sweep has one already; None for a V_MCG point."""
    if point.kind != "vmca":
        return None
    sweep = dataclasses.replace(point.conditions, mass=0.0)  # crossover_mass ignores the mass
    if sweep not in known:
        known[sweep] = crossover_mass(aircraft, point.conditions)
    return known[sweep]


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
    crossovers: dict = {}
    if getattr(evaluate, "func", evaluate) is evaluate_point:  # the physics (functools.partial with the log on)
        warm_air_model(aircraft, points)  # once per process, outside the points' times
    for point in points:
        start = time.perf_counter()
        try:
            evaluation = evaluate(aircraft, point)
            record = point_record(point, evaluation, crossover=_crossover(aircraft, point, crossovers))
        except Exception as exc:  # a numerical failure of one point must not stop the others
            # what the point still has (a failed V_MCG search keeps its balance V_MCG: evaluate.SearchFailure)
            partial = getattr(exc, "evaluation", None)
            evaluation, record = None, point_record(point, partial, error=f"{type(exc).__name__}: {exc}")
        seconds = time.perf_counter() - start
        if rerun_log is None:
            run.write_point(record, evaluation.history_frame() if evaluation else None)
        else:
            evaluations.append(evaluation)
        done.append({"record": record, "seconds": seconds})
    if rerun_log is not None:
        from ..rerunlog import save_points

        # static V_MCA points are logged by the merge from their records (a sweep spans batches); a
        # simulated V_MCA's runs come from the part, as a V_MCG search's; a V_MCL point's one roll run
        # from its history file
        logged = [(item["record"], evaluation.result if evaluation else None) for item, evaluation in zip(done, evaluations)
                  if not (evaluation and isinstance(evaluation.result, (VmcaResult, VmclResult)))]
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


def stored_or_failed(run: RunDirectory, point: TestPoint, exc: BaseException) -> dict:
    """After a worker failure: the point as stored before the failure, else an error record."""
    record = run.read_point(point.point_id)
    if record is None or record.get("input_hash") != point.input_hash:
        record = point_record(point, error=f"worker failed: {type(exc).__name__}: {exc}")
        run.write_point(record)
    return {"record": record, "seconds": float("nan")}


def make_batches(points: Sequence[TestPoint], workers: int, batch_size: int | None = None,
                 aircraft: Aircraft | None = None) -> list[list[TestPoint]]:
    """Consecutive points of one kind, grouped so that each worker gets several batches.

    ``batch_size`` fixes the size; by default it is ``ceil(n / (BATCHES_PER_WORKER * workers))``,
    at most :data:`MAX_BATCH` of the kind, and when held to that the last ``workers`` batches of
    the kind are split in four. An uncertainty sample counts as the kind ``vmcg_sample``;
    with the ``aircraft``, a vmca point that runs the simulated V_MCA as ``vmca_dynamic`` (without it,
    as a static one).
    """
    def kind_of(point: TestPoint) -> str:
        if point.sample_of is not None:
            return "vmcg_sample"
        return "vmca_dynamic" if aircraft is not None and has_dynamic_data(aircraft, point) else point.kind

    batches: list[list[TestPoint]] = []
    for kind in MAX_BATCH:
        of_kind = [p for p in points if kind_of(p) == kind]
        if not of_kind:
            continue
        size = batch_size or max(1, min(MAX_BATCH[kind], math.ceil(len(of_kind) / (BATCHES_PER_WORKER * workers))))
        # held to MAX_BATCH: the last round (a batch per worker) in quarters, so that the workers end
        # within a quarter of a batch of each other (a batch of 250 samples: about a second)
        count = math.ceil(len(of_kind) / size)
        held = batch_size is None and count > BATCHES_PER_WORKER * workers
        end = (count - workers) * size if held else len(of_kind)
        batches.extend(of_kind[i : i + size] for i in range(0, end, size))
        quarter = max(1, size // 4)
        batches.extend(of_kind[i : i + quarter] for i in range(end, len(of_kind), quarter))
    return batches
