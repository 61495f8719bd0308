"""One engine-failure run of the takeoff (HUANG 2011 sections 3-5 and step 4 of section 6).

From the engine-failure speed on the centerline, the aircraft-pilot model is integrated with the
pilot's inputs (:mod:`flighttest.ground.pilot`) until recovery to a direction parallel to the
centerline is completed (CS/FAR 25.149(e)), liftoff at V_R, or a time limit.

Completed recovery
------------------
The first return of the path to parallel (track angle chi crossing zero from the failed side) is
not enough: with a short reaction delay it can be a transient while the failed engine still gives
30-50 % of its thrust, and the same inputs then let the path turn back toward the failed engine.
Recovery is *completed* at the first instant at which all of these hold:

1. the path has been parallel to the centerline at least once since the cut;
2. the failed engine's thrust has settled: what is left of its spool-down transient
   (T_i0 + D_wm) exp(-t / T_p) of eq. 25 is within ``SETTLED`` (5 %) of its initial amount,
   i.e. t >= T_p ln(1 / SETTLED) = 3.0 T_p; and the rudder and aileron have travelled to within
   5 % of their commands, t >= t_pd + 3.0 max(T_r, T_a);
3. neither the path, the yaw rate nor the yaw acceleration points toward the failed engine
   (side * chi <= 0, side * r <= 0, side * dr/dt <= 0, side = +1 for an engine right of the CG).

Liftoff at V_R after the path has been parallel also ends the recovery (the ground run is over).
d_max is the largest deviation of the CG (and of the outermost main wheel on the failed side)
*toward the failed engine* from the cut to completed recovery; the pilot model holds full rudder,
so a recovered airplane may later swing past the centerline, which is not a deviation toward the
failed engine. Outcomes (:data:`flighttest.results.Outcome`): ``recovered`` when recovery is
completed before V_R with d_max within the limit; ``exceeded`` when the deviation passes the limit
first (the path turned back after a transient return to parallel, or never came back); otherwise
``not_parallel``. ``end="rotation"`` keeps integrating after completed recovery with the same
inputs until V_R or the time limit, so that anyone can check a reported V_MCG:
``RunSummary.toward_failed_max`` is then the largest deviation toward the failed engine over the
whole run (counted while the path stays within 90 deg of the runway direction: full rudder held
long after a recovery ground-loops the airplane).

Numerics
--------
Fixed-step classical Runge-Kutta (RK4) for the kinematic states (x_e, y_e, V_k, chi, psi, r),
compiled with numba. The rudder, aileron and elevator are not RK4 states: over each step they follow
the exact solution of their first-order lags with the pilot's command held at its value at the
start of the step, delta = c + (delta_0 - c) exp(-tau / T). That is stable for every time constant
T > 0 and tends to the step input as T -> 0 (an RK4 stage on a lag diverges for T below about
dt / 2.8, 7 ms at the default step). The engine spool-down (eq. 25) is the closed form in t, exact
for any T_p. At a very low path speed the tires make the track angle a fast mode (rate up to
K(0) g / V_k); the step is cut there to keep RK4 stable (:data:`TIRE_MODE_STEP`; below about
2 m/s at the default step). The step grid is broken at the pilot's reaction t_pd so that no step straddles the
rudder and aileron command step (an RK step across it makes an O(dt) error). The path-parallel
event (and the peak of the deviation there, by cubic Hermite interpolation of y_e) and liftoff are
located inside their step. A non-finite or unphysical state (NaN, path speed <= 0, |beta_k| > 90
deg, |r| > 2 rad/s) stops the run with a :class:`FloatingPointError` naming the cause, so that the
point is an error, never a result. The step ``dt`` is a parameter (default :data:`DT` = 0.04 s:
V_MCG within 0.005 m/s, d_max within 5 mm of a 5 ms step on both example airplanes); the step-size
convergence is tested in ``tests/unit/test_ground_numerics.py``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from ..atmosphere import cas_to_tas, tas_to_cas
from ..conditions import INTEGRATION_STEP, GroundConditions
from ..critical_engine import engine_for_single_case
from ..results import EngineFailureRun, RunSummary, TimeHistory
from .forces import airflow
from .model import N_STATE, Output, State, derivatives, n_outputs
from .parameters import NO_ENGINE, GroundModel, GroundParameters, GroundTables, build_model

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["simulate_engine_failure", "run_model", "DT", "T_MAX"]

#: Default integration step [s] (one default for the API and campaigns: ``conditions.INTEGRATION_STEP``).
DT = INTEGRATION_STEP
#: Longest run [s] after the cut.
T_MAX = 60.0

_ENDED_BY = ("parallel", "liftoff", "time_limit", "deviation_stop")
#: What :func:`_integrate` found unphysical (index 0: nothing).
_FAULTS = ("", "a state is not finite (NaN or infinite)", "the path speed fell to zero or below",
           "the path sideslip |beta_k| exceeds 90 deg", "the yaw rate |r| exceeds 2 rad/s (115 deg/s)",
           "the time history outgrew its buffer (steps cut at a very low path speed)")
#: Completed recovery: the failed engine's transient thrust and the rudder and aileron travel left
#: are within this fraction of their initial amounts (a time of ln(1 / SETTLED) = 3.0 time constants).
SETTLED = 0.05
#: Path sideslip beyond which the run is stopped as unphysical [rad] (the airplane going sideways).
BETA_K_MAX = 0.5 * math.pi
#: Yaw rate beyond which the run is stopped as unphysical [rad/s].
YAW_RATE_MAX = 2.0
#: Largest (tire mode rate x step) [-]; RK4 is stable below 2.8.
TIRE_MODE_STEP = 1.4
_N_KINEMATIC = int(State.DELTA_R)  # x_e ... r: the RK4 states; the surfaces follow their exact lags


@njit(cache=True, inline="always")
def _lag(delta0, command, decay):
    """Exact first-order lag: the deflection after a time whose decay factor exp(-t / T) is ``decay``."""
    return command + (delta0 - command) * decay


@njit(cache=True)
def _rk4_stages(t, h, state, reacted, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new_state):
    """One step of ``h`` [s] from ``state`` at ``t`` into ``new_state``, ``k1`` and ``outputs_start`` given.

    The kinematic states (x_e ... r) take a classical RK4 step. The surfaces are not RK4 states:
    each follows the exact solution of its lag 1 / (T s + 1) with the pilot's command held at its
    value at the start of the step, delta(t + tau) = c + (delta(t) - c) exp(-tau / T), at the
    stages (tau = h/2, h) and at the end. That is stable for every T > 0 and tends to the step
    input as T -> 0 (an RK4 stage on the lag diverges for T below about h / 2.8). ``k1`` and
    ``outputs_start`` are the derivative and outputs at (t, state); ``k2`` ... ``k4``, ``tmp`` and
    ``outputs`` are work arrays.
    """
    c_r = outputs_start[Output.RUDDER_COMMAND]
    c_a = outputs_start[Output.AILERON_COMMAND]
    c_e = outputs_start[Output.ELEVATOR_COMMAND]
    e_r = math.exp(-0.5 * h / params.rudder_time_constant)
    e_a = math.exp(-0.5 * h / params.aileron_time_constant)
    e_e = math.exp(-0.5 * h / params.elevator_time_constant)
    d_r, d_a, d_e = state[State.DELTA_R], state[State.DELTA_A], state[State.DELTA_E]
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k1[j]
    tmp[State.DELTA_R] = _lag(d_r, c_r, e_r)
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a)
    tmp[State.DELTA_E] = _lag(d_e, c_e, e_e)
    derivatives(t + 0.5 * h, tmp, reacted, params, tables, k2, outputs)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k2[j]
    derivatives(t + 0.5 * h, tmp, reacted, params, tables, k3, outputs)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + h * k3[j]
    tmp[State.DELTA_R] = _lag(d_r, c_r, e_r * e_r)
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a * e_a)
    tmp[State.DELTA_E] = _lag(d_e, c_e, e_e * e_e)
    derivatives(t + h, tmp, reacted, params, tables, k4, outputs)
    for j in range(_N_KINEMATIC):
        new_state[j] = state[j] + h * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0
    new_state[State.DELTA_R] = tmp[State.DELTA_R]
    new_state[State.DELTA_A] = tmp[State.DELTA_A]
    new_state[State.DELTA_E] = tmp[State.DELTA_E]


@njit(cache=True)
def _state_fault(state):
    """0 if ``state`` is physical, else the :data:`_FAULTS` index of what is not."""
    for j in range(N_STATE):
        if not math.isfinite(state[j]):
            return 1
    if state[State.V_K] <= 0.0:
        return 2
    if abs(state[State.CHI] - state[State.PSI]) > BETA_K_MAX:
        return 3
    if abs(state[State.R]) > YAW_RATE_MAX:
        return 4
    return 0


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
    return outputs[Output.ELEVATOR_COMMAND]


@njit(cache=True)
def _record(hist_t, hist_state, hist_outputs, n, t, state, outputs):
    """Store time, state and outputs as row ``n`` of the history; return the next row."""
    hist_t[n] = t
    hist_state[n, :] = state
    hist_outputs[n, :] = outputs
    return n + 1


@njit(cache=True)
def _integrate(V_k0, psi0, t_pd, dt, t_max, stop_deviation, to_rotation, params, tables, record, hist_t, hist_state,
               hist_outputs):
    """Integrate one run from the cut at path speed ``V_k0`` [m/s] and heading ``psi0`` [rad].

    ``t_pd`` [s] is the pilot's reaction, ``dt`` [s] the step, ``t_max`` [s] the time limit;
    ``stop_deviation`` [m] stops the run once |y_e| exceeds it before recovery is completed (0:
    never); ``to_rotation`` keeps integrating after completed recovery until V_R or ``t_max``.
    With ``record`` each step is stored in the ``hist_*`` arrays.

    Returns
    -------
    tuple
        (ended_by index into ``_ENDED_BY``, d_max [m], t at d_max [s], x_e at d_max [m],
        main-gear d_max [m], t_end [s], airspeed at the end [m/s], rows recorded,
        t of the first return to parallel [s] (-1: none), t of completed recovery [s] (-1: none),
        largest CG and main-gear deviation toward the failed engine over the run [m] while the
        path has stayed within 90 deg of the runway direction,
        fault index into ``_FAULTS`` (0: none), t of the fault [s]).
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
    # The tires make the track angle a fast mode at low speed, rate up to K(0) g / V_k; RK4 is
    # stable for rate * step < 2.8: the step is cut to keep it below TIRE_MODE_STEP.
    tire_rate = tables.tire_K[0] * params.gravity
    # Completed recovery needs the failed engine's transient thrust, and the rudder and aileron
    # after the reaction, within SETTLED of their initial amounts (eq. 25 and the lags).
    log_settled = math.log(1.0 / SETTLED)
    t_settled = max(params.spool_down_time_constant * log_settled,
                    t_pd + max(params.rudder_time_constant, params.aileron_time_constant) * log_settled)
    t = 0.0
    n_rec = 0
    d_max, t_dmax, x_dmax = 0.0, 0.0, 0.0
    # Deviations count toward the failed engine (side * y; |y| with all engines running): the
    # full-rudder pilot may swing the airplane past the centerline once it is recovered.
    d_gear = side * _main_gear_y(state, side, params) if side != 0.0 else 0.0
    toward, toward_gear = 0.0, d_gear
    t_parallel, t_recovered = -1.0, -1.0
    fault, t_fault = 0, 0.0
    forward = True
    ended = 2
    while True:
        reacted = t >= t_pd - 1e-9
        derivatives(t, state, reacted, params, tables, k1, outputs_start)
        # Completed recovery, checked where the derivative is known: parallel once, the asymmetry
        # and the inputs settled, and neither the path, the yaw rate nor the yaw acceleration
        # toward the failed engine.
        if (t_parallel >= 0.0 and t_recovered < 0.0 and t >= t_settled and side * state[State.CHI] <= 0.0
                and side * state[State.R] <= 0.0 and side * k1[State.R] <= 0.0):
            t_recovered = t
            if not to_rotation:
                ended = 0
                break
        step = dt if reacted else min(dt1, t_pd - t)
        if tire_rate * step > TIRE_MODE_STEP * state[State.V_K]:
            step = TIRE_MODE_STEP * state[State.V_K] / tire_rate
        if t + step > t_max:
            step = t_max - t
        if step <= 1e-12:
            ended = 2
            break
        if record:
            if n_rec >= hist_t.shape[0] - 1:
                fault, t_fault = 5, t
                break
            n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs_start)
        _rk4_stages(t, step, state, reacted, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new)
        fault = _state_fault(new)
        if fault != 0:
            t_fault = t + step
            break
        t_new = t + step
        chi0, chi1 = state[State.CHI], new[State.CHI]
        recovering = t_recovered < 0.0
        # The path turns parallel to the centerline (side * chi from > 0 to <= 0): the deviation
        # toward the failed engine peaks inside the step. Locate it there.
        if side != 0.0 and side * chi0 > 0.0 and side * chi1 <= 0.0:
            theta = chi0 / (chi0 - chi1)
            # Cubic Hermite on y_e with dy_e/dt = V_k sin chi at both ends; linear on the rest.
            dy0 = state[State.V_K] * math.sin(chi0) * step
            dy1 = new[State.V_K] * math.sin(chi1) * step
            th2, th3 = theta * theta, theta * theta * theta
            y_ev = ((2 * th3 - 3 * th2 + 1) * state[State.Y_E] + (th3 - 2 * th2 + theta) * dy0
                    + (-2 * th3 + 3 * th2) * new[State.Y_E] + (th3 - th2) * dy1)
            t_ev = t + theta * step
            for j in range(N_STATE):
                tmp[j] = state[j] + theta * (new[j] - state[j])
            tmp[State.Y_E] = y_ev
            if t_parallel < 0.0:
                t_parallel = t_ev
            if recovering and side * y_ev > d_max:
                d_max, t_dmax, x_dmax = side * y_ev, t_ev, tmp[State.X_E]
            g = _main_gear_y(tmp, side, params)
            if forward:
                toward = max(toward, side * y_ev)
                toward_gear = max(toward_gear, side * g)
            if recovering:
                d_gear = max(d_gear, side * g)
        # Liftoff when the airspeed reaches V_R.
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
        dev = side * state[State.Y_E] if side != 0.0 else abs(state[State.Y_E])
        if recovering:
            if dev > d_max:
                d_max, t_dmax, x_dmax = dev, t, state[State.X_E]
        if side != 0.0:
            g = _main_gear_y(state, side, params)
            if recovering:
                d_gear = max(d_gear, side * g)
            if forward:
                toward = max(toward, side * state[State.Y_E])
                toward_gear = max(toward_gear, side * g)
        # Once the path has turned 90 deg off the runway direction (full rudder held long after the
        # recovery: a ground loop), the run no longer describes a takeoff: stop counting toward.
        forward = forward and abs(state[State.CHI]) < 0.5 * math.pi
        if ended != 2:
            if ended == 1 and t_parallel >= 0.0 and t_recovered < 0.0:
                t_recovered = t  # liftoff after the path was parallel: the ground run, and its recovery, end here
            break
        if t >= t_max - 1e-12:
            ended = 2
            break
        if recovering and stop_deviation > 0.0 and dev > stop_deviation:
            ended = 3
            break
    if fault == 0 and ended != 0:
        derivatives(t, state, t >= t_pd - 1e-9, params, tables, k1, outputs)
        outputs_start[:] = outputs
    if record and fault == 0:
        n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs_start)
    return (ended, d_max, t_dmax, x_dmax, d_gear, t, outputs_start[Output.V_A], n_rec, t_parallel, t_recovered,
            toward, toward_gear, fault, t_fault)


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
        Stop as soon as |y| exceeds this before recovery is completed [m] (0: never); d_max is
        then a lower bound.
    keep_history : bool
        Record and return the time history.
    end : {"parallel", "rotation"}
        ``"parallel"``: stop where recovery to a direction parallel to the centerline is completed
        (module docstring); ``"rotation"``: keep integrating with the same pilot inputs until V_R
        or ``t_max``, to check what the airplane does after a reported V_MCG. The outcome and
        d_max are the same in both.

    Raises
    ------
    FloatingPointError
        When a state becomes non-finite or unphysical (``_FAULTS``), naming the cause.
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
        params, psi0 = _crosswind_trim(params, model.tables, V_k0)
    # rows: the steps, those before t_pd, and steps cut at a low path speed (below ~2 m/s at dt 0.04 s)
    n_max = int(math.ceil(t_max / dt)) + int(math.ceil(model.t_pd / dt)) + 1000 if keep_history else 0
    hist_t = np.zeros(n_max)
    hist_state = np.zeros((n_max, N_STATE))
    hist_outputs = np.zeros((n_max, n_outputs(len(model.engine_names))))
    (ended, d_max, t_dmax, x_dmax, d_gear, t_end, Va_end, n, t_par, t_rec, toward, toward_gear, fault,
     t_fault) = _integrate(V_k0, psi0, model.t_pd, dt, t_max, stop_deviation, end == "rotation", params,
                           model.tables, keep_history, hist_t, hist_state, hist_outputs)
    if fault:
        raise FloatingPointError(
            f"the ground-run integration left the physical range at t = {t_fault:.3f} s after an engine failure at "
            f"{V_ef:.2f} m/s CAS (step {dt:g} s): {_FAULTS[fault]}")
    ended_by = _ENDED_BY[ended]
    d = d_gear if deviation_at == "main_gear" else d_max
    if t_rec >= 0.0:
        outcome = "recovered" if d <= deviation_limit else "exceeded"
    elif ended_by == "deviation_stop" or (t_par >= 0.0 and d > deviation_limit):
        outcome = "exceeded"  # beyond the limit before recovery was completed
    else:
        outcome = "not_parallel"
    summary = RunSummary(
        V_ef=float(V_ef), outcome=outcome, d_max=float(d_max), t_d_max=float(t_dmax), x_d_max=float(x_dmax),
        d_max_main_gear=float(d_gear), t_end=float(t_end), V_end=float(tas_to_cas(Va_end, atm)), ended_by=ended_by,
        t_parallel=float(t_par) if t_par >= 0.0 else None, t_recovered=float(t_rec) if t_rec >= 0.0 else None,
        toward_failed_max=float(toward), toward_failed_max_main_gear=float(toward_gear),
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
        is :func:`flighttest.critical_engine.engine_for_single_case`, the right outboard engine);
        ``None`` keeps all engines running.
    keep_history : bool
        Return the time history with the summary.
    dt : float, optional
        Integration step [s]; default ``conditions.integration_step``.
    end : {"parallel", "rotation"}
        Where the run stops: at completed recovery to a direction parallel to the centerline
        (what the V_MCG search uses), or at V_R with the same pilot inputs (to check a reported
        V_MCG: the airplane's path after the recovery). Outcome and d_max are the same.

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
