"""The compiled integration of one engine-failure run (used by :mod:`flighttest.ground.simulate`).

Fixed-step classical Runge-Kutta (RK4) for the kinematic states (x_e, y_e, V_k, chi, psi, r),
compiled with numba. The rudder, aileron and elevator are not RK4 states: over each step they follow
the exact solution of their first-order lags with the pilot's command held at its value at the
start of the step, delta = c + (delta_0 - c) exp(-tau / T). That is stable for every time constant
T > 0 and tends to the step input as T -> 0 (an RK4 stage on a lag diverges for T below about
dt / 2.8, 7 ms at the default step); a ramp rudder command is solved exactly for the ramp
(:mod:`flighttest.ground.step`). The engine spool-down (eq. 25) is the closed form in t, exact for any T_p
(or the table, interpolated). At a very low path speed the tires make the track angle a fast mode (rate up to
K(0) g / V_k); the step is cut there to keep RK4 stable (:data:`TIRE_MODE_STEP`; below about
2 m/s at the default step). The step grid is broken at the pilot's reaction t_pd so that no step straddles the
rudder and aileron command step (an RK step across it makes an O(dt) error). The returns of the path
to parallel (and the peak of the deviation there, by cubic Hermite interpolation of y_e), the
pilot's t1, completed recovery and liftoff are located inside their step.

A departure (a main wheel off the runway, the path sideslip beyond the tire data, a yaw rate beyond
2 rad/s, the airplane stopped) ends the run as an outcome with its reason (:data:`DEPARTURES`); a
non-finite state or an outgrown buffer is a numerical fault (:data:`FAULTS`) that the caller raises.
The compiled functions use NumPy's error model: a division by zero gives an infinity or a NaN (a
non-finite state is that fault) instead of raising, which keeps a zero check and an exception path out
of every division (about 8 % of a step; the results are the same to the bit). The small helpers are
compiled once and called, not numba-inlined (``inline="always"`` typed them again at each of their call
sites: 1.5 s of a cold start's 14.7 s of CPU; the time per step is the same, measured).
The step ``dt`` is a parameter (default ``simulate.DT`` = 0.04 s: V_MCG within 0.005 m/s, d_max
within 5 mm of a 5 ms step on both example airplanes); the step-size convergence is tested in
``tests/unit/test_ground_numerics.py``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .forces import airflow
from .model import N_STATE, Output, State, derivatives
from .pilot import BEFORE_REACTION, FULL_RUDDER, RAMP, RECOVERY, TRACK_CENTERLINE, full_rudder, tire_time
from .step import rk4_step
from .trim import steady_elevator

__all__ = ["integrate", "ENDED_BY", "FAULTS", "DEPARTURES", "SETTLED", "ANTICIPATION", "YAW_RATE_MAX", "TIRE_MODE_STEP"]

ENDED_BY = ("parallel", "liftoff", "time_limit", "deviation_stop", "departed")
#: Numerical faults of :func:`integrate` (index 0: none): the caller raises them.
FAULTS = ("", "a state is not finite (NaN or infinite)",
          "the time history outgrew its buffer (steps cut at a very low path speed)")
#: Departures (index 0: none): physical outcomes that end the run.
DEPARTURES = ("", "a main wheel left the runway (beyond half the runway width from the centerline)",
              "the path sideslip |beta_k| went beyond the tire data (the last slip angle of the tire table)",
              "the yaw rate |r| exceeded 2 rad/s (115 deg/s): a ground loop",
              "the airplane stopped (path speed zero)")
#: Completed recovery: the failed engine's transient thrust and the rudder and aileron travel left
#: are within this fraction of their initial amounts (a time of ln(1 / SETTLED) = 3.0 time constants).
SETTLED = 0.05
#: ``track_centerline``: the pilot starts easing the rudder (t1) when the path will be parallel within
#: this fraction of the tire time T_t (:func:`~flighttest.ground.pilot.tire_time`) [-]. Tried on the
#: example airplanes and both JSBSim transports: 0 (the path parallel) leaves the yaw momentum of a fast
#: cut to swing the airplane across the runway; 1 eases too early on the slow tires of the 737 (no
#: V_MCG at t_pd 1 s); 0.5 keeps the runs continued to V_R within 2 m of the centerline on the live side.
ANTICIPATION = 0.5
#: Yaw rate beyond which the run is a departure [rad/s] (a ground loop).
YAW_RATE_MAX = 2.0
#: Largest (tire mode rate x step) [-]; RK4 is stable below 2.8.
TIRE_MODE_STEP = 1.4


@njit(cache=True, error_model="numpy")
def _spool_settled(params, tables, log_settled):
    """Time [s] after the cut from which the failed engine's remaining transient is below SETTLED.

    T_p ln(1 / SETTLED) for the time constant; for the table, where its linear interpolation
    falls to SETTLED.
    """
    n, data, at = tables.n_spool, tables.data, tables.spool
    if n == 0:
        return params.spool_down_time_constant * log_settled
    for j in range(n - 1):
        if data[at + n + j + 1] <= SETTLED:
            f0, f1 = data[at + n + j], data[at + n + j + 1]
            w = (f0 - SETTLED) / (f0 - f1) if f0 > SETTLED else 0.0
            return data[at + j] + w * (data[at + j + 1] - data[at + j])
    return data[at + n - 1]


@njit(cache=True, error_model="numpy")
def _ramp_time(params):
    """Longest time [s] the ramp command takes from its pre-failure value to full rudder (0 for a step)."""
    if params.rudder_input != RAMP:
        return 0.0
    return (params.rudder_limit + abs(params.rudder_trim)) / params.rudder_rate


@njit(cache=True, error_model="numpy")
def _fault(state):
    """1 if a state of ``state`` is not finite, else 0 (:data:`FAULTS`)."""
    for j in range(N_STATE):
        if not math.isfinite(state[j]):
            return 1
    return 0


@njit(cache=True, error_model="numpy")
def _departure(state, params, tables):
    """0 if ``state`` is on the runway and within the data, else the :data:`DEPARTURES` index."""
    if params.runway_half_width > 0.0:
        for wheel in (-1.0, 1.0):
            if abs(_main_gear_y(state, wheel, params)) > params.runway_half_width:
                return 1
    if abs(state[State.CHI] - state[State.PSI]) > tables.data[tables.tire + tables.n_tire - 1]:
        return 2
    if abs(state[State.R]) > YAW_RATE_MAX:
        return 3
    if state[State.V_K] <= 0.0:
        return 4
    return 0


@njit(cache=True, error_model="numpy")
def _margin(state, d_state, outputs, params, tables):
    """Whether the rudder that would stop the yaw acceleration is within full rudder: control to spare.

    That rudder is delta_r - I_z dr/dt / (q S b C_n_dr) (eq. 20, the yawing moment linear in the
    rudder), from the ``state``, its derivative ``d_state`` and the ``outputs`` at one instant, whatever the
    pilot's law commands there. Not a margin of 5 %: at the return to parallel the nose swings toward the
    live engine and the tires push it back, which takes nearly full rudder to stop (0.42 of 0.44 rad on
    the HUANG example at t_pd 2 s) on an airplane well in control.
    """
    full = full_rudder(outputs[Output.Q], params, tables)
    power = outputs[Output.Q] * params.wing_area * params.span * params.C_n_dr
    if power == 0.0:
        return False
    hold = state[State.DELTA_R] - params.yaw_inertia * d_state[State.R] / power
    return abs(hold) <= full


@njit(cache=True, error_model="numpy")
def _main_gear_y(state, side, params):
    """Lateral position [m] of the outermost main wheel on the ``side`` (+1 right) of the failed engine."""
    return (state[State.Y_E] - params.main_gear_arm * math.sin(state[State.PSI])
            + side * params.main_gear_half_track * math.cos(state[State.PSI]))


@njit(cache=True, error_model="numpy")
def _hermite_y(state, new, theta, step):
    """y_e [m] at the fraction ``theta`` of a step of ``step`` [s]: cubic Hermite, dy_e/dt = V_k sin chi at both ends."""
    dy0 = state[State.V_K] * math.sin(state[State.CHI]) * step
    dy1 = new[State.V_K] * math.sin(new[State.CHI]) * step
    th2, th3 = theta * theta, theta * theta * theta
    return ((2 * th3 - 3 * th2 + 1) * state[State.Y_E] + (th3 - 2 * th2 + theta) * dy0
            + (-2 * th3 + 3 * th2) * new[State.Y_E] + (th3 - th2) * dy1)


@njit(cache=True, error_model="numpy")
def _record(hist_t, hist_state, hist_outputs, n, t, state, outputs):
    """Store time, state and outputs as row ``n`` of the history; return the next row (element loops: a
    slice assignment compiled numba's general broadcasting, a few seconds of a cold start)."""
    hist_t[n] = t
    for j in range(state.shape[0]):
        hist_state[n, j] = state[j]
    for j in range(outputs.shape[0]):
        hist_outputs[n, j] = outputs[j]
    return n + 1


@njit(cache=True, error_model="numpy")
def integrate(V_k0, psi0, t_pd, dt, t_max, stop_deviation, to_rotation, params, tables, record, hist_t, hist_state,
              hist_outputs):
    """Integrate one run from the cut at path speed ``V_k0`` [m/s] and heading ``psi0`` [rad].

    ``t_pd`` [s] is the pilot's reaction, ``dt`` [s] the step, ``t_max`` [s] the time limit;
    ``stop_deviation`` [m] stops the run once the deviation on either side exceeds it before recovery
    is completed (0: never); ``to_rotation`` keeps integrating after completed recovery until V_R, a
    departure or ``t_max``. With ``record`` each step is stored in the ``hist_*`` arrays.

    t1 (the pilot's phase 2, :mod:`flighttest.ground.pilot`) is the first step start at or after the
    settling time at which neither the path nor the yaw rate points toward the failed engine. Recovery
    is completed at t1 with ``hold_full_rudder``; with ``track_centerline`` at the first return of the
    path to parallel at or after t1 and the settling time with control to spare (:func:`_margin`). A
    liftoff after the path was parallel, or with a path that never pointed toward the failed engine,
    completes it too (:mod:`flighttest.ground.simulate`).

    Returns
    -------
    tuple
        (ended_by index into ``ENDED_BY``, d_max [m], t at d_max [s], x_e at d_max [m], main-gear
        d_max [m], t_end [s], airspeed at the end [m/s], rows recorded, t of the first return to
        parallel [s] (-1: none), t of completed recovery [s] (-1: none), largest CG and main-gear
        deviation toward the failed engine over the run [m], fault index into ``FAULTS`` (0: none), t of
        the fault [s], largest CG and main-gear deviation toward the live engine up to completed recovery
        [m], the same over the run [m], t1 [s] (-1: none), departure index into ``DEPARTURES`` (0: none),
        t of the departure [s], largest pedal force of the rudder command up to completed recovery [N]).
        d_max and its main-gear twin count toward the failed engine up to completed recovery (|y| with all
        engines running).
    """
    n_out = Output.THRUST + tables.n_engines
    state = np.zeros(N_STATE)
    state[State.V_K] = V_k0
    state[State.PSI] = psi0
    state[State.DELTA_R] = params.rudder_trim
    new = np.zeros(N_STATE)
    k1, k2, k3, k4, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    outputs, outputs_start = np.zeros(n_out), np.zeros(n_out)
    state[State.DELTA_E] = steady_elevator(state, params, tables, k1, outputs)
    fi = params.failed_engine
    side = 0.0 if fi < 0 else math.copysign(1.0, tables.data[tables.engine_lateral + fi])
    track = params.recovery_law == TRACK_CENTERLINE
    # Steps before the reaction, shortened to end exactly at t_pd (none when t_pd = 0).
    n1 = int(math.ceil(t_pd / dt - 1e-9)) if t_pd > 0.0 else 0
    dt1 = t_pd / n1 if n1 > 0 else dt
    # The tires make the track angle a fast mode at low speed, rate up to K(0) g / V_k; RK4 is
    # stable for rate * step < 2.8: the step is cut to keep it below TIRE_MODE_STEP.
    tire_rate = tables.data[tables.tire + tables.n_tire] * params.gravity
    # t1 needs the failed engine's transient thrust, and the rudder and aileron after the reaction,
    # within SETTLED of their initial amounts (eq. 25 and the lags).
    log_settled = math.log(1.0 / SETTLED)
    t_surfaces = t_pd + _ramp_time(params) + max(params.rudder_time_constant, params.aileron_time_constant) * log_settled
    t_settled = max(_spool_settled(params, tables, log_settled), t_surfaces)
    # t1 once the full rudder is in (track_centerline: the pilot eases it as soon as the swing is
    # stopped, the engine's rest is his to fly) or, holding it, once everything has settled
    t_one = t_surfaces if track else t_settled
    lead = ANTICIPATION if track else 0.0
    t = 0.0
    n_rec = 0
    # Up to completed recovery: toward the failed engine (d_*, |y| with all engines running) and toward
    # the live one (l_*), CG and outermost main wheel on that side; over the run: toward_*, away_*.
    d_max, t_dmax, x_dmax = 0.0, 0.0, 0.0
    d_gear = side * _main_gear_y(state, side, params) if side != 0.0 else 0.0
    l_max, l_gear = 0.0, -side * _main_gear_y(state, -side, params) if side != 0.0 else 0.0
    toward, toward_gear, away, away_gear = 0.0, d_gear, 0.0, l_gear
    t_parallel, t_takeover, t_recovered = -1.0, -1.0, -1.0
    fault, t_fault, departure, t_departure = 0, 0.0, 0, 0.0
    pedal = 0.0
    crossed = False  # the path came back parallel from the failed side in the last step
    ever_toward = False
    ended = 2
    phase = BEFORE_REACTION
    prev = np.zeros(N_STATE)
    t_prev, h_prev, forced, realign = -1.0, 1.0, 0.0, 0.0
    while True:
        phase = BEFORE_REACTION if t < t_pd - 1e-9 else (RECOVERY if t_takeover >= 0.0 else FULL_RUDDER)
        derivatives(t, state, phase, params, tables, k1, outputs_start)
        # HUANG's t1, checked where the derivative is known: the surfaces (and for hold_full_rudder the
        # engine) settled, and neither the path (as the pilot sees it coming) nor the nose swinging
        # toward the failed engine: h = max(side (chi + lead dchi/dt), side r) <= 0. Located inside
        # the step: a step across it is taken again, to the event.
        h_now = 1.0
        if phase == FULL_RUDDER and side != 0.0 and t >= t_one:
            wheels = outputs_start[Output.N_MAIN_LEFT] + outputs_start[Output.N_MAIN_RIGHT] + outputs_start[Output.N_NOSE]
            T_t = lead * tire_time(state[State.V_K], wheels, params, tables)
            h_now = max(side * (state[State.CHI] + T_t * k1[State.CHI]), side * state[State.R])
            if h_now <= 0.0 and forced == 0.0 and t_prev >= 0.0:
                theta = h_prev / (h_prev - h_now) if h_prev > 0.0 else 0.0
                t_event = max(t_one, t_prev + theta * (t - t_prev))
                if t_event < t - 1e-9:  # back to the start of the step, a step to the event, one to its end
                    for j in range(N_STATE):
                        state[j] = prev[j]
                    forced, realign, t = t_event - t_prev, t, t_prev
                    n_rec = n_rec - 1 if record else n_rec
                    continue
        if forced < 0.0 or (h_now <= 0.0 and phase == FULL_RUDDER and t >= t_one and side != 0.0):
            t_takeover, phase = t, RECOVERY
            derivatives(t, state, phase, params, tables, k1, outputs_start)
            if not track or (crossed and t >= t_settled and _margin(state, k1, outputs_start, params, tables)):
                t_recovered = t
                if not to_rotation:
                    ended = 0
                    break
        recovering = t_recovered < 0.0
        if recovering:
            pedal = max(pedal, params.pedal_force_gradient * abs(outputs_start[Output.RUDDER_COMMAND])
                        * outputs_start[Output.Q])
        step = dt if phase != BEFORE_REACTION else min(dt1, t_pd - t)
        on_grid = True
        if forced > 0.0:  # the step to t1 (next step start: t1, whatever h is there)
            step, forced = forced, -1.0
        elif forced < 0.0:  # from t1 to the end of the step it cut: the steps stay on the runs' common grid
            step, forced, on_grid = realign - t, 0.0, False
        for j in range(N_STATE):
            prev[j] = state[j]
        t_prev, h_prev = t, h_now
        if tire_rate * step > TIRE_MODE_STEP * state[State.V_K]:
            step = TIRE_MODE_STEP * state[State.V_K] / tire_rate
        if t + step > t_max:
            step = t_max - t
        if step <= 1e-12:
            ended = 2
            break
        if record and on_grid:  # (not t1 inside a step: the runs of a search share their rows' times)
            if n_rec >= hist_t.shape[0] - 1:
                fault, t_fault = 2, t
                break
            n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs_start)
        rk4_step(t, step, state, phase, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new)
        fault = _fault(new)
        if fault != 0:
            t_fault = t + step
            break
        departure = _departure(new, params, tables)
        if departure != 0:  # the run ends at the last state on the runway and within the data
            t_departure, ended = t + step, 4
            break
        t_new = t + step
        chi0, chi1 = state[State.CHI], new[State.CHI]
        crossed = False
        if side != 0.0:
            ever_toward = ever_toward or side * chi1 > 0.0
            back = side * chi0 > 0.0 and side * chi1 <= 0.0  # parallel again from the failed side
            over = side * chi0 < 0.0 and side * chi1 >= 0.0  # parallel again from the live side
            if back or over:
                # The deviation on the side the path comes from peaks inside the step: locate it.
                theta = chi0 / (chi0 - chi1)
                t_ev = t + theta * step
                for j in range(N_STATE):
                    tmp[j] = state[j] + theta * (new[j] - state[j])
                tmp[State.Y_E] = _hermite_y(state, new, theta, step)
                y_ev = side * tmp[State.Y_E]
                g_f, g_l = side * _main_gear_y(tmp, side, params), -side * _main_gear_y(tmp, -side, params)
                toward, toward_gear = max(toward, y_ev), max(toward_gear, g_f)
                away, away_gear = max(away, -y_ev), max(away_gear, g_l)
                if back:
                    crossed = True
                    if t_parallel < 0.0:
                        t_parallel = t_ev
                if recovering:
                    if y_ev > d_max:
                        d_max, t_dmax, x_dmax = y_ev, t_ev, tmp[State.X_E]
                    d_gear, l_max, l_gear = max(d_gear, g_f), max(l_max, -y_ev), max(l_gear, g_l)
                    # parallel again after t1 and the settling, with rudder to spare
                    if track and t_takeover >= 0.0 and t_ev >= t_settled and _margin(state, k1, outputs_start, params, tables):
                        t_recovered = t_ev
                        if not to_rotation:
                            for j in range(N_STATE):
                                new[j] = tmp[j]
                            t_new, ended = t_ev, 0
        # Liftoff when the airspeed reaches V_R.
        if ended == 2:
            Va0 = outputs_start[Output.V_A]  # airflow() at the step's start, where the derivative took it
            Va1 = airflow(new[State.V_K], new[State.CHI], new[State.PSI], params)[0]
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
        counting = t_recovered < 0.0 or t_recovered >= t - 1e-12  # this state is up to completed recovery
        dev, dev_live = abs(state[State.Y_E]), 0.0
        if side != 0.0:
            dev, dev_live = side * state[State.Y_E], -side * state[State.Y_E]
            g_f, g_l = side * _main_gear_y(state, side, params), -side * _main_gear_y(state, -side, params)
            toward, toward_gear = max(toward, dev), max(toward_gear, g_f)
            away, away_gear = max(away, dev_live), max(away_gear, g_l)
            if counting:
                d_gear, l_max, l_gear = max(d_gear, g_f), max(l_max, dev_live), max(l_gear, g_l)
        if counting and dev > d_max:
            d_max, t_dmax, x_dmax = dev, t, state[State.X_E]
        if ended == 1 and t_recovered < 0.0 and (t_parallel >= 0.0 or (side != 0.0 and not ever_toward)):
            t_recovered = t  # the ground run, and its recovery, end at liftoff
        if ended != 2:
            break
        if t >= t_max - 1e-12:
            break
        if t_recovered < 0.0 and stop_deviation > 0.0 and max(dev, dev_live) > stop_deviation:
            ended = 3
            break
    if fault == 0 and departure == 0:
        phase = BEFORE_REACTION if t < t_pd - 1e-9 else (RECOVERY if t_takeover >= 0.0 else FULL_RUDDER)
        derivatives(t, state, phase, params, tables, k1, outputs_start)
        if record:
            n_rec = _record(hist_t, hist_state, hist_outputs, n_rec, t, state, outputs_start)
    return (ended, d_max, t_dmax, x_dmax, d_gear, t, outputs_start[Output.V_A], n_rec, t_parallel, t_recovered,
            toward, toward_gear, fault, t_fault, l_max, l_gear, away, away_gear, t_takeover, departure, t_departure,
            pedal)
