"""V_MCG search on the engine-failure speed (HUANG 2011 section 6), made robust.

The paper hunts and bisects on d_max(V_EF) = 9 m assuming one crossing and no upper limit. The
controllable speeds can instead form a window: d_max falls as the failure speed rises, but from
some speed on the airplane reaches V_R before its path is parallel again, which does not
demonstrate control; for long reaction delays the window closes (Table 1, t_pd = 2.5 s).

Here a run demonstrates control only if its recovery to a direction parallel to the centerline is
completed (:mod:`flighttest.ground.simulate`; or the airplane lifts off after its path was parallel)
with the deviation on both sides within the limit (``recovered``). Above the window are the speeds
that reach V_R first (``not_parallel``) and those whose full rudder, held until the asymmetry has
settled, swings the airplane beyond the limit on the live-engine side (``exceeded`` or ``departed``
with ``governing_side`` ``live``): the faster the cut, the more the rudder can do. The search scans
downward from just below V_R in steps of ``scan_step``: through the speeds above the window, into
it, and stops at the first failure below it (a live-side failure below controllable speeds starts the
window again: V_MCG is the lowest edge). The lower edge of the window is bisected to ``tolerance``.
When the scan steps straight from ``not_parallel`` to a deviation beyond the limit, the window
(if any) is narrower than the step and lies at the upper end of the parallel speeds (d_max
decreases with speed), so that boundary is bisected and d_max checked there: no narrow window is
missed, and no false V_MCG is reported when there is none (``not_demonstrable``, with the best
d_max found). Assumption, stated: d_max decreases with the engine-failure speed among runs that
come back parallel.

Under that assumption the scan need not run every grid speed between the window's top and its
lower edge: from a pass it jumps to the predicted last pass (1 / d_max extrapolated through the two
lowest passes, at most twice its last step or four grid steps), and a jump that lands on a failure
finds the edge between by a predicted bisection on the grid (:mod:`flighttest.ground.bisection`).
Both end on the step-by-step scan's pair (its lowest pass, and its first failure one step below), so
V_MCG, the window, d_max and the governing run are the step-by-step scan's, to the bit; the search
log is shorter (8 runs instead of 16 on the HUANG example at t_pd 1.5 s), and ``best_d_max``, the
smallest over the runs made, can be larger. A jump that meets a speed above the window (not
parallel, or beyond the limit on the live side) leaves the rest to the steps, which reuse its runs.
The last bisection, to ``tolerance``, runs its predicted straddling pair first the same way.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ..core.atmosphere import tas_to_cas
from ..core.conditions import GroundConditions
from ..core.critical_engine import NO_MOMENT_REASON, engines_to_evaluate, gives_asymmetric_moment, most_adverse
from ..core.results import EngineFailureRun, VmcgResult
from .parameters import GroundModel, build_model
from .bisection import halves, lowest_pass as bisected
from .peaks import run_peaks
from .simulate import DT, run_model

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["find_vmcg", "search_model", "BELOW_FLOOR_REASON"]

#: The reason of an ``ok`` result controllable down to the lowest speed searched (its V_mcg is
#: that speed, and the true V_MCG is at or below it: :attr:`VmcgResult.below_floor`).
BELOW_FLOOR_REASON = ("controllable down to the lowest speed searched ({V:.2f} m/s): V_MCG is at or below it, "
                      "not bracketed")


def find_vmcg(
    aircraft: Aircraft,
    conditions: GroundConditions,
    *,
    tolerance: float = 0.1,
    scan_step: float = 2.0,
    keep_histories: bool = False,
    dt: float | None = None,
    hint: float | None = None,
    peaks: bool = True,
) -> VmcgResult:
    """Lowest engine-failure speed that demonstrates control on the ground (V_MCG).

    Parameters
    ----------
    aircraft : Aircraft
        Aircraft with ground-run data.
    conditions : GroundConditions
        The test point; ``deviation_limit`` [m] and ``deviation_at`` set the criterion;
        ``failed_engine="critical"`` searches the engines of :func:`flighttest.core.critical_engine.engines_to_evaluate`
        and returns the higher V_MCG (a side that cannot demonstrate control at all wins:
        :func:`flighttest.core.critical_engine.most_adverse`).
    tolerance : float
        Width of the final bracket on V_MCG [m/s] (HUANG 2011: delta_VMCG = 0.1 m/s).
    scan_step : float
        Step of the downward scan [m/s].
    keep_histories : bool
        Keep the time history of every run (for the Rerun log); the governing run always has one.
    dt : float, optional
        Integration step [s]; default ``conditions.integration_step`` (the campaign key
        ``integration_step``, ``conditions.INTEGRATION_STEP`` unless set).
    hint : float, optional
        A V_MCG expected near this one, CAS [m/s] (an uncertainty sample: its base point's). The
        downward scan starts on its grid at or just above the hint instead of just below V_R, and
        widens upward while the runs fail, until bracketed: V_mcg is the unhinted search's (the same
        grid, the same bisection) in fewer runs (4 instead of 8 on the HUANG example at t_pd 1.5 s).
        Only the window's upper end differs: the highest controllable speed tried, a lower bound of
        the unhinted one.
    peaks : bool
        Keep the governing run's history and compute its peaks (:attr:`VmcgResult.peaks`); False
        saves a run when only V_MCG is wanted (``governing`` then has no history).

    Returns
    -------
    VmcgResult
        V_mcg (CAS [m/s]) or ``not_demonstrable``, the search log and the governing run;
        ``not_applicable`` (no runs) when a named failed engine is on the plane of symmetry and its
        failure gives no asymmetric moment. An ``ok`` result whose every run recovered is
        controllable down to the lowest speed searched: its V_mcg is that speed, an upper bound
        (:attr:`VmcgResult.below_floor`).
    """
    if conditions.failed_engine != "critical":
        engine = next((e for e in aircraft.engines if e.name == conditions.failed_engine), None)
        if engine is not None and not gives_asymmetric_moment(engine):
            return VmcgResult("not_applicable", None, engine.name, conditions.deviation_limit, None, math.inf, None,
                              (), None, reason=NO_MOMENT_REASON.format(name=engine.name, lateral=engine.lateral),
                              tolerance=tolerance)
    dt = conditions.integration_step if dt is None else dt
    results = [
        search_model(build_model(aircraft, conditions, aircraft.engines[i].name), conditions, tolerance=tolerance,
                     scan_step=scan_step, keep_histories=keep_histories, dt=dt, hint=hint, peaks=peaks)
        for i in engines_to_evaluate(aircraft.engines, conditions.failed_engine, conditions.crosswind)
    ]
    return most_adverse(results, lambda r: r.V_mcg, closeness=lambda r: r.best_d_max)


def search_model(
    model: GroundModel,
    conditions: GroundConditions,
    *,
    tolerance: float = 0.1,
    scan_step: float = 2.0,
    keep_histories: bool = False,
    dt: float = DT,
    V_min: float = 5.0,
    hint: float | None = None,
    peaks: bool = True,
) -> VmcgResult:
    """The V_MCG search of :func:`find_vmcg` on one resolved model (one failed engine)."""
    limit = conditions.deviation_limit
    runs: list[EngineFailureRun] = []
    done: dict[float, EngineFailureRun] = {}  # the runs by speed
    candidates = False  # keep the histories of the runs that may govern (the last bisection's, for the peaks)

    # A run whose CG is 2 limits (plus the half track, for the gear criterion) off the
    # centerline has failed: stop it there, d_max is then a lower bound.
    stop = 2.0 * limit + (model.params.main_gear_half_track if conditions.deviation_at == "main_gear" else 0.0)

    def simulate(V: float) -> EngineFailureRun:
        if V in done:  # a jump's run, met again by the step-by-step scan
            return done[V]
        run = run_model(model, V, dt=dt, deviation_limit=limit, deviation_at=conditions.deviation_at,
                        stop_deviation=stop, keep_history=keep_histories or candidates)
        runs.append(run)
        done[V] = run
        return run

    def passes(run: EngineFailureRun) -> bool:
        return run.summary.outcome == "recovered"

    def live(run: EngineFailureRun) -> bool:  # beyond the limit on the live side: the rudder won, too fast
        s = run.summary
        return s.outcome in ("exceeded", "departed") and s.governing_side == "live"

    def above(run: EngineFailureRun) -> bool:  # a failure of a speed above the window
        return run.summary.outcome == "not_parallel" or live(run)

    def margin(run: EngineFailureRun) -> float | None:  # what the jumps and bisections interpolate
        return _excess(run, conditions)

    # Downward scan from just below V_R: not_parallel ... recovered ... first failure. The lowest
    # speed keeps the ground speed at V_min or more in a headwind (ground speed = TAS + wind_x).
    V_R = float(tas_to_cas(model.params.rotation_speed_tas, model.atmosphere))
    V_min = max(V_min, float(tas_to_cas(V_min - model.params.wind_x, model.atmosphere)))
    V_above = V_R  # lowest speed known not to come back parallel before liftoff (V_R by definition)
    lowest_pass = lower_fail = None
    k_top = max(1, int((V_R - V_min) / scan_step))

    def grid(k: int) -> float:  # the scan's speed k [m/s]
        return round(V_R - k * scan_step, 6)

    # The scan's grid is V_R - k scan_step whether hinted or not: a hint only chooses where on it
    # the scan starts (at or just above the hint), so V_MCG is the unhinted search's.
    k = 1 if hint is None else min(max(1, int((V_R - hint) / scan_step)), k_top)
    run = simulate(grid(k))
    while k > 1 and not (passes(run) or above(run)):
        lower_fail, k = run, k - 1  # a failure at the hint: widen upward until bracketed
        run = simulate(grid(k))
    if lower_fail is not None:  # widened: ``run`` is the first speed above the failures
        if passes(run):
            lowest_pass = run
        elif above(run):
            V_above = run.summary.V_ef
        else:
            lower_fail = run  # every speed up to just below V_R fails
    fine = False  # step by step only (a jump met a speed above the window)
    stride = 1  # the scan's last step [grid steps]: a jump goes at most twice as far
    while lower_fail is None:  # the downward scan, from ``run``
        if passes(run):
            lowest_pass = run
            jump = None if fine else _jump(k, min(k_top, k + max(4, 2 * stride)), grid, runs, passes, margin)
            if jump is not None:
                edge = _jumped(jump, k, grid, simulate, passes, above, margin, runs)
                if edge is None:
                    fine = True  # the scan goes on from k + 1, its runs reused
                elif passes(edge[1]):  # the jump passed: every speed between passes (monotone)
                    k, stride, run = jump, jump - k, edge[1]
                    continue
                else:
                    lowest_pass, lower_fail = edge
                    break
        elif live(run):  # the controllable speeds above it are not V_MCG's window: go on below
            lowest_pass, V_above = None, run.summary.V_ef
        elif above(run) and lowest_pass is None:
            V_above = run.summary.V_ef
        else:
            lower_fail = run
            break
        k += 1
        if k > k_top:
            break
        run = simulate(grid(k))

    if lowest_pass is None and lower_fail is not None:
        # Straight from not_parallel to a failure: a window, if any, is at the parallel boundary.
        lo, hi = lower_fail.summary.V_ef, V_above
        while hi - lo > tolerance and lowest_pass is None:
            run = simulate(0.5 * (lo + hi))
            if passes(run):
                lowest_pass = run
            elif above(run):
                hi = run.summary.V_ef
            else:
                lo, lower_fail = run.summary.V_ef, run

    parallel = [_criterion(r, conditions) for r in runs if r.summary.t_parallel is not None or passes(r)]
    best = min(parallel, default=math.inf)
    if lowest_pass is None:
        reason = ("no engine-failure speed below V_R brings the path back parallel to the centerline before liftoff"
                  if not parallel else f"every run that comes back parallel before liftoff deviates more than "
                  f"{limit:g} m (best d_max {best:.2f} m)")
        return VmcgResult("not_demonstrable", None, model.failed_engine, limit, None, best, None, tuple(runs), None,
                          reason=reason, tolerance=tolerance)

    # Lower edge of the window: bisect between the highest failing and the lowest passing speed.
    # Without a failure below the lowest pass, V_MCG is not bracketed: at or below the floor.
    reason = "" if lower_fail else BELOW_FLOOR_REASON.format(V=lowest_pass.summary.V_ef)
    if lower_fail is not None:
        candidates = peaks
        lowest_pass = bisected(lower_fail.summary.V_ef, lowest_pass, halves(tolerance), simulate, passes, margin,
                               runs)
    window = (lowest_pass.summary.V_ef, max(r.summary.V_ef for r in runs if passes(r)))
    # the governing run with its history: the bisection's own (a pass never reaches the stop), else run again
    governing = lowest_pass if lowest_pass.history is not None or not peaks else run_model(
        model, lowest_pass.summary.V_ef, dt=dt, deviation_limit=limit, deviation_at=conditions.deviation_at,
        keep_history=True)
    if not keep_histories and candidates:  # the log without them, as asked
        runs = [EngineFailureRun(r.summary) for r in runs]
    return VmcgResult("ok", lowest_pass.summary.V_ef, model.failed_engine, limit, _criterion(lowest_pass, conditions),
                      best, window, tuple(runs), governing, reason=reason, tolerance=tolerance,
                      peaks=run_peaks(model, governing) if peaks else None)


def _jump(k: int, k_max: int, grid, runs: list[EngineFailureRun], passes, excess) -> int | None:
    """The scan index the pass at index ``k`` jumps to, or None (the next step, k + 1).

    The predicted last pass: the grid speed at or above where the secant through the margins of
    the two lowest passes so far (:func:`_excess`, 1 / d about linear in the speed) reaches the
    limit, at most ``k_max`` (the caller's: twice the last step, so that a poor extrapolation far
    from the edge costs little); None with fewer than two such passes or a jump of one step.
    """
    V_k = grid(k)
    points = sorted((r.summary.V_ef, excess(r)) for r in runs if passes(r) and r.summary.V_ef >= V_k)
    points = [(V, e) for V, e in points if e is not None and math.isfinite(e)][:2]
    if len(points) < 2:
        return None
    (V0, e0), (V1, e1) = points
    if not e1 < e0 < 0.0:  # the margin shrinks toward lower speeds, or no prediction
        return None
    V_star = V0 - e0 * (V1 - V0) / (e1 - e0)
    target = min(k_max, int(math.floor((grid(0) - V_star) / (grid(0) - grid(1)) + 1e-9)))
    return target if target > k + 1 else None


def _jumped(target: int, k: int, grid, simulate, passes, above, excess, runs) -> tuple | None:
    """The run at the jump's ``target`` index from the pass at ``k``, and the scan's edge below that pass.

    Returns (None, the target's run) when it passes; (the scan's lowest pass, its first failure) on
    adjacent indices when it fails, found between ``k`` and ``target`` by :func:`lowest_pass` on the
    scan's grid (what the step-by-step scan finds when the outcome is monotone); None when a run
    there is above the window (not parallel before liftoff, or beyond the limit on the live side),
    where the step-by-step scan must decide.
    """
    landed = simulate(grid(target))
    if passes(landed):
        return None, landed
    if above(landed):
        return None
    index = {grid(j): j for j in range(k, target + 1)}

    def split(lo: float, hi: float) -> float | None:
        i_lo, i_hi = index[lo], index[hi]
        return grid((i_lo + i_hi) // 2) if i_lo - i_hi > 1 else None

    hi = next(r for r in runs if r.summary.V_ef == grid(k))
    edge = bisected(grid(target), hi, split, simulate, passes, excess, runs)
    if any(above(r) for r in runs if grid(target) <= r.summary.V_ef <= grid(k)):
        return None
    fail = next(r for r in runs if r.summary.V_ef == grid(index[edge.summary.V_ef] + 1))
    return edge, fail


def _excess(run: EngineFailureRun, conditions: GroundConditions) -> float | None:
    """The margin 1 / limit - 1 / criterion [1/m] (negative: within the limit) of a run recovered or beyond the
    limit on the failed side, what the predictions interpolate (1 / d_max is about linear in the engine-failure
    speed: on the HUANG example its steps over 2 m/s stay within 0.028-0.035 1/m from 56.7 down to 38.7 m/s,
    while d_max's own grow from 0.2 to 2.4 m); None for a failure of another kind."""
    s = run.summary
    if s.outcome == "recovered" or (s.outcome == "exceeded" and s.governing_side == "failed"
                                    and s.ended_by != "deviation_stop"):  # (stopped: d_max only a lower bound)
        criterion = _criterion(run, conditions)
        return 1.0 / conditions.deviation_limit - 1.0 / criterion if criterion > 0.0 else None
    return None


def _criterion(run: EngineFailureRun, conditions: GroundConditions) -> float:
    """The deviation the limit applies to [m]: the larger of the failed and the live side's, CG or main gear."""
    s = run.summary
    if conditions.deviation_at == "main_gear":
        return max(s.d_max_main_gear, s.d_max_live_main_gear or 0.0)
    return max(s.d_max, s.d_max_live or 0.0)
