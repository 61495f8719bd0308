"""Run a campaign: test points in batches on an executor, each result stored as soon as it is done.

Execution and physics are separate objects. :func:`run_campaign` receives

- an **executor** (:class:`LocalExecutor`: a pool of local processes; :class:`DaskExecutor`: a Dask
  distributed cluster), which runs batches of points and hands back each batch as it completes;
- an **evaluator**, ``evaluate(aircraft, point) -> Evaluation``
  (default :func:`flighttest.runner.evaluate.evaluate_point`).

Workers write each point to the run directory the moment it is finished (history first, then the
record, both atomically; see :mod:`flighttest.rundir.store`), so killing a run loses at most the points
being computed (with the Rerun log on, the batches being computed: a batch's records follow its
log part). With a remote Dask scheduler the output folder must therefore be on a filesystem
the workers see. A point whose physics raises is stored with ``status: error`` and its message;
the other points go on.

``resume=True`` reuses every stored point whose input hash (conditions, aircraft data, physics source,
flighttest version) matches and whose status is not ``error``.

Modules: :mod:`~flighttest.runner.executors` (where batches run), :mod:`~flighttest.runner.batches`
(the work of a batch in a worker: evaluation, point records), :mod:`~flighttest.runner.progress`,
:mod:`~flighttest.runner.orchestration` (:func:`run_campaign`: resume, manifest, results, Rerun
merge). The evaluator stays outside, in :mod:`flighttest.runner.evaluate`: it is the physics the runner
is given, not part of the execution.
"""

from ..lazy import lazy_names

# Imported on first use: a worker process unpickles run_batch from .batches, and importing this package
# first must not load what only the run's own process needs (the tables, the report's sections; pandas).
_LAZY = {name: ".batches" for name in ("BATCHES_PER_WORKER", "MAX_BATCH", "Evaluator", "make_batches",
                                         "point_record", "run_batch")}
_LAZY.update({name: ".executors" for name in ("THREAD_VARIABLES", "DaskExecutor", "Executor", "LocalExecutor")})
_LAZY.update({name: ".orchestration" for name in ("VERSIONED", "RunOutcome", "run_campaign")})
_LAZY["make_progress"] = ".progress"

__all__ = [
    "Executor",
    "LocalExecutor",
    "DaskExecutor",
    "RunOutcome",
    "run_campaign",
    "run_batch",
    "point_record",
    "make_batches",
    "make_progress",
    "Evaluator",
    "MAX_BATCH",
    "BATCHES_PER_WORKER",
    "THREAD_VARIABLES",
    "VERSIONED",
]
__getattr__, __dir__ = lazy_names(__name__, _LAZY)
