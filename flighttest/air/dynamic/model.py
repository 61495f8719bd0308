"""Equations of motion of the airplane after an engine failure in the air, compiled.

A rigid airplane in the takeoff configuration, gear up, out of ground effect. Five lateral-directional
degrees of freedom are integrated: sideslip beta, roll rate p, yaw rate r, bank phi and heading psi
(body axes x forward, y right, z down; Etkin & Reid, *Dynamics of Flight*, 3rd ed., 1996, eqs 4.7,1
to 4.7,4 with the longitudinal state held)::

    V cos(beta) dbeta/dt = Y / m + g cos(theta) sin(phi) - r u + p w,   u = V cos(alpha) cos(beta), w = V sin(alpha) cos(beta)
    I_x dp/dt - I_xz dr/dt = L,   I_z dr/dt - I_xz dp/dt = N
    dphi/dt = p + r tan(theta) / cos(phi),   dpsi/dt = r / (cos(phi) cos(theta))

Speed, angle of attack and pitch attitude are held at the steady climb's (:mod:`flighttest.air.climb`):
the pilot holds the speed with the elevator (25.149's V_MC is a speed the test holds), and the
longitudinal motion enters the lateral balance only through the dynamic pressure (held with the
speed) and the weight's side component g cos(theta) sin(phi). Holding theta needs the pitch rate
q = r tan(phi), which gives the kinematics above; its gyroscopic terms in L and N (q r, p q) are second
order in the rates and dropped. The pitch attitude is the one-engine-inoperative climb's throughout
(the flight the recovery settles into, and the static balance's).

Forces and moments: the aerodynamic coefficients are linear in beta, the surfaces and the rates
p b / (2V), r b / (2V) (:class:`flighttest.aircraft.AirAerodynamics`); the body-y force is q S C_Y, or
q S (C_Y cos(beta) - C_D sin(beta)) for wind-axis data. Engine i at y_i gives N_T = -T_i y_i cos(phi_T)
and L_T = -T_i y_i sin(phi_T) (HUANG 2011 eqs 7 and 9); the thrust of each engine, the failed one's
spool-down and windmilling drag are the ground model's (:func:`flighttest.ground.forces.engine_thrust`).
"""

from __future__ import annotations

import math
from enum import IntEnum

from numba import njit

from ...ground.forces import available_thrust, scaled_thrust
from .pilot import aileron_command, rudder_command

__all__ = ["State", "Output", "derivatives", "N_STATE", "n_outputs"]


class State(IntEnum):
    """Slots of the state vector."""

    BETA = 0  #: sideslip, air from the right positive [rad]
    P = 1  #: roll rate, right wing down positive [rad/s]
    R = 2  #: yaw rate, nose right positive [rad/s]
    PHI = 3  #: bank, right wing down positive [rad]
    PSI = 4  #: heading change since the cut, nose right positive [rad]
    INTEGRAL = 5  #: the pilot's integral of psi [rad s]
    BANK_INTEGRAL = 6  #: the pilot's integral of the bank error phi_target - phi [rad s]
    PSI_REF = 7  #: the heading the pilot holds: where he stopped the yaw [rad] (constant over a step)
    DELTA_R = 8  #: rudder, trailing edge left positive [rad]
    DELTA_A = 9  #: aileron, rolling right positive [rad]


N_STATE = len(State)
_N_KINEMATIC = int(State.DELTA_R)


class Output(IntEnum):
    """Slots of the output vector (thrusts from ``THRUST`` on, one per engine)."""

    Q = 0  #: dynamic pressure [Pa]
    RUDDER_COMMAND = 1  #: [rad]
    AILERON_COMMAND = 2  #: [rad]
    RUDDER_SATURATED = 3  #: 1 when the pilot wants more rudder than there is
    AILERON_SATURATED = 4  #: 1 when he wants more aileron than there is
    L = 5  #: rolling moment, right wing down positive [N m]
    N = 6  #: yawing moment, nose right positive [N m]
    Y = 7  #: side force along body y [N]
    THRUST = 8  #: thrust of engine 0 [N]; engine i at THRUST + i


def n_outputs(n_engines: int) -> int:
    """Length of the output vector for ``n_engines`` engines."""
    return Output.THRUST + n_engines


@njit(cache=True, inline="always")
def derivatives(t, state, reacted, params, tables, d_state, outputs):
    """Write d(state)/dt into ``d_state`` and the outputs (:class:`Output`) into ``outputs``.

    ``t`` time since the cut [s]; ``reacted`` whether the pilot has reacted (t >= t_pd, passed so that
    no step straddles the reaction). The surface rows are the lags' rates (the integrator moves the
    surfaces by the exact lag instead).
    """
    beta, p, r, phi, psi = state[State.BETA], state[State.P], state[State.R], state[State.PHI], state[State.PSI]
    delta_r, delta_a = state[State.DELTA_R], state[State.DELTA_A]
    V, b, S = params.V, params.span, params.wing_area
    q = 0.5 * params.air_density * V * V
    qS = q * S
    ph, rh = p * b / (2.0 * V), r * b / (2.0 * V)
    C_Y = (params.C_Y_beta * beta + params.C_Y_da * delta_a + params.C_Y_dr * delta_r + params.C_Y_p * ph
           + params.C_Y_r * rh)
    if params.side_force_wind:
        Y = qS * (C_Y * math.cos(beta) - params.C_D * math.sin(beta))
    else:
        Y = qS * C_Y
    C_l = (params.C_l_beta * beta + params.C_l_da * delta_a + params.C_l_dr * delta_r + params.C_l_p * ph
           + params.C_l_r * rh)
    C_n = (params.C_n_beta * beta + params.C_n_da * delta_a + params.C_n_dr * delta_r + params.C_n_p * ph
           + params.C_n_r * rh)
    L = qS * b * C_l
    N = qS * b * C_n
    ct, st = math.cos(params.thrust_angle), math.sin(params.thrust_angle)
    available = available_thrust(V, params, tables)
    for i in range(tables.n_engines):
        T_i = scaled_thrust(i, available, t + params.failure_time, q, params, tables)
        y_T = tables.data[tables.engine_lateral + i]
        outputs[Output.THRUST + i] = T_i
        N -= T_i * y_T * ct
        L -= T_i * y_T * st
    Ix, Iz, Ixz = params.roll_inertia, params.yaw_inertia, params.product_of_inertia_xz
    det = Ix * Iz - Ixz * Ixz
    cb = math.cos(beta)
    u, w = V * math.cos(params.alpha) * cb, V * math.sin(params.alpha) * cb
    d_state[State.BETA] = (Y / params.mass + params.gravity * math.cos(params.theta) * math.sin(phi) - r * u
                           + p * w) / (V * cb)
    d_state[State.P] = (Iz * L + Ixz * N) / det
    d_state[State.R] = (Ixz * L + Ix * N) / det
    d_state[State.PHI] = p + r * math.tan(params.theta) / math.cos(phi)
    d_state[State.PSI] = r / (math.cos(phi) * math.cos(params.theta))
    rudder, d_integral, r_sat = rudder_command(reacted, psi - state[State.PSI_REF], r, state[State.INTEGRAL], q, params,
                                               tables)
    aileron, d_bank_integral, a_sat = aileron_command(reacted, phi, p, state[State.BANK_INTEGRAL], q, params)
    d_state[State.INTEGRAL] = d_integral
    d_state[State.BANK_INTEGRAL] = d_bank_integral
    d_state[State.PSI_REF] = 0.0
    d_state[State.DELTA_R] = (rudder - delta_r) / params.rudder_time_constant
    d_state[State.DELTA_A] = (aileron - delta_a) / params.aileron_time_constant
    outputs[Output.Q] = q
    outputs[Output.RUDDER_COMMAND] = rudder
    outputs[Output.AILERON_COMMAND] = aileron
    outputs[Output.RUDDER_SATURATED] = 1.0 if r_sat else 0.0
    outputs[Output.AILERON_SATURATED] = 1.0 if a_sat else 0.0
    outputs[Output.L] = L
    outputs[Output.N] = N
    outputs[Output.Y] = Y
