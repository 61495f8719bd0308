"""Forces and moments on the airplane in the takeoff run (HUANG 2011, eqs 2-20), compiled.

Body axes x forward, y right, z down, origin at the CG; moments L, M, N about x, y, z. The
functions take the parameter vector of :mod:`flighttest.ground.parameters` and return plain
floats, so that :mod:`flighttest.ground.model` can assemble eq. 1 without allocating.
"""

from __future__ import annotations

import math

from numba import njit

from .parameters import P

__all__ = ["airflow", "aerodynamics", "engine_thrust", "tire_side_force_ratio", "gear_loads"]


@njit(cache=True)
def airflow(V, chi, psi, p):
    """Airspeed [m/s] and aerodynamic sideslip [rad] from path speed, track, heading and wind.

    HUANG 2011 eqs 5-6: V_ab = L_bk [V_k 0 0]^T - L_bg w_g, V_a = |V_ab|, beta = asin(v / V_a).
    The ground is level, so only the yaw rotation (heading psi) relates ground and body axes.
    """
    ax = V * math.cos(chi) - p[P.WX]
    ay = V * math.sin(chi) - p[P.WY]
    cp, sp = math.cos(psi), math.sin(psi)
    u = ax * cp + ay * sp
    v = -ax * sp + ay * cp
    Va = math.sqrt(u * u + v * v)
    beta = math.asin(v / Va) if Va > 0.0 else 0.0
    return Va, beta


@njit(cache=True)
def aerodynamics(Va, beta, r, delta_r, delta_a, p):
    """Aerodynamic force (body x, y, z) [N] and moments L, N [N m] without the elevator part.

    HUANG 2011 eqs 2-4: drag along the airflow, side force along body y, lift up; coefficients
    linear in sideslip, rudder, aileron and yaw rate r b / (2 V_a). The pitching moment is left
    to the gear balance (:func:`gear_loads`) since the elevator closes it.
    """
    q = 0.5 * p[P.RHO] * Va * Va
    qS = q * p[P.S]
    C_Y = p[P.CYB] * beta + p[P.CYDR] * delta_r + p[P.CYDA] * delta_a
    rhat = r * p[P.B] / (2.0 * Va) if Va > 1.0 else 0.0
    C_n = p[P.CNB] * beta + p[P.CNDR] * delta_r + p[P.CNDA] * delta_a + p[P.CNR] * rhat
    C_l = p[P.CLB] * beta + p[P.CLDR] * delta_r + p[P.CLDA] * delta_a
    D = p[P.CD] * qS
    Fx = -D * math.cos(beta)
    Fy = -D * math.sin(beta) + C_Y * qS
    Fz = -p[P.CL] * qS
    return q, Fx, Fy, Fz, C_l * qS * p[P.B], C_n * qS * p[P.B]


@njit(cache=True)
def engine_thrust(i, t, Va, q, p):
    """Thrust of engine ``i`` [N] at time ``t`` [s] after the cut (negative: windmilling drag).

    Available thrust T_i0(V_a) = T0 (1 + k1 V_a + k2 V_a^2). The failed engine follows the
    first-order lag of HUANG 2011 eq. 25 from T_i0 toward its windmilling drag -C_D,wm q S:
    T = -D_wm + (T_i0 + D_wm) exp(-t / T_p).
    """
    lapse = 1.0 + p[P.K1] * Va + p[P.K2] * Va * Va
    available = p[P.T0] * max(lapse, 0.0)
    if i != int(p[P.FAILED]):
        return available
    drag = p[P.CDWM] * q * p[P.S]
    return -drag + (available + drag) * math.exp(-t / p[P.TP])


@njit(cache=True)
def tire_side_force_ratio(slip, tire_slip, tire_K):
    """F_y / N [-] of a wheel at slip angle ``slip`` [rad]: -K(|slip|) slip, saturated past the table.

    HUANG 2011 eqs 15-17 (F_y = -K beta N) with K(beta) tabulated (Fig. 2).
    """
    a = abs(slip)
    n = tire_slip.shape[0]
    if a >= tire_slip[n - 1]:
        ratio = tire_K[n - 1] * tire_slip[n - 1]
    else:
        j = 0
        while tire_slip[j + 1] <= a:
            j += 1
        w = (a - tire_slip[j]) / (tire_slip[j + 1] - tire_slip[j])
        ratio = (tire_K[j] + w * (tire_K[j + 1] - tire_K[j])) * a
    return -ratio if slip > 0.0 else ratio


@njit(cache=True)
def gear_loads(V, beta_k, r, N_total, L_applied, M_applied_0, M_de, delta_e, p, tire_slip, tire_K):
    """Wheel loads and tire forces from the vertical, roll and pitch balances (HUANG 2011 eqs 13-18).

    Once the slip angle of each wheel is known from the kinematics (eqs 15-17), every friction
    force is linear in its wheel's normal load (F_x = -mu N, F_y = c N), so the nine unknowns of
    the printed eq. 18 reduce to three normal loads; the pitch balance with the elevator
    ``delta_e`` gives the nose load.

    Parameters
    ----------
    V, beta_k, r : float
        Path speed [m/s], path sideslip [rad], yaw rate [rad/s].
    N_total : float
        Sum of the normal loads = weight - lift - thrust lift [N] (eq. 13, z row).
    L_applied : float
        Rolling moment of aerodynamics and thrust [N m] (eq. 13, roll row).
    M_applied_0 : float
        Pitching moment of aerodynamics (elevator neutral) and thrust [N m].
    M_de : float
        Pitching moment per radian of elevator [N m/rad].
    delta_e : float
        Elevator deflection [rad] (the pilot's, :func:`flighttest.ground.pilot.elevator_command`).

    Returns
    -------
    N_L, N_R, N_n, c_L, c_R, c_n : float
        Normal loads [N] and side-force ratios F_y / N [-].
    """
    xm, xn, ym, h, mu = p[P.XM], p[P.XN], p[P.YM], p[P.H], p[P.MU]
    cb, sb = V * math.cos(beta_k), V * math.sin(beta_k)
    # eqs 15-16: main wheels at (-x_m, -/+ y_m); eq. 17: nose wheel at (x_n, 0), delta_n = 0.
    c_L = tire_side_force_ratio(math.atan2(sb - xm * r, cb + ym * r), tire_slip, tire_K)
    c_R = tire_side_force_ratio(math.atan2(sb - xm * r, cb - ym * r), tire_slip, tire_K)
    c_n = 0.0
    if p[P.NOSE_FIXED] > 0.5:
        c_n = tire_side_force_ratio(math.atan2(sb + xn * r, cb), tire_slip, tire_K)
    if N_total <= 0.0:
        return 0.0, 0.0, 0.0, c_L, c_R, c_n
    # Pitch balance, eq. 14 M row with F_x = -mu N:  M_app - x_m N_m + x_n N_n - h mu N_total = 0,
    # N_m = N_total - N_n  =>  N_n (x_m + x_n) = (x_m + h mu) N_total - M_app.
    N_n = ((xm + h * mu) * N_total - (M_applied_0 + M_de * delta_e)) / (xm + xn)
    N_n = min(max(N_n, 0.0), N_total)
    N_m = N_total - N_n
    # Roll balance, eq. 14 L row: L_app + y_m (N_L - N_R) - h (c_L N_L + c_R N_R + c_n N_n) = 0,
    # with N_L = N_m / 2 + d, N_R = N_m / 2 - d.
    denom = 2.0 * ym - h * (c_L - c_R)
    d = (-L_applied + h * (0.5 * (c_L + c_R) * N_m + c_n * N_n)) / denom
    d = min(max(d, -0.5 * N_m), 0.5 * N_m)
    return 0.5 * N_m + d, 0.5 * N_m - d, N_n, c_L, c_R, c_n
