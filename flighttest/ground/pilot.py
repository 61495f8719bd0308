"""The pilot of a V_MCG test (HUANG 2011 eqs 21-24) and the control-surface lags (Fig. 3), compiled.

- Rudder (eq. 21): held at its pre-failure value (zero, or the crosswind trim) until the pilot
  reacts at t_pd after the cut, then full rudder away from the failed engine. Full rudder is the
  smaller of the rudder limit and, when given, the pedal-force-limited rudder at the current
  dynamic pressure.
- Aileron (eq. 22): zero until t_pd, then the deflection that keeps the wings level, i.e. that
  cancels the aerodynamic and thrust rolling moment, within its limit. The model has no roll
  degree of freedom; the wheels carry what the aileron does not.
- Elevator (eq. 23): the pilot keeps the nose wheel "touching the ground slightly": he commands
  the deflection that holds the nose-wheel load at a light set fraction of the load on the
  wheels, within the elevator's limit (delta_e1 / delta_e2 of eq. 23 are whatever achieves that).
- Surfaces follow their commands through first-order lags, 1 / (T s + 1) (Fig. 3).

Signs: rudder positive trailing edge left, aileron positive rolling right, elevator positive
trailing edge down; ``params`` is the point's :class:`~flighttest.ground.parameters.GroundParameters`.
The commands are inlined into the equations of motion (see :mod:`flighttest.ground.forces`).
"""

from __future__ import annotations

from numba import njit

__all__ = ["rudder_command", "aileron_command", "elevator_command", "full_rudder"]


@njit(cache=True, inline="always")
def full_rudder(q, params, rudder_q, rudder_limit):
    """Usable rudder, magnitude [rad], at dynamic pressure ``q`` [Pa]: the limit, or the pedal-force schedule.

    ``rudder_q`` [Pa] and ``rudder_limit`` [rad] are the schedule (empty: the limit alone).
    """
    limit = params.rudder_limit
    n = rudder_q.shape[0]
    if n > 0:
        if q <= rudder_q[0]:
            scheduled = rudder_limit[0]
        elif q >= rudder_q[n - 1]:
            scheduled = rudder_limit[n - 1]
        else:
            j = 0
            while rudder_q[j + 1] <= q:
                j += 1
            w = (q - rudder_q[j]) / (rudder_q[j + 1] - rudder_q[j])
            scheduled = rudder_limit[j] + w * (rudder_limit[j + 1] - rudder_limit[j])
        limit = min(limit, scheduled)
    return limit


@njit(cache=True, inline="always")
def rudder_command(reacted, q, params, rudder_q, rudder_limit):
    """Rudder the pilot commands [rad] (eq. 21); ``reacted`` is t > t_es + t_pd, ``q`` [Pa]."""
    if not reacted:
        return params.rudder_trim
    return params.rudder_sign * full_rudder(q, params, rudder_q, rudder_limit)


@njit(cache=True, inline="always")
def aileron_command(reacted, qSb, L_other, params):
    """Aileron the pilot commands [rad] (eq. 22): cancel the rolling moment ``L_other`` [N m].

    ``qSb`` is q S b [N m]; the command is clipped to the aileron limit.
    """
    if not reacted or qSb <= 0.0 or params.C_l_da == 0.0:
        return 0.0
    da = -L_other / (qSb * params.C_l_da)
    return min(max(da, -params.aileron_limit), params.aileron_limit)


@njit(cache=True, inline="always")
def elevator_command(wheel_load, M_applied_0, M_de, params):
    """Elevator the pilot commands [rad] (eq. 23): the nose-wheel load ``nose_wheel_load`` x ``wheel_load``.

    ``wheel_load`` is the load on the wheels [N], ``M_applied_0`` the pitching moment with the
    elevator neutral [N m], ``M_de`` the pitching moment per radian of elevator [N m/rad]. From the
    pitch balance of :func:`flighttest.ground.forces.gear_loads`:
    M_app_0 + M_de delta_e = (x_m + h mu) N_total - (x_m + x_n) N_n; clipped to the elevator limit.
    """
    if M_de == 0.0:
        return 0.0
    N_n_target = params.nose_wheel_load * wheel_load
    needed = ((params.main_gear_arm + params.cg_height * params.rolling_friction) * wheel_load
              - (params.main_gear_arm + params.nose_gear_arm) * N_n_target)
    de = (needed - M_applied_0) / M_de
    return min(max(de, -params.elevator_limit), params.elevator_limit)
