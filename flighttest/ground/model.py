"""Equations of motion of the takeoff run (HUANG 2011 eq. 1) as a compiled state derivative.

State (SI, :class:`State`): x_e, y_e position of the CG on the runway (x_e along the centerline
from the cut, y_e right of it), V_k path speed, chi track angle, psi heading (both from the
runway direction, right / nose right positive), r yaw rate, and the rudder, aileron and elevator
deflections behind their lags.

    m dV_k/dt     = A_xk + T_xk + G_xk + W_xk
    m V_k dchi/dt = A_yk + T_yk + G_yk + W_yk
    I_z dr/dt     = N_A + N_T + N_W
    dpsi/dt = r,  dx_e/dt = V_k cos chi,  dy_e/dt = V_k sin chi

The vertical, roll and pitch rows of eq. 1 are the static balances that give the wheel loads.
Forces are summed in body axes (:func:`flighttest.ground.forces.forces_and_moments`) and
projected on the path axes through the path sideslip beta_k = chi - psi (L_kb of eqs 8 and 19).
Gravity has no component in the ground plane.
"""

from __future__ import annotations

import math
from enum import IntEnum

from numba import njit

from .forces import airflow, forces_and_moments
from .pilot import aileron_command, elevator_command, rudder_command, tire_time

__all__ = ["State", "Output", "derivatives", "N_STATE", "n_outputs"]


class State(IntEnum):
    """Slots of the state vector (symbols of ``docs/nomenclature.md``)."""

    X_E = 0  #: distance along the runway from the cut [m]
    Y_E = 1  #: lateral deviation of the CG from the centerline, right positive [m]
    V_K = 2  #: path (ground) speed V_k [m/s]
    CHI = 3  #: track angle from the runway direction, right positive [rad]
    PSI = 4  #: heading from the runway direction, nose right positive [rad]
    R = 5  #: yaw rate, nose right positive [rad/s]
    DELTA_R = 6  #: rudder, trailing edge left positive [rad]
    DELTA_A = 7  #: aileron, rolling right positive [rad]
    DELTA_E = 8  #: elevator, trailing edge down positive [rad]


N_STATE = len(State)


class Output(IntEnum):
    """Slots of the output vector written beside each derivative (thrusts from ``THRUST`` on, one per engine)."""

    V_A = 0  #: airspeed [m/s] (true)
    BETA = 1  #: aerodynamic sideslip [rad]
    Q = 2  #: dynamic pressure [Pa]
    N_MAIN_LEFT = 3  #: normal load, left main gear [N]
    N_MAIN_RIGHT = 4  #: normal load, right main gear [N]
    N_NOSE = 5  #: normal load, nose gear [N]
    FY_MAIN_LEFT = 6  #: tire side force, left main gear, body y [N]
    FY_MAIN_RIGHT = 7  #: tire side force, right main gear, body y [N]
    FY_NOSE = 8  #: tire side force, nose gear, body y [N]
    RUDDER_COMMAND = 9  #: rudder the pilot commands [rad] (eq. 21)
    AILERON_COMMAND = 10  #: aileron the pilot commands [rad] (eq. 22)
    ELEVATOR_COMMAND = 11  #: elevator the pilot commands [rad] (eq. 23)
    THRUST = 12  #: thrust of engine 0 [N]; engine i at THRUST + i


def n_outputs(n_engines: int) -> int:
    """Length of the output vector for ``n_engines`` engines."""
    return Output.THRUST + n_engines


@njit(cache=True, error_model="numpy")
def derivatives(t, state, phase, params, tables, d_state, outputs):
    """Write d(state)/dt into ``d_state`` and the outputs (:class:`Output`) into ``outputs``.

    Parameters
    ----------
    t : float
        Time since the engine cut [s].
    state : ndarray
        State (see :class:`State`).
    phase : int
        The pilot's phase (:mod:`flighttest.ground.pilot`): 0 before the reaction at t_pd, 1 full
        rudder, 2 from t1 on; passed explicitly so that an integration step ending exactly at t_pd
        uses the pre-reaction command throughout (no step straddles it). False / True read as 0 / 1.
    params, tables : GroundParameters, PackedTables
        The point (:mod:`flighttest.ground.parameters`, :mod:`flighttest.ground.packed`).
    d_state, outputs : ndarray
        Receive the derivative (per second) and the outputs.

    Compiled once and called by the integrator, the trim and the benchmark (not inlined into each
    of its seven call sites, which compiled the whole force tree seven times: issue 24).

    The surface rows of ``d_state`` are the lags' rates (command - deflection) / T, for an
    integrator that wants them (``solve_ivp`` in the benchmark); the simulation's own integrator
    reads the commands from ``outputs`` and moves the surfaces by the exact solution of the lag
    instead (:mod:`flighttest.ground.simulate`), which is stable for any time constant.
    """
    V_k, chi, psi, r = state[State.V_K], state[State.CHI], state[State.PSI], state[State.R]
    delta_r, delta_a, delta_e = state[State.DELTA_R], state[State.DELTA_A], state[State.DELTA_E]
    beta_k = chi - psi
    V_a, beta = airflow(V_k, chi, psi, params)
    loads = forces_and_moments(t, V_k, beta_k, r, V_a, beta, delta_r, delta_a, delta_e, params, tables, True,
                               outputs[Output.THRUST:])

    # Path axes (L_kb): rotate the body-axis forces by the path sideslip beta_k.
    cb, sb = math.cos(beta_k), math.sin(beta_k)
    X_k = loads.F_x * cb + loads.F_y * sb
    Y_k = -loads.F_x * sb + loads.F_y * cb
    m = params.mass
    d_state[State.X_E] = V_k * math.cos(chi)
    d_state[State.Y_E] = V_k * math.sin(chi)
    d_state[State.V_K] = X_k / m
    d_state[State.CHI] = Y_k / (m * V_k)
    d_state[State.PSI] = r
    d_state[State.R] = loads.N / params.yaw_inertia
    # Pilot and actuators (eqs 21-23, Fig. 3).
    q = loads.q
    qSb = q * params.wing_area * params.span
    # the yawing moment of everything but the rudder, for the recovery law (the rudder's is linear in it)
    N_other = loads.N - params.C_n_dr * delta_r * qSb
    # the track the path is turning to (the recovery law's): chi + T_t dchi/dt
    chi_p = chi + tire_time(V_k, loads.wheel_load, params, tables) * d_state[State.CHI]
    rudder = rudder_command(phase, t, q, state[State.Y_E], V_k, chi_p, r, qSb, N_other, params, tables)
    aileron = aileron_command(phase > 0, qSb, loads.L_without_aileron, params)
    elevator = elevator_command(loads.wheel_load, loads.M_0, loads.M_de, params)
    d_state[State.DELTA_R] = (rudder - delta_r) / params.rudder_time_constant
    d_state[State.DELTA_A] = (aileron - delta_a) / params.aileron_time_constant
    d_state[State.DELTA_E] = (elevator - delta_e) / params.elevator_time_constant

    outputs[Output.RUDDER_COMMAND] = rudder
    outputs[Output.AILERON_COMMAND] = aileron
    outputs[Output.ELEVATOR_COMMAND] = elevator
    outputs[Output.V_A] = V_a
    outputs[Output.BETA] = beta
    outputs[Output.Q] = q
    outputs[Output.N_MAIN_LEFT] = loads.N_main_left
    outputs[Output.N_MAIN_RIGHT] = loads.N_main_right
    outputs[Output.N_NOSE] = loads.N_nose
    outputs[Output.FY_MAIN_LEFT] = loads.Fy_main_left
    outputs[Output.FY_MAIN_RIGHT] = loads.Fy_main_right
    outputs[Output.FY_NOSE] = loads.Fy_nose
