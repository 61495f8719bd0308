"""One engine-failure run of the takeoff (HUANG 2011 sections 3-5 and step 4 of section 6).

From the engine-failure speed on the centerline, the aircraft-pilot model is integrated until the
path is parallel to the centerline again (d_max is reached there), liftoff at V_R, or a time
limit. Fixed-step classical Runge-Kutta (RK4), compiled with numba; the step grid is broken at
the pilot's reaction t_pd so that no step straddles the rudder and aileron command step (an RK
step across it makes an O(dt) error). The path-parallel and liftoff events are located inside the
last step by interpolation.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from ..atmosphere import cas_to_tas, tas_to_cas
from ..conditions import GroundConditions
from ..critical_engine import engine_for_single_case
from ..results import EngineFailureRun, RunSummary, TimeHistory
from .forces import airflow
from .model import N_STATE, Output, State, derivatives, n_outputs
from .parameters import NO_ENGINE, GroundModel, GroundParameters, GroundTables, build_model

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["simulate_engine_failure", "run_model", "DT", "T_MAX"]

#: Default integration step [s]; halving it changes V_MCG by < 0.05 m/s (tests/unit/test_ground_invariants.py).
DT = 0.02
#: Longest run [s] after the cut.
T_MAX = 60.0

_ENDED_BY = ("parallel", "liftoff", "time_limit", "deviation_stop")


@njit(cache=True)
def _rk4_step(t, dt, state, reacted, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new_state):
    """One classical RK4 step of ``dt`` [s] from ``state`` at ``t`` into ``new_state``.

    ``k1`` ... ``k4`` and ``tmp`` are work arrays; ``outputs_start`` receives the outputs at
    (t, state), the start of the step, ``outputs`` those of the last stage.
    """
    derivatives(t, state, reacted, params, tables, k1, outputs_start)
    for j in range(N_STATE):
        tmp[j] = state[j] + 0.5 * dt * k1[j]
    derivatives(t + 0.5 * dt, tmp, reacted, params, tables, k2, outputs)
    for j in range(N_STATE):
        tmp[j] = state[j] + 0.5 * dt * k2[j]
    derivatives(t + 0.5 * dt, tmp, reacted, params, tables, k3, outputs)
    for j in range(N_STATE):
        tmp[j] = state[j] + dt * k3[j]
    derivatives(t + dt, tmp, reacted, params, tables, k4, outputs)
    for j in range(N_STATE):
        new_state[j] = state[j] + dt * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0


@njit(cache=True)
def _main_gear_y(state, side, params):
    """Lateral position [m] of the outermost main wheel on the ``side`` (+1 right) of the failed engine."""
    return (state[State.Y_E] - params.main_gear_arm * math.sin(state[State.PSI])
            + side * params.main_gear_half_track * math.cos(state[State.PSI]))


@njit(cache=True)
def _steady_elevator(state, params, tables, d_state, outputs):
    """The elevator the pilot holds at ``state`` before the cut (its command, settled) [rad]."""
    state[State.DELTA_E] = 0.0
    derivatives(0.0, state, False, params, tables, d_state, outputs)
    return d_state[State.DELTA_E] * params.elevator_time_constant


@njit(cache=True)
def _record(hist_t, hist_state, hist_outputs, n, t, state, outputs):
    """Store time, state and outputs as row ``n`` of the history; return the next row."""
    hist_t[n] = t
    hist_state[n, :] = state
    hist_outputs[n, :] = outputs
    return n + 1


@njit(cache=True)
def _integrate(V_k0, psi0, t_pd, dt, t_max, stop_deviation, params, tables, record, hist_t, hist_state, hist_outputs):
    """Integrate one run from the cut at path speed ``V_k0`` [m/s] and heading ``psi0`` [rad].

    ``t_pd`` [s] is the pilot's reaction, ``dt`` [s] the step, ``t_max`` [s] the time limit;
    ``stop_deviation`` [m] stops the run once |y_e| exceeds it (0: never). With ``record`` each
    step is stored in the ``hist_*`` arrays.

    Returns
    -------
    tuple
        (ended_by index into ``_ENDED_BY``, d_max [m], t at d_max [s], x_e at d_max [m],
        main-gear d_max [m], t_end [s], airspeed at the end [m/s], rows recorded).
    """
    n_out = Output.THRUST + tables.engine_lateral.shape[0]
    state = np.zeros(N_STATE)
    state[State.V_K] = V_k0
    state[State.PSI] = psi0
    state[State.DELTA_R] = params.rudder_trim
    new = np.zeros(N_STATE)
    k1, k2, k3, k4, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    outputs, outputs_start = np.zeros(n_out), np.zeros(n_out)
    state[State.DELTA_E] = _steady_elevator(state, params, tables, k1, outputs)
    fi = params.failed_engine
    side = 0.0 if fi < 0 else math.copysign(1.0, tables.engine_lateral[fi])
    # Steps before the reaction, shortened to end exactly at t_pd (none when t_pd = 0).
    n1 = int(math.ceil(t_pd / dt - 1e-9)) if t_pd > 0.0 else 0
    dt1 = t_pd / n1 if n1 > 0 else dt
    t = 0.0
    k = 0
    n_rec = 0
    d_max, t_dmax, x_dmax = 0.0, 0.0, 0.0
    d_gear = abs(_main_gear_y(state, side, params)) if side != 0.0 else 0.0
    ended = 2
    while True:
        reacted = k >= n1
        step = dt if reacted else dt1
        if t + step > t_max:
            step = t_max - t
        if step <= 1e-12:
            ended = 2
            break
        _rk4_step(t, step, state, reacted, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new)
        if record:
            n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs_start)
        t_new = t + step
        chi0, chi1 = state[State.CHI], new[State.CHI]
        # Event 1: path parallel to the centerline again (side * chi from > 0 to <= 0).
        if side != 0.0 and side * chi0 > 0.0 and side * chi1 <= 0.0:
            theta = chi0 / (chi0 - chi1)
            # Cubic Hermite on y_e with dy_e/dt = V_k sin chi at both ends; linear on the rest.
            dy0 = state[State.V_K] * math.sin(chi0) * step
            dy1 = new[State.V_K] * math.sin(chi1) * step
            th2, th3 = theta * theta, theta * theta * theta
            y_ev = ((2 * th3 - 3 * th2 + 1) * state[State.Y_E] + (th3 - 2 * th2 + theta) * dy0
                    + (-2 * th3 + 3 * th2) * new[State.Y_E] + (th3 - th2) * dy1)
            for j in range(N_STATE):
                new[j] = state[j] + theta * (new[j] - state[j])
            new[State.Y_E] = y_ev
            t_new = t + theta * step
            ended = 0
        else:
            # Event 2: liftoff when the airspeed reaches V_R.
            Va0 = airflow(state[State.V_K], chi0, state[State.PSI], params)[0]
            Va1 = airflow(new[State.V_K], chi1, new[State.PSI], params)[0]
            if Va1 >= params.rotation_speed_tas:
                theta = (params.rotation_speed_tas - Va0) / (Va1 - Va0) if Va1 > Va0 else 1.0
                theta = min(max(theta, 0.0), 1.0)
                for j in range(N_STATE):
                    new[j] = state[j] + theta * (new[j] - state[j])
                t_new = t + theta * step
                ended = 1
        for j in range(N_STATE):
            state[j] = new[j]
        t = t_new
        k += 1
        dev = abs(state[State.Y_E])
        if dev > d_max:
            d_max, t_dmax, x_dmax = dev, t, state[State.X_E]
        if side != 0.0:
            d_gear = max(d_gear, abs(_main_gear_y(state, side, params)))
        if ended != 2:
            break
        if t >= t_max - 1e-12:
            ended = 2
            break
        if stop_deviation > 0.0 and dev > stop_deviation:
            ended = 3
            break
    derivatives(t, state, k >= n1, params, tables, k1, outputs)
    if record:
        n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs)
    return ended, d_max, t_dmax, x_dmax, d_gear, t, outputs[Output.V_A], n_rec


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
        Stop as soon as |y| exceeds this [m] (0: never); d_max is then a lower bound.
    keep_history : bool
        Record and return the time history.
    """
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
        params, psi0 = _crosswind_trim(params, model.tables, V_k0)
    n_max = int(math.ceil(t_max / dt)) + int(math.ceil(model.t_pd / dt)) + 4 if keep_history else 0
    hist_t = np.zeros(n_max)
    hist_state = np.zeros((n_max, N_STATE))
    hist_outputs = np.zeros((n_max, n_outputs(len(model.engine_names))))
    ended, d_max, t_dmax, x_dmax, d_gear, t_end, Va_end, n = _integrate(
        V_k0, psi0, model.t_pd, dt, t_max, stop_deviation, params, model.tables, keep_history, hist_t, hist_state,
        hist_outputs)
    ended_by = _ENDED_BY[ended]
    if ended_by == "parallel":
        d = d_gear if deviation_at == "main_gear" else d_max
        outcome = "recovered" if d <= deviation_limit else "exceeded"
    elif ended_by == "deviation_stop":
        outcome = "exceeded"
    else:
        outcome = "not_parallel"
    summary = RunSummary(
        V_ef=float(V_ef), outcome=outcome, d_max=float(d_max), t_d_max=float(t_dmax), x_d_max=float(x_dmax),
        d_max_main_gear=float(d_gear), t_end=float(t_end), V_end=float(tas_to_cas(Va_end, atm)), ended_by=ended_by,
    )
    history = _history(model, hist_t[:n], hist_state[:n], hist_outputs[:n]) if keep_history else None
    return EngineFailureRun(summary, history)


def _crosswind_trim(params: GroundParameters, tables: GroundTables, V_k0: float) -> tuple[GroundParameters, float]:
    """Rudder and heading that hold the all-engines run straight on the centerline in a crosswind.

    Before the cut the path is the centerline (25.149(e)); in a crosswind the pilot holds some
    rudder and the airplane a small heading offset, so that side force and yawing moment balance
    with chi = 0 and r = 0. Solved by Newton's method on the compiled derivatives; the pilot keeps
    that rudder until he reacts to the failure (eq. 21).

    Returns
    -------
    params, psi0
        The parameters with the trim rudder ``rudder_trim`` [rad], and the heading [rad].
    """
    d_state, outputs = np.zeros(N_STATE), np.zeros(n_outputs(tables.engine_lateral.shape[0]))

    def residual(z):
        trimmed = params._replace(failed_engine=NO_ENGINE, rudder_trim=z[0])
        state = np.zeros(N_STATE)
        state[State.V_K], state[State.PSI], state[State.DELTA_R] = V_k0, z[1], z[0]
        state[State.DELTA_E] = _steady_elevator(state, trimmed, tables, d_state, outputs)
        derivatives(0.0, state, False, trimmed, tables, d_state, outputs)
        return np.array([d_state[State.CHI], d_state[State.R]])

    z = np.zeros(2)
    for _ in range(20):
        f = residual(z)
        J = np.empty((2, 2))
        for j in range(2):
            dz = np.zeros(2)
            dz[j] = 1e-7
            J[:, j] = (residual(z + dz) - f) / 1e-7
        step = np.linalg.solve(J, -f)
        z += step
        if np.max(np.abs(step)) < 1e-12:
            break
    return params._replace(rudder_trim=float(z[0])), float(z[1])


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
    dt: float = DT,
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
        is :func:`flighttest.critical_engine.engine_for_single_case`, the right outboard engine);
        ``None`` keeps all engines running.
    keep_history : bool
        Return the time history with the summary.
    dt : float
        Integration step [s].

    Returns
    -------
    EngineFailureRun
        Summary (d_max [m], when and where, outcome) and the time history.
    """
    if failed_engine == "default":
        failed_engine = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)].name
    model = build_model(aircraft, conditions, failed_engine)
    return run_model(model, V_ef, dt=dt, deviation_limit=conditions.deviation_limit,
                     deviation_at=conditions.deviation_at, keep_history=keep_history)
