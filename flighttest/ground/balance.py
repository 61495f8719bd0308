"""Static balance-equation V_MCG (HUANG 2011 section 7, after its ref. [4]).

With the critical engine failed (windmilling), the others at maximum takeoff thrust and full
rudder away from the failed engine, the airplane runs straight (r = 0, no turn) when the side
force and the yawing moment balance; the aileron keeps the wings level (rolling moment zero).
V_MCG(balance) is the lowest airspeed at which a sideslip balances both.

``aero_thrust`` (the default, as ref. [4], an in-air method): aerodynamic and thrust forces only.
The side-force balance is taken in body axes, where the thrust has no component, as in straight
unaccelerated flight. Unknowns beta, aileron (linear) and V (thrust lapse makes it nonlinear).

``with_tires``: the wheels' side forces and their yaw moment enter too (all wheels slip at
beta_k, loads from the static balances of :func:`flighttest.ground.forces.gear_loads`). The tires
carry much of the side force, so beta_k is far smaller than in ``aero_thrust``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..atmosphere import tas_to_cas
from ..conditions import GroundConditions
from ..critical_engine import engines_to_evaluate
from ..results import BalanceResult
from .forces import engine_thrust, gear_loads
from .parameters import GroundModel, P, build_model
from .pilot import elevator_command, full_rudder

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["balance_vmcg", "balance_residual"]

_METHODS = ("aero_thrust", "with_tires")


def _thrust_moments(model: GroundModel, Va: float, q: float):
    """Sum of thrust [N] and its rolling, pitching and yawing moments [N m] (eq. 9), failed engine spooled down."""
    p = model.p
    T = np.array([engine_thrust(i, 1e9, Va, q, p) for i in range(model.engine_y.shape[0])])
    c, s = math.cos(p[P.PHIT]), math.sin(p[P.PHIT])
    return T.sum(), -np.sum(T * model.engine_y) * s, -np.sum(T * model.engine_lt) * c, -np.sum(T * model.engine_y) * c


def _solve_beta_aileron(p, delta_r, L_T, qSb):
    """beta, aileron [rad] from the body-axis side force and the rolling moment (linear 2x2)."""
    a = np.array([[p[P.CYB], p[P.CYDA]], [p[P.CLB], p[P.CLDA]]])
    rhs = np.array([-p[P.CYDR] * delta_r, -p[P.CLDR] * delta_r - L_T / qSb])
    return np.linalg.solve(a, rhs)


def balance_residual(model: GroundModel, Va: float, method: str = "aero_thrust"):
    """Yawing moment left over at airspeed ``Va`` [m/s] with full rudder, and the balancing beta_k.

    Returns
    -------
    residual, beta_k, delta_r : float
        ``residual`` [N m] is positive when the failed engine's yaw wins (the rudder cannot hold
        the airplane straight), negative when the rudder has margin; beta_k [rad]; rudder [rad].
    """
    p = model.p
    side = p[P.RSIGN]
    q = 0.5 * p[P.RHO] * Va * Va
    qS, qSb = q * p[P.S], q * p[P.S] * p[P.B]
    delta_r = side * full_rudder(q, p, model.rudder_q, model.rudder_limit)
    T_sum, L_T, M_T, N_T = _thrust_moments(model, Va, q)
    if method == "aero_thrust":
        beta, delta_a = _solve_beta_aileron(p, delta_r, L_T, qSb)
        N = qSb * (p[P.CNB] * beta + p[P.CNDR] * delta_r + p[P.CNDA] * delta_a) + N_T
        return side * N, beta, delta_r
    if method != "with_tires":
        raise ValueError(f"unknown balance method {method!r}; use one of {_METHODS}")

    qSc = qS * p[P.C]
    N_total = p[P.MASS] * p[P.G] - p[P.CL] * qS - T_sum * math.sin(p[P.PHIT])

    def forces(beta):
        # Wings level: the aileron cancels the aerodynamic and thrust rolling moment.
        delta_a = -(p[P.CLB] * beta + p[P.CLDR] * delta_r + L_T / qSb) / p[P.CLDA]
        delta_a = min(max(delta_a, -p[P.DAMAX]), p[P.DAMAX])
        L_A = qSb * (p[P.CLB] * beta + p[P.CLDR] * delta_r + p[P.CLDA] * delta_a)
        M_0, M_de = p[P.CM0] * qSc + M_T, p[P.CMDE] * qSc
        N_L, N_R, N_n, c_L, c_R, c_n = gear_loads(Va, beta, 0.0, N_total, L_A + L_T, M_0, M_de,
                                                  elevator_command(N_total, M_0, M_de, p), p, model.tire_slip,
                                                  model.tire_K)
        F_L, F_R, F_n = c_L * N_L, c_R * N_R, c_n * N_n
        Y = qS * (p[P.CYB] * beta + p[P.CYDR] * delta_r + p[P.CYDA] * delta_a) + F_L + F_R + F_n
        N = (qSb * (p[P.CNB] * beta + p[P.CNDR] * delta_r + p[P.CNDA] * delta_a) + N_T
             - p[P.XM] * (F_L + F_R) + p[P.XN] * F_n + p[P.YM] * p[P.MU] * (N_R - N_L))
        return Y, N

    from scipy.optimize import brentq  # on first use: scipy.optimize is a third of the import time

    bound = math.radians(30.0)
    if forces(-bound)[0] * forces(bound)[0] > 0:
        return math.inf, math.nan, delta_r
    beta = brentq(lambda b: forces(b)[0], -bound, bound, xtol=1e-12)
    return side * forces(beta)[1], beta, delta_r


def balance_vmcg(
    aircraft: Aircraft,
    conditions: GroundConditions,
    method: str = "aero_thrust",
    *,
    V_max: float = 150.0,
) -> BalanceResult:
    """V_MCG by the static balance equations.

    Parameters
    ----------
    aircraft : Aircraft
        Aircraft with ground-run data.
    conditions : GroundConditions
        Weight, CG and atmosphere (wind is not part of this static method); ``failed_engine`` as
        in :func:`flighttest.ground.find_vmcg` (``critical``: the higher V_MCG of the engines of
        :func:`flighttest.critical_engine.engines_to_evaluate`).
    method : {"aero_thrust", "with_tires"}
        Forces in the balance (see the module docstring).
    V_max : float
        Highest airspeed searched [m/s].

    Returns
    -------
    BalanceResult
        V_mcg (CAS [m/s]) and beta_k [rad] at the balance, or ``no_solution`` with a reason.
    """
    if method not in _METHODS:
        raise ValueError(f"unknown balance method {method!r}; use one of {_METHODS}")
    results = [_balance_one(build_model(aircraft, conditions, aircraft.engines[i].name), method, V_max)
               for i in engines_to_evaluate(aircraft.engines, conditions.failed_engine, conditions.crosswind)]
    ok = [r for r in results if r.status == "ok"]
    if len(ok) < len(results):
        return next(r for r in results if r.status != "ok")
    return max(ok, key=lambda r: r.V_mcg)


def _balance_one(model: GroundModel, method: str, V_max: float) -> BalanceResult:
    from scipy.optimize import brentq

    f = lambda V: balance_residual(model, V, method)[0]  # noqa: E731
    speeds = np.arange(2.0, V_max + 1e-9, 4.0)  # the residual is smooth: bracket coarsely, then brentq
    values = np.array([f(V) for V in speeds])
    crossing = np.nonzero((values[:-1] > 0) & (values[1:] <= 0))[0]
    if values[0] <= 0:
        V = speeds[0]
    elif crossing.size == 0:
        return BalanceResult(method, "no_solution", None, None, 0.0,
                             reason=f"full rudder cannot balance the yawing moment below {V_max:.0f} m/s")
    else:
        i = crossing[0]
        V = brentq(f, speeds[i], speeds[i + 1], xtol=1e-10)
    _, beta, delta_r = balance_residual(model, V, method)
    return BalanceResult(method, "ok", float(tas_to_cas(V, model.atmosphere)), float(beta), float(delta_r))
