"""The compiled models a run needs: compiled once before the workers start, loaded once per worker.

The V_MCG ground model (:mod:`flighttest.ground`) and the simulated V_MCA's air model
(:mod:`flighttest.air.dynamic`) are compiled with numba and cached on disk, keyed by their source.
When a cache is cold (after an install or a change of the physics) the first call compiles the model,
about 15 s of one core for the ground model and 30 s for the air model: every worker process would
do it at once. So the run compiles each cold model once in the parent, before the workers start, and
says so on the progress stream; each worker then loads it (about 1 s) before its first point.
"""

from __future__ import annotations

import sys
import time
from typing import TYPE_CHECKING, Sequence

from ..core.atmosphere import tas_to_cas

if TYPE_CHECKING:
    from ..aircraft import Aircraft
    from ..campaign import TestPoint

__all__ = ["needs_air_model", "has_dynamic_data", "compile_models", "warm_air_model", "WARMUP_SPEED"]

#: True airspeed of the warm-up run [m/s] (a short run: only the compiled code matters, not its result).
WARMUP_SPEED = 60.0
#: Whether this process has loaded the compiled air model.
_WARM = {"air": False}


def has_dynamic_data(aircraft: Aircraft, point: TestPoint) -> bool:
    """Whether a V_MCA point runs the simulated V_MCA: its (configured) aircraft has the data, and the point
    gives no asymmetric ``thrust`` of its own (the simulation flies each engine's thrust law)."""
    return (point.kind == "vmca" and point.conditions.thrust is None
            and not aircraft.configured(point.conditions.configuration).missing_for("vmca_dynamic"))


def needs_air_model(aircraft: Aircraft, points: Sequence[TestPoint]) -> TestPoint | None:
    """The first of ``points`` that runs the compiled air model (a simulated V_MCA, a V_MCL's roll check), or None."""
    return next((p for p in points if p.kind == "vmcl" or has_dynamic_data(aircraft, p)), None)


def warm_air_model(aircraft: Aircraft, points: Sequence[TestPoint]) -> float:
    """Load (or compile) the compiled air model in this process, once, with one short run of the first
    point that needs it; the seconds it took (0 when nothing was to be done)."""
    point = None if _WARM["air"] else needs_air_model(aircraft, points)
    if point is None:
        return 0.0
    from ..air.dynamic.parameters import build_air_model
    from ..air.dynamic.simulate import run_air_model

    start = time.perf_counter()
    conditions = point.conditions
    try:
        model = build_air_model(aircraft, conditions, conditions.bank if conditions.bank is not None
                                else conditions.bank_limit)
        V_tas = min(WARMUP_SPEED, 0.9 * model.thrust.max_speed)
        run_air_model(model, float(tas_to_cas(V_tas, model.atmosphere)), conditions, t_hold=0.1)
    except (ValueError, FloatingPointError):  # the point itself will say what is wrong with it
        return time.perf_counter() - start
    _WARM["air"] = True
    return time.perf_counter() - start


def _warm_ground_model(aircraft: Aircraft, points: Sequence[TestPoint]) -> float:
    """Compile (or load) the ground model in this process with one run of the first V_MCG point; the
    seconds it took (0 when no point is a V_MCG point)."""
    point = next((p for p in points if p.kind == "vmcg"), None)
    if point is None:
        return 0.0
    from ..ground import simulate_engine_failure

    start = time.perf_counter()
    try:
        simulate_engine_failure(aircraft, point.conditions, WARMUP_SPEED, keep_history=False)
    except (ValueError, FloatingPointError):  # the point itself will say what is wrong with it
        pass
    return time.perf_counter() - start


def compile_models(aircraft: Aircraft, points: Sequence[TestPoint], stream=None) -> None:
    """Compile here each model the points need whose cache is cold, saying so on ``stream`` (default
    stderr, where the progress goes) before and after; a warm cache costs nothing here."""
    stream = stream or sys.stderr
    from ..air.dynamic import is_compiled as air_is_compiled
    from ..ground import is_compiled as ground_is_compiled

    models = (("the V_MCG ground model", "about 15 s", any(p.kind == "vmcg" for p in points), ground_is_compiled,
               _warm_ground_model),
              ("the simulated V_MCA's air model", "about 30 s", needs_air_model(aircraft, points) is not None,
               air_is_compiled, warm_air_model))
    for name, cost, needed, compiled, warm in models:
        if not needed or compiled():
            continue
        print(f"flighttest: compiling {name} (once after an install or a change of the physics, {cost} of one "
              "core)", file=stream, flush=True)
        seconds = warm(aircraft, points)
        print(f"flighttest: {name.removeprefix('the ')} compiled in {seconds:.0f} s", file=stream, flush=True)
