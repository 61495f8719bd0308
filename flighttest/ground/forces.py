"""Forces and moments on the airplane in the takeoff run (HUANG 2011, eqs 2-20), compiled.

Body axes x forward, y right, z down, origin at the CG; moments L, M, N about x, y, z. The
functions take the :class:`~flighttest.ground.parameters.GroundParameters` of a point (and its
tables, packed: :class:`~flighttest.ground.packed.PackedTables`) and return plain floats (or a
:class:`Loads`), so that the equations of motion (:mod:`flighttest.ground.model`) and the balance
method (:mod:`flighttest.ground.balance`) sum the same forces without allocating.
:func:`forces_and_moments` is that one sum.

The small functions are inlined into their callers by numba (``inline="always"``): the
parameters are a named tuple that a compiled call would copy, and the array a call passes is
reference-counted: called, not inlined, they made the derivative take 1.8 times as long.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from numba import njit

from ..core.technique import ENGINE_FAILURES
from .packed import interpolate

__all__ = ["airflow", "aerodynamics", "spool_down_remaining", "available_thrust", "scaled_thrust", "engine_thrust",
           "thrust_loads", "tire_side_force_ratio", "gear_loads", "Loads", "forces_and_moments"]

#: Law index of a throttle chop to idle (compile-time constant).
IDLE = ENGINE_FAILURES.index("idle")


@njit(cache=True, inline="always")
def airflow(V_k, chi, psi, params):
    """Airspeed V_a [m/s] and aerodynamic sideslip beta [rad] from path speed, track, heading and wind.

    HUANG 2011 eqs 5-6: V_ab = L_bk [V_k 0 0]^T - L_bg w_g, V_a = |V_ab|, beta = asin(v / V_a).
    The ground is level, so only the yaw rotation (heading psi) relates ground and body axes.
    ``V_k`` path speed [m/s]; ``chi`` track and ``psi`` heading from the runway direction, right /
    nose right positive [rad]; the wind is ``params.wind_x``, ``params.wind_y``. beta is positive
    with the air coming from the right of the nose.
    """
    ax = V_k * math.cos(chi) - params.wind_x
    ay = V_k * math.sin(chi) - params.wind_y
    cp, sp = math.cos(psi), math.sin(psi)
    u = ax * cp + ay * sp
    v = -ax * sp + ay * cp
    V_a = math.sqrt(u * u + v * v)
    beta = math.asin(v / V_a) if V_a > 0.0 else 0.0
    return V_a, beta


@njit(cache=True, inline="always")
def aerodynamics(V_a, beta, r, delta_r, delta_a, params):
    """Dynamic pressure q [Pa], drag D, side force C, lift [N], and the moments L_A, N_A [N m].

    HUANG 2011 eqs 2 and 4: coefficients linear in sideslip ``beta``, rudder ``delta_r`` (trailing
    edge left positive), aileron ``delta_a`` (rolling right positive) [rad] and yaw rate ``r``
    (nose right positive) [rad/s] as r b / (2 V_a), at airspeed ``V_a`` [m/s]. D acts against the
    airflow, C along body y (right positive), the lift up; L_A rolls right, N_A yaws nose right.
    The pitching moment is left to the gear balance (:func:`gear_loads`), which the elevator closes.
    """
    q = 0.5 * params.air_density * V_a * V_a
    qS = q * params.wing_area
    C_Y = params.C_Y_beta * beta + params.C_Y_dr * delta_r + params.C_Y_da * delta_a
    rhat = r * params.span / (2.0 * V_a) if V_a > 1.0 else 0.0
    C_n = params.C_n_beta * beta + params.C_n_dr * delta_r + params.C_n_da * delta_a + params.C_n_r * rhat
    C_l = params.C_l_beta * beta + params.C_l_dr * delta_r + params.C_l_da * delta_a
    return q, params.C_D * qS, C_Y * qS, params.C_L * qS, C_l * qS * params.span, C_n * qS * params.span


@njit(cache=True, inline="always")
def spool_down_remaining(t, params, tables):
    """Fraction of the failed engine's thrust transient left at ``t`` [s] after the cut [-].

    exp(-t / T_p) (HUANG 2011 eq. 25), or the aircraft's spool-down table (``tables.spool``, from
    t = 0) interpolated linearly and held past its end.
    """
    if tables.n_spool == 0:
        return math.exp(-t / params.spool_down_time_constant)
    return interpolate(t, tables.data, tables.spool, tables.n_spool)


@njit(cache=True, inline="always")
def available_thrust(V_a, params, tables):
    """Available thrust of one engine [N] at airspeed ``V_a`` [m/s], before its engine's scale.

    T_0 (1 + k1 V_a + k2 V_a^2), not below zero, or the point's table ``tables.thrust_table``
    when it is not empty (:mod:`flighttest.core.thrust`; :func:`~flighttest.ground.parameters.build_model`
    checks that it covers the run).
    """
    if tables.n_thrust_table:
        return interpolate(V_a, tables.data, tables.thrust_table, tables.n_thrust_table)
    lapse = 1.0 + params.speed_lapse * V_a + params.speed_lapse_2 * V_a * V_a
    return params.static_thrust * max(lapse, 0.0)


@njit(cache=True, inline="always")
def scaled_thrust(i, available, t, q, params, tables):
    """Thrust of engine ``i`` [N] at time ``t`` [s] after the cut (negative: windmilling drag), from
    the ``available`` thrust of one engine [N] (:func:`available_thrust`) at dynamic pressure ``q`` [Pa].

    T_i0 = s_i ``available``, s_i the engine's thrust scale (``tables.thrust_scale``). The failed
    engine decays from T_i0 toward its end state T_end with the remaining fraction f(t) of
    :func:`spool_down_remaining` (HUANG 2011 eq. 25 generalised): T = T_end + (T_i0 - T_end) f(t),
    T_end = -C_D,wm q S (``fuel_cut``: windmilling drag) or the idle thrust (``idle``: throttle chop).
    """
    scaled = tables.data[tables.thrust_scale + i] * available
    if i != params.failed_engine:
        return scaled
    if params.engine_failure == IDLE:
        end = params.idle_thrust
    else:
        end = -params.windmill_drag_coefficient * q * params.wing_area
    return end + (scaled - end) * spool_down_remaining(t, params, tables)


@njit(cache=True, inline="always")
def engine_thrust(i, t, V_a, q, params, tables):
    """Thrust of engine ``i`` [N] at time ``t`` [s] after the cut, airspeed ``V_a`` [m/s] and dynamic
    pressure ``q`` [Pa] (:func:`scaled_thrust` of the :func:`available_thrust`)."""
    return scaled_thrust(i, available_thrust(V_a, params, tables), t, q, params, tables)


@njit(cache=True, inline="always")
def thrust_loads(t, V_a, q, params, tables, thrust):
    """Thrust of each engine into ``thrust`` [N]; returns their sum [N] and moments L_T, M_T, N_T [N m].

    HUANG 2011 eqs 7 and 9: along the thrust line inclined phi_T nose up, engine i at y_Ti
    (``tables.engine_lateral``, right positive) and l_T (``tables.engine_thrust_height``) above the
    CG [m]. The available thrust is one engine's, taken once for all (:func:`available_thrust`).
    """
    data = tables.data
    cphi, sphi = params.cos_thrust_angle, params.sin_thrust_angle
    available = available_thrust(V_a, params, tables)
    T_sum = 0.0
    N_T = 0.0
    L_T = 0.0
    M_T = 0.0
    for i in range(tables.n_engines):
        T_i = scaled_thrust(i, available, t, q, params, tables)
        y_T = data[tables.engine_lateral + i]
        thrust[i] = T_i
        T_sum += T_i
        N_T -= T_i * y_T * cphi
        L_T -= T_i * y_T * sphi
        M_T -= T_i * data[tables.engine_thrust_height + i] * cphi
    return T_sum, L_T, M_T, N_T


@njit(cache=True, error_model="numpy")
def tire_side_force_ratio(slip, tables):
    """F_y / N [-] of a wheel at slip angle ``slip`` [rad]: -K(|slip|) slip, saturated past the table.

    HUANG 2011 eqs 15-17 (F_y = -K beta N) with K(beta) tabulated (Fig. 2): ``tables.tire``, slip
    angles [rad] ascending from 0, then K [1/rad]. The force opposes the slip.
    """
    data, at, n = tables.data, tables.tire, tables.n_tire
    a = abs(slip)
    if a >= data[at + n - 1]:
        ratio = data[at + 2 * n - 1] * data[at + n - 1]
    else:
        j = at
        while data[j + 1] <= a:
            j += 1
        w = (a - data[j]) / (data[j + 1] - data[j])
        ratio = (data[j + n] + w * (data[j + n + 1] - data[j + n])) * a
    return -ratio if slip > 0.0 else ratio


@njit(cache=True, inline="always")
def gear_loads(V_k, beta_k, r, wheel_load, L_applied, M_applied_0, M_de, delta_e, params, tables):
    """Wheel loads and tire forces from the vertical, roll and pitch balances (HUANG 2011 eqs 13-18).

    Once the slip angle of each wheel is known from the kinematics (eqs 15-17), every friction
    force is linear in its wheel's normal load (F_x = -mu N, F_y = c N), so the nine unknowns of
    the printed eq. 18 reduce to three normal loads; the pitch balance with the elevator
    ``delta_e`` gives the nose load.

    Parameters
    ----------
    V_k, beta_k, r : float
        Path speed [m/s], path sideslip [rad], yaw rate [rad/s].
    wheel_load : float
        Sum of the normal loads = weight - lift - thrust lift [N] (eq. 13, z row).
    L_applied : float
        Rolling moment of aerodynamics and thrust [N m] (eq. 13, roll row).
    M_applied_0 : float
        Pitching moment of aerodynamics (elevator neutral) and thrust [N m].
    M_de : float
        Pitching moment per radian of elevator [N m/rad].
    delta_e : float
        Elevator deflection [rad] (the pilot's, :func:`flighttest.ground.pilot.elevator_command`).
    tables : PackedTables
        The point's tables; the tire's (:func:`tire_side_force_ratio`).

    Returns
    -------
    N_L, N_R, N_n, c_L, c_R, c_n : float
        Normal loads [N] and side-force ratios F_y / N [-].
    """
    xm, xn, ym = params.main_gear_arm, params.nose_gear_arm, params.main_gear_half_track
    h, mu = params.cg_height, params.rolling_friction
    cb, sb = V_k * math.cos(beta_k), V_k * math.sin(beta_k)
    # eqs 15-16: main wheels at (-x_m, -/+ y_m); eq. 17: nose wheel at (x_n, 0), delta_n = 0.
    c_L = tire_side_force_ratio(math.atan2(sb - xm * r, cb + ym * r), tables)
    c_R = tire_side_force_ratio(math.atan2(sb - xm * r, cb - ym * r), tables)
    c_n = 0.0
    if params.nose_wheel_fixed:
        c_n = tire_side_force_ratio(math.atan2(sb + xn * r, cb), tables)
    if wheel_load <= 0.0:
        return 0.0, 0.0, 0.0, c_L, c_R, c_n
    # Pitch balance, eq. 14 M row with F_x = -mu N:  M_app - x_m N_m + x_n N_n - h mu N_total = 0,
    # N_m = N_total - N_n  =>  N_n (x_m + x_n) = (x_m + h mu) N_total - M_app.
    N_n = ((xm + h * mu) * wheel_load - (M_applied_0 + M_de * delta_e)) / (xm + xn)
    N_n = min(max(N_n, 0.0), wheel_load)
    N_m = wheel_load - N_n
    # Roll balance, eq. 14 L row: L_app + y_m (N_L - N_R) - h (c_L N_L + c_R N_R + c_n N_n) = 0,
    # with N_L = N_m / 2 + d, N_R = N_m / 2 - d.
    denom = 2.0 * ym - h * (c_L - c_R)
    d = (-L_applied + h * (0.5 * (c_L + c_R) * N_m + c_n * N_n)) / denom
    d = min(max(d, -0.5 * N_m), 0.5 * N_m)
    return 0.5 * N_m + d, 0.5 * N_m - d, N_n, c_L, c_R, c_n


class Loads(NamedTuple):
    """Forces and moments on the airplane at one instant (:func:`forces_and_moments`), body axes."""

    q: float  #: dynamic pressure [Pa]
    F_x: float  #: sum of the forces along body x: aerodynamic, thrust, wheels (eq. 1, x row before L_kb) [N]
    F_y: float  #: sum of the forces along body y (eq. 1, y row before L_kb) [N]
    N: float  #: yawing moment N_A + N_T + N_W (eq. 1, N row), nose right positive [N m]
    side_force: float  #: aerodynamic side force C = C_Y q S (eq. 2), without the drag's body-y part [N]
    F_y_wheels: float  #: tire side forces F_mLy + F_mRy + F_ny (eq. 19) [N]
    L_without_aileron: float  #: rolling moment of aerodynamics and thrust less the aileron's [N m]
    wheel_load: float  #: load on the wheels = weight - lift - thrust lift (eq. 13, z row) [N]
    M_0: float  #: pitching moment of aerodynamics (elevator neutral) and thrust [N m]
    M_de: float  #: pitching moment per radian of elevator [N m/rad]
    N_main_left: float  #: normal load, left main gear [N]
    N_main_right: float  #: normal load, right main gear [N]
    N_nose: float  #: normal load, nose gear [N]
    Fy_main_left: float  #: tire side force, left main gear, body y [N]
    Fy_main_right: float  #: tire side force, right main gear, body y [N]
    Fy_nose: float  #: tire side force, nose gear, body y [N]


@njit(cache=True, inline="always")
def forces_and_moments(t, V_k, beta_k, r, V_a, beta, delta_r, delta_a, delta_e, params, tables, on_wheels, thrust):
    """The sum of the forces and moments on the airplane: the right-hand sides of HUANG 2011 eq. 1.

    Aerodynamics (eqs 2-4), thrust (eqs 7, 9) and, ``on_wheels``, the wheels (eqs 13-20);
    gravity has no component in the ground plane (eqs 10-12). Forces stay in body axes: the
    caller projects them on its axes (L_kb of eqs 8 and 19 for the equations of motion).

    Parameters
    ----------
    t : float
        Time since the engine cut [s] (the failed engine's spool-down, eq. 25).
    V_k, beta_k, r : float
        Path speed [m/s], path sideslip chi - psi [rad], yaw rate, nose right positive [rad/s].
    V_a, beta : float
        Airspeed [m/s] and aerodynamic sideslip [rad] (:func:`airflow`).
    delta_r, delta_a, delta_e : float
        Rudder (trailing edge left positive), aileron (rolling right positive) and elevator
        (trailing edge down positive) [rad].
    params, tables : GroundParameters, PackedTables
        The point (:mod:`flighttest.ground.parameters`, :mod:`flighttest.ground.packed`).
    on_wheels : bool
        Include the wheels; False: aerodynamic and thrust forces only (in the air).
    thrust : ndarray
        Receives the thrust of each engine [N].

    Returns
    -------
    Loads
    """
    q, D, C, lift, L_A, N_A = aerodynamics(V_a, beta, r, delta_r, delta_a, params)
    T_sum, L_T, M_T, N_T = thrust_loads(t, V_a, q, params, tables, thrust)
    cphi, sphi = params.cos_thrust_angle, params.sin_thrust_angle
    # eq. 3 with the airflow at beta, eq. 7: aerodynamic and thrust forces in body axes
    F_x = -D * math.cos(beta) + T_sum * cphi
    F_y = -D * math.sin(beta) + C
    F_z = -lift - T_sum * sphi
    qSc = q * params.wing_area * params.mac
    wheel_load = params.mass * params.gravity + F_z
    M_0, M_de = params.C_m_0 * qSc + M_T, params.C_m_de * qSc
    N_L = N_R = N_n = Fy_L = Fy_R = Fy_n = N_W = 0.0
    if on_wheels:
        N_L, N_R, N_n, c_L, c_R, c_n = gear_loads(V_k, beta_k, r, wheel_load, L_A + L_T, M_0, M_de, delta_e, params,
                                                  tables)
        mu = params.rolling_friction
        # eqs 15-17: F_x = -mu N, F_y = c N for each wheel; eq. 19: their sums
        Fy_L, Fy_R, Fy_n = c_L * N_L, c_R * N_R, c_n * N_n
        F_x += -mu * (N_L + N_R + N_n)
        F_y += Fy_L + Fy_R + Fy_n
        # eq. 20, N row: main wheels at x = -x_m, y = -/+ y_m; nose wheel at x = x_n, y = 0.
        N_W = (-params.main_gear_arm * (Fy_L + Fy_R) + params.nose_gear_arm * Fy_n
               + params.main_gear_half_track * mu * (N_R - N_L))
    L_without_aileron = L_A - params.C_l_da * delta_a * q * params.wing_area * params.span + L_T
    return Loads(q, F_x, F_y, N_A + N_T + N_W, C, Fy_L + Fy_R + Fy_n, L_without_aileron, wheel_load, M_0, M_de,
                 N_L, N_R, N_n, Fy_L, Fy_R, Fy_n)
