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
"""

from __future__ import annotations

from numba import njit

from .parameters import P

__all__ = ["rudder_command", "aileron_command", "elevator_command", "elevator_for_nose_load", "full_rudder"]


@njit(cache=True)
def full_rudder(q, p, rudder_q, rudder_limit):
    """Usable rudder [rad] at dynamic pressure ``q`` [Pa]: limit, or the pedal-force schedule."""
    limit = p[P.DRMAX]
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


@njit(cache=True)
def rudder_command(reacted, q, p, rudder_q, rudder_limit):
    """Rudder the pilot commands [rad] (eq. 21); ``reacted`` is t > t_es + t_pd."""
    if not reacted:
        return p[P.DR0]
    return p[P.RSIGN] * full_rudder(q, p, rudder_q, rudder_limit)


@njit(cache=True)
def aileron_command(reacted, qSb, L_other, p):
    """Aileron the pilot commands [rad] (eq. 22): cancel the rolling moment ``L_other`` [N m].

    ``qSb`` is q S b [N m]; the command is clipped to the aileron limit.
    """
    if not reacted or qSb <= 0.0 or p[P.CLDA] == 0.0:
        return 0.0
    da = -L_other / (qSb * p[P.CLDA])
    return min(max(da, -p[P.DAMAX]), p[P.DAMAX])


@njit(cache=True)
def elevator_command(N_total, M_applied_0, M_de, p):
    """Elevator the pilot commands [rad] (eq. 23): the light nose-wheel load ``P.NNLOAD`` x N_total.

    ``N_total`` is the load on the wheels [N], ``M_applied_0`` the pitching moment with the
    elevator neutral [N m], ``M_de`` the pitching moment per radian of elevator [N m/rad].
    """
    return elevator_for_nose_load(p[P.NNLOAD] * N_total, N_total, M_applied_0, M_de, p)


@njit(cache=True)
def elevator_for_nose_load(N_n_target, N_total, M_applied_0, M_de, p):
    """Elevator [rad] (eq. 23) that holds the nose-wheel load at ``N_n_target`` [N], clipped.

    From the pitch balance of :func:`flighttest.ground.forces.gear_loads`:
    M_app_0 + M_de delta_e = (x_m + h mu) N_total - (x_m + x_n) N_n.
    """
    if M_de == 0.0:
        return 0.0
    needed = (p[P.XM] + p[P.H] * p[P.MU]) * N_total - (p[P.XM] + p[P.XN]) * N_n_target
    de = (needed - M_applied_0) / M_de
    return min(max(de, -p[P.DEMAX]), p[P.DEMAX])
