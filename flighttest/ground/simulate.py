"""One engine-failure run of the takeoff (HUANG 2011 sections 3-5 and step 4 of section 6).

From the engine-failure speed on the centerline, the aircraft-pilot model is integrated with the
pilot's inputs (:mod:`flighttest.ground.pilot`) until recovery to a direction parallel to the
centerline is completed (CS/FAR 25.149(e)), liftoff at V_R, a departure, or a time limit.

Completed recovery
------------------
The first return of the path to parallel (track angle chi crossing zero from the failed side) is
not enough: with a short reaction delay it can be a transient while the failed engine still gives
30-50 % of its thrust, and the path then turns back toward the failed engine. The *settling time*
is the first instant at which

1. the failed engine's thrust has settled: what is left of its spool-down transient
   (T_i0 - T_end) f(t) (eq. 25 generalised, :func:`flighttest.ground.forces.engine_thrust`) is within
   ``integrate.SETTLED`` (5 %) of its initial amount, i.e. t >= T_p ln(1 / SETTLED) = 3.0 T_p, or
   where the spool-down table falls to 5 %; and
2. the rudder and aileron have travelled to within 5 % of their commands,
   t >= t_pd + t_ramp + 3.0 max(T_r, T_a), t_ramp the time a ramp rudder command takes from its
   pre-failure value to the rudder limit (0 for a step).

The pilot holds full rudder until HUANG's t1 (:mod:`flighttest.ground.pilot`). Recovery is
*completed* at the first return of the path to parallel (either way) at or after t1 and the settling
time with control to spare: the rudder that would stop the yaw acceleration there,
delta_r - I_z dr/dt / (q S b C_n_dr), within full rudder (on a slippery runway the path can come
back parallel while the engine's thrust still decays, and full rudder then cannot hold it); at t1
itself when the path came back parallel in the step that ends there. With ``hold_full_rudder`` (no
return is flown, the rudder stays full) it is completed at t1, after the settling time with neither
the path nor the nose toward the failed engine. The yaw acceleration itself is no condition (issue 12
had it): from t1 the pilot eases the rudder on purpose, which turns the yaw acceleration toward the
failed engine; the rudder that would stop it is. The run continued to V_R checks what follows.
Liftoff at V_R after the path was parallel, or with a path that never pointed toward the failed engine, completes
the recovery too (the ground run is over).

d_max is the largest deviation of the CG (and of the outermost main wheel on the failed side)
*toward the failed engine* from the cut to completed recovery; ``d_max_live`` the same toward the
live engine. The limit applies to both: ``governing_side`` says which came nearer to it.
Outcomes (:data:`flighttest.core.results.Outcome`): ``recovered`` when recovery is completed with both
within the limit; ``exceeded`` when either passes the limit first; ``departed`` when the airplane
leaves the runway, the tire data or a safe yaw rate before (:data:`~flighttest.ground.integrate.DEPARTURES`,
``RunSummary.departure``); otherwise ``not_parallel``. ``end="rotation"`` keeps integrating after
completed recovery with the same pilot until V_R, a departure or the time limit, so that anyone can
check a reported V_MCG: ``RunSummary.toward_failed_max`` and ``toward_live_max`` are then the
largest deviations over the whole run.

The compiled integration (RK4, exact lags, events, checks) is :mod:`flighttest.ground.integrate`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..core.atmosphere import cas_to_tas, tas_to_cas
from ..core.conditions import INTEGRATION_STEP, GroundConditions
from ..core.critical_engine import engine_for_single_case
from ..core.results import EngineFailureRun, RunSummary, TimeHistory
from .integrate import DEPARTURES, ENDED_BY, FAULTS, integrate
from .model import N_STATE, Output, State, n_outputs
from .packed import PackedTables
from .parameters import NO_ENGINE, GroundModel, GroundParameters, build_model
from .pilot import FIXED, UNLOAD_NOSE_WHEEL
from .trim import crosswind_trim, steady_elevator

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["simulate_engine_failure", "run_model", "DT", "T_MAX"]

#: Default integration step [s] (one default for the API and campaigns: ``conditions.INTEGRATION_STEP``).
DT = INTEGRATION_STEP
#: Longest run [s] after the cut.
T_MAX = 60.0

def run_model(
    model: GroundModel,
    V_ef: float,
    *,
    dt: float = DT,
    t_max: float = T_MAX,
    deviation_limit: float = 9.0,
    deviation_at: str = "cg",
    stop_deviation: float = 0.0,
    keep_history: bool = False,
    end: str = "parallel",
) -> EngineFailureRun:
    """Simulate one engine failure on a resolved :class:`GroundModel`.

    Parameters
    ----------
    V_ef : float
        Engine-failure speed, calibrated airspeed [m/s].
    dt : float
        Integration step [s].
    t_max : float
        Time limit after the cut [s].
    deviation_limit : float
        Limit that classifies the run as ``recovered`` or ``exceeded`` [m].
    deviation_at : {"cg", "main_gear"}
        Which deviation the limit applies to: the CG's, or the outermost main wheel's distance from
        the centerline (which includes the half track).
    stop_deviation : float
        Stop as soon as the deviation on either side exceeds this before recovery is completed [m]
        (0: never); d_max is then a lower bound.
    keep_history : bool
        Record and return the time history.
    end : {"parallel", "rotation"}
        ``"parallel"``: stop where recovery to a direction parallel to the centerline is completed
        (module docstring); ``"rotation"``: keep integrating with the same pilot until V_R, a
        departure or ``t_max``, to check what the airplane does after a reported V_MCG. The outcome
        and d_max are the same in both.

    Raises
    ------
    FloatingPointError
        When a state becomes non-finite or the history outgrows its buffer (``FAULTS``), naming the
        cause: a numerical failure. A departure is an outcome (``RunSummary.departure``).
    """
    if end not in ("parallel", "rotation"):
        raise ValueError(f"end must be 'parallel' or 'rotation', not {end!r}")
    if not dt > 0.0:
        raise ValueError(f"the integration step must be positive, not {dt!r} s")
    atm = model.atmosphere
    tas = float(cas_to_tas(V_ef, atm))
    params = model.params
    # The airplane runs along the centerline into the wind: ground speed = TAS - headwind.
    V_k0 = tas + params.wind_x
    if V_k0 < 1.0:
        raise ValueError(f"an engine failure at {V_ef:.2f} m/s CAS in this wind is a ground speed of {V_k0:.2f} m/s: "
                         "the takeoff-run model needs the airplane rolling (>= 1 m/s)")
    psi0 = 0.0
    if params.wind_y != 0.0:
        params, psi0 = _crosswind_trim(params, model.packed, V_k0)
    if params.elevator_law == FIXED:
        params = params._replace(elevator_fixed=_pre_cut_elevator(params, model.packed, V_k0, psi0))
    # rows: the steps, those before t_pd, and steps cut at a low path speed (below ~2 m/s at dt 0.04 s)
    n_max = int(math.ceil(t_max / dt)) + int(math.ceil(model.t_pd / dt)) + 1000 if keep_history else 0
    # (empty: the integrator writes the rows it returns, and a long buffer's untouched pages cost nothing)
    hist_t = np.empty(n_max)
    hist_state = np.empty((n_max, N_STATE))
    hist_outputs = np.empty((n_max, n_outputs(len(model.engine_names))))
    (ended, d_max, t_dmax, x_dmax, d_gear, t_end, Va_end, n, t_par, t_rec, toward, toward_gear, fault, t_fault,
     l_max, l_gear, away, away_gear, t_1, departure, t_dep, pedal) = integrate(
        V_k0, psi0, model.t_pd, dt, t_max, stop_deviation, end == "rotation", params, model.packed, keep_history,
        hist_t, hist_state, hist_outputs)
    if fault:
        raise FloatingPointError(
            f"the ground-run integration left the physical range at t = {t_fault:.3f} s after an engine failure at "
            f"{V_ef:.2f} m/s CAS (step {dt:g} s): {FAULTS[fault]}")
    ended_by = ENDED_BY[ended]
    failed_side, live_side = (d_gear, l_gear) if deviation_at == "main_gear" else (d_max, l_max)
    worst = max(failed_side, live_side)
    departed = departure and (t_rec < 0.0 or t_dep <= t_rec)
    if departed:
        outcome = "departed"
    elif t_rec >= 0.0:
        outcome = "recovered" if worst <= deviation_limit else "exceeded"
    elif ended_by == "deviation_stop" or ((t_par >= 0.0 or t_1 >= 0.0) and worst > deviation_limit):
        outcome = "exceeded"  # beyond the limit before recovery was completed
    else:
        outcome = "not_parallel"
    summary = RunSummary(
        V_ef=float(V_ef), outcome=outcome, d_max=float(d_max), t_d_max=float(t_dmax), x_d_max=float(x_dmax),
        d_max_main_gear=float(d_gear), t_end=float(t_end), V_end=float(tas_to_cas(Va_end, atm)), ended_by=ended_by,
        t_parallel=float(t_par) if t_par >= 0.0 else None, t_recovered=float(t_rec) if t_rec >= 0.0 else None,
        toward_failed_max=float(toward), toward_failed_max_main_gear=float(toward_gear),
        d_max_live=float(l_max), d_max_live_main_gear=float(l_gear),
        governing_side="live" if live_side > failed_side else "failed",
        toward_live_max=float(away), toward_live_max_main_gear=float(away_gear),
        t_takeover=float(t_1) if t_1 >= 0.0 else None,
        departure=DEPARTURES[departure], t_departure=float(t_dep) if departure else None,
        peak_pedal_force=float(pedal) if model.pedal_force is not None else None,
    )
    history = _history(model, hist_t[:n], hist_state[:n], hist_outputs[:n]) if keep_history else None
    return EngineFailureRun(summary, history)


def _pre_cut_elevator(params: GroundParameters, tables: PackedTables, V_k0: float, psi0: float) -> float:
    """The elevator [rad] held before the cut: the ``unload_nose_wheel`` deflection in the steady run at the cut."""
    state = np.zeros(N_STATE)
    state[State.V_K], state[State.PSI], state[State.DELTA_R] = V_k0, psi0, params.rudder_trim
    held = params._replace(elevator_law=UNLOAD_NOSE_WHEEL)
    return float(steady_elevator(state, held, tables, np.zeros(N_STATE), np.zeros(n_outputs(tables.n_engines))))


def _crosswind_trim(params: GroundParameters, tables: PackedTables, V_k0: float) -> tuple[GroundParameters, float]:
    """Rudder and heading that hold the all-engines run straight on the centerline in a crosswind.

    Before the cut the path is the centerline (25.149(e)); in a crosswind the pilot holds some
    rudder and the airplane a small heading offset, so that side force and yawing moment balance
    with chi = 0 and r = 0. Solved by Newton's method on the compiled derivatives
    (:func:`flighttest.ground.integrate.crosswind_trim`); the pilot keeps
    that rudder until he reacts to the failure (eq. 21).

    Returns
    -------
    params, psi0
        The parameters with the trim rudder ``rudder_trim`` [rad], and the heading [rad].
    """
    # before the cut a fixed elevator is the nose-load one it was set to (:func:`_pre_cut_elevator`)
    trimmed = params._replace(failed_engine=NO_ENGINE,
                              elevator_law=UNLOAD_NOSE_WHEEL if params.elevator_law == FIXED else params.elevator_law)
    n_out = n_outputs(tables.n_engines)
    rudder, psi0 = crosswind_trim(trimmed, tables, V_k0, np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(n_out))
    return params._replace(rudder_trim=float(rudder)), float(psi0)


def _history(model: GroundModel, t, state, outputs) -> TimeHistory:
    params = model.params
    fi = params.failed_engine
    side = 0.0 if fi < 0 else float(np.sign(model.tables.engine_lateral[fi]))
    side = side or 1.0
    # one copy of each block (the integrator's buffers are longer than the run); fields are views of it
    t, state, outputs = t.copy(), state.copy(), outputs.copy()
    psi = state[:, State.PSI]
    return TimeHistory(
        t=t,
        x=state[:, State.X_E],
        y=state[:, State.Y_E],
        y_main_gear=(state[:, State.Y_E] - params.main_gear_arm * np.sin(psi)
                     + side * params.main_gear_half_track * np.cos(psi)),
        V=state[:, State.V_K],
        V_cas=np.asarray(tas_to_cas(outputs[:, Output.V_A], model.atmosphere)),
        psi=psi,
        chi=state[:, State.CHI],
        beta_k=state[:, State.CHI] - psi,
        r=state[:, State.R],
        delta_r=state[:, State.DELTA_R],
        delta_a=state[:, State.DELTA_A],
        delta_e=state[:, State.DELTA_E],
        thrust=outputs[:, Output.THRUST:],
        N_main_left=outputs[:, Output.N_MAIN_LEFT],
        N_main_right=outputs[:, Output.N_MAIN_RIGHT],
        N_nose=outputs[:, Output.N_NOSE],
        Fy_main_left=outputs[:, Output.FY_MAIN_LEFT],
        Fy_main_right=outputs[:, Output.FY_MAIN_RIGHT],
        Fy_nose=outputs[:, Output.FY_NOSE],
        engine_names=model.engine_names,
    )


def simulate_engine_failure(
    aircraft: Aircraft,
    conditions: GroundConditions,
    V_ef: float,
    *,
    failed_engine: str | None = "default",
    keep_history: bool = True,
    dt: float | None = None,
    end: str = "parallel",
) -> EngineFailureRun:
    """Simulate the takeoff run after one engine fails at ``V_ef``.

    Parameters
    ----------
    aircraft : Aircraft
        Aircraft with ground-run data.
    conditions : GroundConditions
        The test point (weight, CG, t_pd, atmosphere, wind, options).
    V_ef : float
        Engine-failure speed, calibrated airspeed [m/s].
    failed_engine : str or None
        Engine that fails; ``"default"`` takes ``conditions.failed_engine`` (``critical`` there
        is :func:`flighttest.core.critical_engine.engine_for_single_case`, the right outboard engine);
        ``None`` keeps all engines running.
    keep_history : bool
        Return the time history with the summary.
    dt : float, optional
        Integration step [s]; default ``conditions.integration_step``.
    end : {"parallel", "rotation"}
        Where the run stops: at completed recovery to a direction parallel to the centerline
        (what the V_MCG search uses), or at V_R with the same pilot (to check a reported V_MCG:
        the airplane's path after the recovery; the flight review's as-flown prediction). Outcome
        and d_max are the same.

    Returns
    -------
    EngineFailureRun
        Summary (d_max [m], when and where, outcome) and the time history.
    """
    if failed_engine == "default":
        failed_engine = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)].name
    model = build_model(aircraft, conditions, failed_engine)
    return run_model(model, V_ef, dt=conditions.integration_step if dt is None else dt, deviation_limit=conditions.deviation_limit,
                     deviation_at=conditions.deviation_at, keep_history=keep_history, end=end)
