"""One integration step of the ground run: classical RK4 for the kinematic states (x_e ... r), the exact
solution of their first-order lags for the control surfaces (used by :mod:`flighttest.ground.integrate`).

The lags are compiled once and called from their ten sites, not numba-inlined (which typed them again
at each: 0.8 s of a cold start; the time per step is the same, measured).
"""

from __future__ import annotations

import math

from numba import njit

from .model import Output, State, derivatives
from .pilot import BEFORE_REACTION, FULL_RUDDER, RAMP, RECOVERY, TRACK_CENTERLINE, full_rudder, rudder_target

__all__ = ["rk4_step"]

_N_KINEMATIC = int(State.DELTA_R)  # x_e ... r: the RK4 states; the surfaces follow their exact lags


@njit(cache=True, error_model="numpy")
def _lag(delta0, command, decay):
    """Exact first-order lag: the deflection after a time whose decay factor exp(-t / T) is ``decay``."""
    return command + (delta0 - command) * decay


@njit(cache=True, error_model="numpy")
def _lag_ramp(delta0, command, rate, travel, tau, T):
    """Exact first-order lag (time constant ``T``) driven by a ramp command, after ``tau`` [s].

    The command starts at ``command`` and moves at ``rate`` [rad/s] until it has moved ``travel``
    (same sign as the rate), then stays. For a command c0 + s u the lag gives
    delta(u) = c0 + s (u - T) + (delta0 - c0 + s T) exp(-u / T); past the end of the ramp, the
    constant-command lag from there.
    """
    if rate == 0.0:
        return _lag(delta0, command, math.exp(-tau / T))
    u_end = travel / rate
    u = min(tau, u_end)
    delta = command + rate * (u - T) + (delta0 - command + rate * T) * math.exp(-u / T)
    if tau > u_end:
        delta = _lag(delta, command + travel, math.exp(-(tau - u_end) / T))
    return delta


@njit(cache=True, inline="always")
def rk4_step(t, h, state, phase, params, tables, k1, k2, k3, k4, tmp, outputs_start, outputs, new_state):
    """One step of ``h`` [s] from ``state`` at ``t`` into ``new_state``, ``k1`` and ``outputs_start`` given.

    The kinematic states (x_e ... r) take a classical RK4 step. The surfaces are not RK4 states:
    each follows the exact solution of its lag 1 / (T s + 1) with the pilot's command held at its
    value at the start of the step, delta(t + tau) = c + (delta(t) - c) exp(-tau / T), at the
    stages (tau = h/2, h) and at the end. That is stable for every T > 0 and tends to the step
    input as T -> 0 (an RK4 stage on the lag diverges for T below about h / 2.8). The closed-loop
    recovery rudder is a ramp through its commands at the start and the half step. ``k1`` and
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
    # A ramp command moves within the step: its lag is solved exactly for the ramp (to its end at
    # full rudder, taken at the step's dynamic pressure); a step command is constant over the step.
    ramp = (params.rudder_input == RAMP and phase != BEFORE_REACTION
            and (phase == FULL_RUDDER or params.recovery_law != TRACK_CENTERLINE))
    if ramp:
        travel = rudder_target(phase, outputs_start[Output.Q], params, tables) - c_r
        rate = math.copysign(params.rudder_rate, travel) if travel != 0.0 else 0.0
        r_half = _lag_ramp(d_r, c_r, rate, travel, 0.5 * h, params.rudder_time_constant)
        r_end = _lag_ramp(d_r, c_r, rate, travel, h, params.rudder_time_constant)
    else:
        r_half = _lag(d_r, c_r, e_r)
        r_end = _lag(d_r, c_r, e_r * e_r)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k1[j]
    tmp[State.DELTA_R] = r_half
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a)
    tmp[State.DELTA_E] = _lag(d_e, c_e, e_e)
    derivatives(t + 0.5 * h, tmp, phase, params, tables, k2, outputs)
    if phase == RECOVERY and params.recovery_law == TRACK_CENTERLINE:
        # The closed-loop command moves within the step: a ramp through its values at the start and
        # at the half step, within full rudder, and the exact lag of that ramp (a command held over
        # the step would make an O(dt) error).
        rate = (outputs[Output.RUDDER_COMMAND] - c_r) / (0.5 * h)
        full = full_rudder(outputs[Output.Q], params, tables)
        travel = min(max(c_r + rate * h, -full), full) - c_r
        rate = rate if travel * rate > 0.0 else 0.0
        tmp[State.DELTA_R] = _lag_ramp(d_r, c_r, rate, travel, 0.5 * h, params.rudder_time_constant)
        r_end = _lag_ramp(d_r, c_r, rate, travel, h, params.rudder_time_constant)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k2[j]
    derivatives(t + 0.5 * h, tmp, phase, params, tables, k3, outputs)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + h * k3[j]
    tmp[State.DELTA_R] = r_end
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a * e_a)
    tmp[State.DELTA_E] = _lag(d_e, c_e, e_e * e_e)
    derivatives(t + h, tmp, phase, params, tables, k4, outputs)
    for j in range(_N_KINEMATIC):
        new_state[j] = state[j] + h * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0
    new_state[State.DELTA_R] = tmp[State.DELTA_R]
    new_state[State.DELTA_A] = tmp[State.DELTA_A]
    new_state[State.DELTA_E] = tmp[State.DELTA_E]
