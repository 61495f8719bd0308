"""The compiled integration of one engine failure in the air (used by :mod:`flighttest.air.dynamic.simulate`).

Fixed-step classical Runge-Kutta (RK4) for beta, p, r, phi, psi and the pilot's integral; the rudder
and aileron follow the exact solution of their first-order lags with the pilot's command held over the
step (a pilot sampled at the step; stable for any time constant, as in :mod:`flighttest.ground.integrate`).
The step grid is broken at the pilot's reaction t_pd, so that no step straddles it.

The run ends at ``t_end`` or at the first departure, checked at every step:

- ``sideslip``: |beta| beyond the data's limit (``sideslip_limit``, else
  :data:`~flighttest.air.dynamic.parameters.SIDESLIP_DEPARTURE`);
- ``attitude``: |phi| beyond the dangerous-attitude bound (25.149(d); 45 deg), or a rate beyond
  :data:`RATE_MAX`;
- ``heading``: |psi| beyond the heading limit (25.149(d); 20 deg).

Straight flight (25.149(b)) is held from the last instant at which any of these failed on: the
rudder and aileron commands within their limits (the pilot has control left), |r| <= :data:`YAW_RATE_STEADY`,
|p| <= :data:`ROLL_RATE_STEADY`, |phi - phi_target| <= :data:`BANK_STEADY`; a run holds it when that
instant is at least :data:`STEADY_WINDOW` before its end. (A slow mode may still drift then, with the
rudder creeping toward its limit: :mod:`flighttest.air.dynamic.simulate` also asks that the steady
balance at the pilot's bank exists within the control limits.)
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .model import N_STATE, Output, State, derivatives

__all__ = ["integrate", "ENDED_BY", "FAULTS", "RATE_MAX", "YAW_RATE_STEADY", "ROLL_RATE_STEADY", "BANK_STEADY",
           "STEADY_WINDOW"]

ENDED_BY = ("time", "sideslip", "attitude", "heading")
FAULTS = ("", "a state is not finite (NaN or infinite)", "the time history outgrew its buffer")
RATE_MAX = 1.0  #: roll or yaw rate beyond which the airplane has departed [rad/s] (57 deg/s)
YAW_RATE_STEADY = math.radians(0.1)  #: steady straight flight: |r| at most [rad/s] (6 deg a minute)
ROLL_RATE_STEADY = math.radians(0.5)  #: steady: |p| at most [rad/s]
BANK_STEADY = math.radians(0.5)  #: steady: bank within this of the pilot's target [rad]
STEADY_WINDOW = 3.0  #: straight flight held for at least this long at the end of the run [s]
_N_KINEMATIC = int(State.DELTA_R)


@njit(cache=True, inline="always")
def _lag(delta0, command, decay):
    return command + (delta0 - command) * decay


@njit(cache=True, inline="always")
def _rk4(t, h, state, reacted, params, tables, k1, k2, k3, k4, tmp, out0, out, new):
    """One RK4 step of ``h`` from (t, state) with ``k1``/``out0`` its derivative and outputs; surfaces by exact lags."""
    c_r, c_a = out0[Output.RUDDER_COMMAND], out0[Output.AILERON_COMMAND]
    e_r = math.exp(-0.5 * h / params.rudder_time_constant)
    e_a = math.exp(-0.5 * h / params.aileron_time_constant)
    d_r, d_a = state[State.DELTA_R], state[State.DELTA_A]
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k1[j]
    tmp[State.DELTA_R] = _lag(d_r, c_r, e_r)
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a)
    derivatives(t + 0.5 * h, tmp, reacted, params, tables, k2, out)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + 0.5 * h * k2[j]
    derivatives(t + 0.5 * h, tmp, reacted, params, tables, k3, out)
    for j in range(_N_KINEMATIC):
        tmp[j] = state[j] + h * k3[j]
    tmp[State.DELTA_R] = _lag(d_r, c_r, e_r * e_r)
    tmp[State.DELTA_A] = _lag(d_a, c_a, e_a * e_a)
    derivatives(t + h, tmp, reacted, params, tables, k4, out)
    for j in range(_N_KINEMATIC):
        new[j] = state[j] + h * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0
    new[State.DELTA_R] = tmp[State.DELTA_R]
    new[State.DELTA_A] = tmp[State.DELTA_A]


@njit(cache=True)
def integrate(beta0, phi0, t_pd, dt, t_end, params, tables, record, hist_t, hist_state, hist_outputs):
    """Integrate one run from the cut, trimmed at sideslip ``beta0`` and bank ``phi0`` [rad] (the surfaces at
    the parameters' trim).

    Returns
    -------
    tuple
        (ended_by index into ``ENDED_BY``, largest |psi| [rad], its time [s], largest |phi| [rad],
        largest |beta| [rad], largest |delta_r| q [rad Pa], time the run ended [s], the last time
        straight flight was not held [s], rows recorded, fault index into ``FAULTS``, time of the fault [s]).
    """
    n_out = Output.THRUST + tables.n_engines
    state = np.zeros(N_STATE)
    state[State.BETA] = beta0
    state[State.PHI] = phi0
    state[State.DELTA_R] = params.rudder_trim
    state[State.DELTA_A] = params.aileron_trim
    new = np.zeros(N_STATE)
    k1, k2, k3, k4, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    out0, out = np.zeros(n_out), np.zeros(n_out)
    n1 = int(math.ceil(t_pd / dt - 1e-9)) if t_pd > 0.0 else 0
    dt1 = t_pd / n1 if n1 > 0 else dt
    t = 0.0
    n_rec = 0
    psi_max, t_psi_max, phi_max, beta_max, rudder_q_max = 0.0, 0.0, 0.0, abs(beta0), 0.0
    t_unsteady = 0.0
    ended, fault, t_fault = 0, 0, 0.0
    started = stopped = False
    if t_pd <= 0.0:
        started = True
    while True:
        reacted = t >= t_pd - 1e-9
        derivatives(t, state, reacted, params, tables, k1, out0)
        steady = (reacted and out0[Output.RUDDER_SATURATED] == 0.0 and out0[Output.AILERON_SATURATED] == 0.0
                  and abs(state[State.R]) <= YAW_RATE_STEADY and abs(state[State.P]) <= ROLL_RATE_STEADY
                  and abs(state[State.PHI] - params.bank_target) <= BANK_STEADY)
        if not steady:
            t_unsteady = t
        rudder_q_max = max(rudder_q_max, abs(state[State.DELTA_R]) * out0[Output.Q])
        if record:
            if n_rec >= hist_t.shape[0]:
                fault, t_fault = 2, t
                break
            hist_t[n_rec] = t
            hist_state[n_rec, :] = state
            hist_outputs[n_rec, :] = out0
            n_rec += 1
        if ended != 0 or t >= t_end - 1e-9:
            break
        step = dt if reacted else min(dt1, t_pd - t)
        step = min(step, t_end - t)
        _rk4(t, step, state, reacted, params, tables, k1, k2, k3, k4, tmp, out0, out, new)
        for j in range(N_STATE):
            if not math.isfinite(new[j]):
                fault, t_fault = 1, t + step
        if fault != 0:
            break
        for j in range(N_STATE):
            state[j] = new[j]
        t += step
        # the pilot's heading: the heading at his reaction until the yaw toward the failed engine has
        # stopped, then the heading there; the command stays continuous (the change goes to the integral)
        if t >= t_pd - 1e-9 and not stopped:
            if not started:
                started = True
                state[State.PSI_REF] = state[State.PSI]
            elif params.failed_side * state[State.R] <= 0.0:
                stopped = True
                state[State.INTEGRAL] += params.heading_integral_time * (state[State.PSI] - state[State.PSI_REF])
                state[State.PSI_REF] = state[State.PSI]
        a_psi, a_phi, a_beta = abs(state[State.PSI]), abs(state[State.PHI]), abs(state[State.BETA])
        if a_psi > psi_max:
            psi_max, t_psi_max = a_psi, t
        phi_max = max(phi_max, a_phi)
        beta_max = max(beta_max, a_beta)
        if a_beta > params.sideslip_limit:
            ended = 1
        elif a_phi > params.bank_safe_limit or abs(state[State.P]) > RATE_MAX or abs(state[State.R]) > RATE_MAX:
            ended = 2
        elif a_psi > params.heading_limit:
            ended = 3
    return ended, psi_max, t_psi_max, phi_max, beta_max, rudder_q_max, t, t_unsteady, n_rec, fault, t_fault
