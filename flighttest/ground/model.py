"""Equations of motion of the takeoff run (HUANG 2011 eq. 1) as a compiled state derivative.

State (SI): x, y position of the CG on the runway (x along the centerline from the cut, y right
of it), V path speed, chi track angle, psi heading (both from the runway direction, right / nose
right positive), r yaw rate, and the rudder, aileron and elevator deflections behind their lags.

    m dV/dt     = A_xk + T_xk + G_xk + W_xk
    m V dchi/dt = A_yk + T_yk + G_yk + W_yk
    I_z dr/dt   = N_A + N_T + N_W
    dpsi/dt = r,  dx/dt = V cos chi,  dy/dt = V sin chi

The vertical, roll and pitch rows of eq. 1 are the static balances that give the wheel loads.
Forces are summed in body axes and projected on the path axes through the path sideslip
beta_k = chi - psi (L_kb of eqs 8 and 19). Gravity has no component in the ground plane.
"""

from __future__ import annotations

import math
from enum import IntEnum

from numba import njit

from .forces import aerodynamics, airflow, engine_thrust, gear_loads
from .parameters import P
from .pilot import aileron_command, elevator_command, rudder_command

__all__ = ["S", "A", "derivatives", "N_STATE"]


class S(IntEnum):
    """Indices into the state vector."""

    X = 0
    Y = 1
    V = 2
    CHI = 3
    PSI = 4
    R = 5
    DR = 6
    DA = 7
    DE = 8


N_STATE = 9


class A(IntEnum):
    """Indices into the auxiliary output vector (thrusts follow at ``A.THRUST + i``)."""

    VA = 0
    BETA = 1
    Q = 2
    NL = 3
    NR = 4
    NN = 5
    FYL = 6
    FYR = 7
    FYN = 8
    THRUST = 9


@njit(cache=True)
def derivatives(t, s, reacted, p, engine_y, engine_lt, tire_slip, tire_K, rudder_q, rudder_limit, ds, aux):
    """Write ds/dt into ``ds`` and the auxiliary outputs into ``aux``.

    Parameters
    ----------
    t : float
        Time since the engine cut [s].
    s : ndarray
        State (see :class:`S`).
    reacted : bool
        Whether the pilot has reacted (t > t_pd); passed explicitly so that an integration step
        ending exactly at t_pd uses the pre-reaction command throughout (no step straddles it).
    """
    V, chi, psi, r = s[S.V], s[S.CHI], s[S.PSI], s[S.R]
    delta_r, delta_a = s[S.DR], s[S.DA]
    beta_k = chi - psi
    Va, beta = airflow(V, chi, psi, p)
    q, Fx, Fy, Fz, L_A, N_A = aerodynamics(Va, beta, r, delta_r, delta_a, p)

    # Thrust, eqs 7 and 9: along the thrust line inclined phi_T nose up.
    cphi, sphi = math.cos(p[P.PHIT]), math.sin(p[P.PHIT])
    T_sum = 0.0
    N_T = 0.0
    L_T = 0.0
    M_T = 0.0
    for i in range(engine_y.shape[0]):
        T_i = engine_thrust(i, t, Va, q, p)
        aux[A.THRUST + i] = T_i
        T_sum += T_i
        N_T -= T_i * engine_y[i] * cphi
        L_T -= T_i * engine_y[i] * sphi
        M_T -= T_i * engine_lt[i] * cphi
    Fx += T_sum * cphi
    Fz -= T_sum * sphi

    # Wheels, eqs 13-18: the normal loads carry weight less lift and thrust lift.
    qSc = q * p[P.S] * p[P.C]
    N_total = p[P.MASS] * p[P.G] + Fz
    M_0, M_de = p[P.CM0] * qSc + M_T, p[P.CMDE] * qSc
    delta_e = s[S.DE]
    N_L, N_R, N_n, c_L, c_R, c_n = gear_loads(V, beta_k, r, N_total, L_A + L_T, M_0, M_de, delta_e, p,
                                              tire_slip, tire_K)
    mu = p[P.MU]
    Fy_L, Fy_R, Fy_n = c_L * N_L, c_R * N_R, c_n * N_n
    Fx += -mu * (N_L + N_R + N_n)
    Fy += Fy_L + Fy_R + Fy_n
    # eq. 20, N row: main wheels at x = -x_m, y = -/+ y_m; nose wheel at x = x_n, y = 0.
    N_W = -p[P.XM] * (Fy_L + Fy_R) + p[P.XN] * Fy_n + p[P.YM] * mu * (N_R - N_L)

    # Path axes (L_kb): rotate the body-axis forces by the path sideslip beta_k.
    cb, sb = math.cos(beta_k), math.sin(beta_k)
    X_k = Fx * cb + Fy * sb
    Y_k = -Fx * sb + Fy * cb
    m = p[P.MASS]
    ds[S.X] = V * math.cos(chi)
    ds[S.Y] = V * math.sin(chi)
    ds[S.V] = X_k / m
    ds[S.CHI] = Y_k / (m * V)
    ds[S.PSI] = r
    ds[S.R] = (N_A + N_T + N_W) / p[P.IZ]
    # Pilot and actuators (eqs 21-22, Fig. 3).
    dr_cmd = rudder_command(reacted, q, p, rudder_q, rudder_limit)
    da_cmd = aileron_command(reacted, q * p[P.S] * p[P.B], L_A - p[P.CLDA] * delta_a * q * p[P.S] * p[P.B] + L_T, p)
    ds[S.DR] = (dr_cmd - delta_r) / p[P.TR]
    ds[S.DA] = (da_cmd - delta_a) / p[P.TA]
    ds[S.DE] = (elevator_command(N_total, M_0, M_de, p) - delta_e) / p[P.TE]  # eq. 23, Fig. 3

    aux[A.VA] = Va
    aux[A.BETA] = beta
    aux[A.Q] = q
    aux[A.NL] = N_L
    aux[A.NR] = N_R
    aux[A.NN] = N_n
    aux[A.FYL] = Fy_L
    aux[A.FYR] = Fy_R
    aux[A.FYN] = Fy_n

