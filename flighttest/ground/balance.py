"""Static balance-equation V_MCG (HUANG 2011 section 7, after its ref. [4]).

With the critical engine failed (windmilling after a fuel cut, at idle after a throttle chop), the others at maximum takeoff thrust and full
rudder away from the failed engine, the airplane runs straight (r = 0, no turn) when the side
force and the yawing moment balance; the aileron keeps the wings level (rolling moment zero).
V_MCG(balance) is the lowest airspeed at which a sideslip balances both. The forces and moments
are those of the simulation (:func:`flighttest.ground.forces.forces_and_moments`), taken in a
straight run without wind (r = 0, path along the airflow) with the failed engine spooled down to
the same end state as the dynamic run, at the point's thrust scale. The pilot's aileron and elevator
of ``with_tires`` follow the point's laws (:mod:`flighttest.ground.pilot`).

Three variants, named for what they balance (:data:`METHODS`, campaign key ``balance_method``):

``aero_thrust`` — the **in-air body-axis balance** (the default, as ref. [4]): aerodynamic and
thrust forces only, the side force balanced along the body y axis, where the thrust has no
component, as in straight unaccelerated flight. Unknowns beta, aileron (linear) and V (thrust
lapse makes it nonlinear).

``with_tires`` — the **ground-run body-axis balance**: the wheels' side forces and their yaw
moment enter too (all wheels slip at beta_k, loads from the static balances of
:func:`flighttest.ground.forces.gear_loads`), the side force still balanced along body y (the
aerodynamic side force of eq. 2 and the tires', as ref. [4] writes it). The tires carry much of
the side force, so beta_k is far smaller than in ``aero_thrust``.

``path_axis`` — the **ground-run path-axis balance**: the same forces, balanced normal to the
path, as a straight ground run requires (no turn: no force across the path): with the body forces
F_x, F_y (eq. 1 before L_kb) and the path at beta_k from the body x axis,
-F_x sin(beta_k) + F_y cos(beta_k) = 0. Thrust, rolling friction and the drag's body-y part now
enter: the live engines' thrust T cos(phi_T) pushes across the path by -T cos(phi_T) sin(beta_k).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..core.atmosphere import tas_to_cas
from ..core.conditions import GroundConditions
from ..core.critical_engine import engines_to_evaluate, most_adverse
from ..core.results import BalanceResult
from .forces import forces_and_moments, thrust_loads
from .parameters import GroundModel, GroundParameters, build_model
from .pilot import FIXED, NEUTRAL_AILERON, UNLOAD_NOSE_WHEEL, aileron_command, elevator_command, full_rudder

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["balance_vmcg", "balance_residual", "METHODS", "METHOD_NAMES"]

#: The balance variants (module docstring).
METHODS = ("aero_thrust", "with_tires", "path_axis")
#: What each variant is, in words (the report's).
METHOD_NAMES = {"aero_thrust": "in-air body-axis balance (aerodynamics and thrust)",
                "with_tires": "ground-run body-axis balance (aerodynamics, thrust and tires)",
                "path_axis": "ground-run path-axis balance (aerodynamics, thrust and tires, normal to the path)"}


#: Time since the cut at which the balance takes the thrust [s]: the failed engine has spooled
#: down to the end state of the dynamic run (eq. 25 as t -> infinity): windmilling drag for
#: ``engine_failure: fuel_cut``, idle thrust for ``idle`` (:func:`flighttest.ground.forces.engine_thrust`).
_SPOOLED_DOWN = math.inf


def _solve_beta_aileron(params: GroundParameters, delta_r: float, L_T: float, qSb: float):
    """beta, aileron [rad] from the body-axis side force and the rolling moment (linear 2x2); with the
    ``neutral`` aileron law, beta from the side force alone and no aileron."""
    if params.aileron_law == NEUTRAL_AILERON:
        return -(params.C_Y_dr * delta_r) / params.C_Y_beta, 0.0
    a = np.array([[params.C_Y_beta, params.C_Y_da], [params.C_l_beta, params.C_l_da]])
    rhs = np.array([-params.C_Y_dr * delta_r, -params.C_l_dr * delta_r - L_T / qSb])
    return np.linalg.solve(a, rhs)


def balance_residual(model: GroundModel, V_a: float, method: str = "aero_thrust"):
    """Yawing moment left over at airspeed ``V_a`` [m/s] with full rudder, and the balancing beta_k.

    Returns
    -------
    residual, beta_k, delta_r : float
        ``residual`` [N m] is positive when the failed engine's yaw wins (the rudder cannot hold
        the airplane straight), negative when the rudder has margin; beta_k [rad]; rudder [rad].
    """
    params = model.params
    if params.elevator_law == FIXED:
        # the elevator held from before the cut: in a static balance, what holds the nose load at this speed
        params = params._replace(elevator_law=UNLOAD_NOSE_WHEEL)
    side = params.rudder_sign
    q = 0.5 * params.air_density * V_a * V_a
    qSb = q * params.wing_area * params.span
    tables = model.packed
    delta_r = side * full_rudder(q, params, tables)
    thrust = np.zeros(len(model.engine_names))

    def loads(beta, delta_a, delta_e, on_wheels):
        # Straight run, no wind: r = 0, the path along the airflow (V_k = V_a, beta_k = beta).
        return forces_and_moments(_SPOOLED_DOWN, V_a, beta, 0.0, V_a, beta, delta_r, delta_a, delta_e, params,
                                  tables, on_wheels, thrust)

    if method == "aero_thrust":
        L_T = thrust_loads(_SPOOLED_DOWN, V_a, q, params, tables, thrust)[1]
        beta, delta_a = _solve_beta_aileron(params, delta_r, L_T, qSb)
        return side * loads(beta, delta_a, 0.0, False).N, beta, delta_r
    if method not in METHODS:
        raise ValueError(f"unknown balance method {method!r}; use one of {METHODS}")

    def forces(beta):
        # The pilot's aileron keeps the wings level, his elevator the nose wheel lightly loaded (eqs 22-23).
        off = loads(beta, 0.0, 0.0, False)
        delta_a = aileron_command(True, qSb, off.L_without_aileron, params)
        on = loads(beta, delta_a, elevator_command(off.wheel_load, off.M_0, off.M_de, params), True)
        if method == "path_axis":  # every force, normal to the path at beta_k from body x
            return -on.F_x * math.sin(beta) + on.F_y * math.cos(beta), on.N
        # ref. [4]'s side force, body axes: the aerodynamic side force (eq. 2) and the tires'
        return on.side_force + on.F_y_wheels, on.N

    from scipy.optimize import brentq  # on first use: scipy.optimize is a third of the import time

    bound = math.radians(30.0)
    if forces(-bound)[0] * forces(bound)[0] > 0:
        return math.inf, math.nan, delta_r
    beta = brentq(lambda b: forces(b)[0], -bound, bound, xtol=1e-12)
    return side * forces(beta)[1], beta, delta_r


def balance_vmcg(
    aircraft: Aircraft,
    conditions: GroundConditions,
    method: str | None = None,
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
        :func:`flighttest.core.critical_engine.engines_to_evaluate`).
    method : {"aero_thrust", "with_tires", "path_axis"}
        What is balanced, and along which axis (see the module docstring); ``conditions.balance_method``
        when None.
    V_max : float
        Highest airspeed searched [m/s].

    Returns
    -------
    BalanceResult
        V_mcg (CAS [m/s]) and beta_k [rad] at the balance, or ``no_solution`` with a reason.
    """
    method = conditions.balance_method if method is None else method
    if method not in METHODS:
        raise ValueError(f"unknown balance method {method!r}; use one of {METHODS}")
    results = [_balance_one(build_model(aircraft, conditions, aircraft.engines[i].name), method, V_max)
               for i in engines_to_evaluate(aircraft.engines, conditions.failed_engine, conditions.crosswind)]
    return most_adverse(results, lambda r: r.V_mcg)


def _balance_one(model: GroundModel, method: str, V_max: float) -> BalanceResult:
    from scipy.optimize import brentq

    f = lambda V_a: balance_residual(model, V_a, method)[0]  # noqa: E731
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
