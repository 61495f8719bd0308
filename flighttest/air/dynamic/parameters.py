"""The numeric air model of one V_MCA point at one speed: the named floats and tables the compiled model reads.

:func:`build_air_model` resolves an :class:`~flighttest.aircraft.Aircraft` and
:class:`~flighttest.conditions.AirConditions` once per point (inertias at the point's mass, air,
thrust law, pilot gains); :meth:`AirModel.at_speed` adds what depends on the speed: true airspeed,
the steady climb's angle of attack and pitch attitude (:mod:`flighttest.air.climb`), and the
all-engines trim before the cut. Field names shared with the ground model's parameters are those its
compiled engine thrust and rudder limit read (:func:`flighttest.ground.forces.engine_thrust`,
:func:`flighttest.ground.pilot.full_rudder`), which the air model inlines: one engine law, one
spool-down law, one rudder limit.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, NamedTuple, get_type_hints

import numpy as np

from ...core.atmosphere import Atmosphere, cas_to_tas, isa
from ...core.conditions import AirConditions
from ...core.constants import G0
from ...core.critical_engine import engine_for_single_case
from ...core.technique import AIR_PILOT_DEFAULTS, ENGINE_FAILURES
from ...core.thrust import point_thrust
from ...ground.packed import PackedTables, pack_tables
from ..climb import climb_attitude

if TYPE_CHECKING:
    from ...aircraft.model import Aircraft

__all__ = ["AirParameters", "AirTables", "AirModel", "build_air_model", "steady_controls", "SIDESLIP_DEPARTURE",
           "NO_ENGINE"]

#: Sideslip beyond which a run departs when the aircraft states no ``sideslip_limit`` [rad]: 30 deg,
#: beyond any linear lateral data of a transport (fin stall near 15-25 deg).
SIDESLIP_DEPARTURE = np.radians(30.0)
#: ``AirParameters.failed_engine`` when all engines run.
NO_ENGINE = -1


class AirParameters(NamedTuple):
    """Everything the compiled air model reads, SI, body axes x forward, y right, z down; derivatives per rad."""

    mass: float  #: m [kg]
    roll_inertia: float  #: I_x [kg m^2]
    yaw_inertia: float  #: I_z [kg m^2]
    product_of_inertia_xz: float  #: I_xz [kg m^2]
    wing_area: float  #: S [m^2]
    span: float  #: b [m]
    air_density: float  #: rho [kg/m^3]
    gravity: float  #: g [m/s^2]
    V: float  #: true airspeed, held [m/s]
    alpha: float  #: angle of attack, held [rad]
    theta: float  #: pitch attitude, held [rad]
    C_Y_beta: float  #: as the file gives it (body or wind axes) [1/rad]
    C_Y_da: float
    C_Y_dr: float
    C_Y_p: float
    C_Y_r: float
    side_force_wind: bool  #: C_Y_* in wind axes: body-y force C_Y cos(beta) - C_D sin(beta)
    C_D: float  #: drag coefficient (wind-axis side force only) [-]
    C_n_beta: float
    C_n_da: float
    C_n_dr: float
    C_n_p: float
    C_n_r: float
    C_l_beta: float
    C_l_da: float
    C_l_dr: float
    C_l_p: float
    C_l_r: float
    # the engines, named as flighttest.ground.forces.engine_thrust reads them
    static_thrust: float  #: polynomial law: T_0 at this air [N]
    speed_lapse: float  #: [s/m]
    speed_lapse_2: float  #: [s^2/m^2]
    thrust_angle: float  #: thrust line nose up [rad]
    spool_down_time_constant: float  #: T_p [s] (0: the table applies)
    windmill_drag_coefficient: float  #: C_D,eng [-]
    engine_failure: int  #: index into ``technique.ENGINE_FAILURES``
    idle_thrust: float  #: net idle thrust at this air [N]
    failed_engine: int  #: index, :data:`NO_ENGINE` for none
    failed_side: float  #: +1 the failed engine is right of the plane of symmetry, -1 left
    # controls and pilot
    rudder_limit: float  #: magnitude [rad] (with the schedule: flighttest.ground.pilot.full_rudder)
    #: F_limit q_ref / gradient of ``controls.pedal_force`` [rad Pa]: the rudder the pedal-force limit allows is
    #: this over q (infinite without a pedal-force relation)
    pedal_limited_rudder: float
    #: gradient / q_ref of ``controls.pedal_force`` [N/(rad Pa)] (0: none) and the force limit [N], read by the
    #: shared full-rudder law (:func:`flighttest.ground.pilot.full_rudder`)
    pedal_force_gradient: float
    pedal_force_limit: float
    aileron_limit: float  #: magnitude [rad]
    rudder_time_constant: float  #: [s]
    aileron_time_constant: float  #: [s]
    rudder_trim: float  #: rudder of the all-engines trim, held until the reaction [rad]
    aileron_trim: float  #: [rad]
    bank_target: float  #: bank the pilot holds, signed, right wing down positive [rad]
    heading_frequency: float  #: omega_h [rad/s]
    heading_damping: float  #: zeta_h [-]
    heading_integral_time: float  #: T_i [s]
    bank_frequency: float  #: omega_b [rad/s]
    bank_damping: float  #: zeta_b [-]
    t_pd: float  #: reaction delay [s]
    #: time since the cut at the start of the integration [s]: 0 for a sudden failure; large for the roll check
    #: of 25.149(h)(3), which starts from the settled engine-out flight
    failure_time: float
    #: the pilot's law: False the recovery of a sudden failure; True the roll check (full aileron toward the live
    #: engine from the start, rudder held)
    roll_check: bool
    sideslip_limit: float  #: |beta| beyond which the run departs [rad]
    bank_safe_limit: float  #: |phi| beyond which the attitude is dangerous [rad]
    heading_limit: float  #: |psi| beyond which the heading change fails 25.149(d) [rad]


class AirTables(NamedTuple):
    """The tables of the air model (1-D float arrays), named as the ground model's; the compiled model reads
    them packed (:attr:`AirModel.packed`)."""

    engine_lateral: np.ndarray  #: y of each engine, right positive [m]
    thrust_table: np.ndarray  #: n TAS [m/s] then n thrusts [N] of one engine; empty: the polynomial
    thrust_scale: np.ndarray  #: factor on each engine's available thrust (engine's x the point's) [-]
    spool_time: np.ndarray  #: spool-down table, time since the cut [s] (empty: the time constant)
    spool_fraction: np.ndarray  #: spool-down table, remaining fraction [-]
    rudder_schedule_q: np.ndarray  #: rudder-limit schedule, dynamic pressure [Pa] (empty: the limit)
    rudder_schedule_limit: np.ndarray  #: rudder-limit schedule, limit [rad]


_FLOATS = frozenset(name for name, kind in get_type_hints(AirParameters).items() if kind is float)


@dataclass(frozen=True)
class AirModel:
    """The numeric model of one V_MCA point (speed-independent part) and what names it."""

    params: AirParameters
    tables: AirTables
    engine_names: tuple[str, ...]
    failed_engine: str
    atmosphere: Atmosphere
    thrust: Any  #: available thrust of one engine against TAS (:class:`flighttest.thrust.PointThrust`)
    C_L_0: float
    C_L_alpha: float
    C_L_max: float
    climb_C_D: float  #: drag coefficient of the climb [-]
    pitch_attitude: float | None  #: the point's theta [rad]; None: the steady climb's
    rudder_limit_at: Any  #: usable rudder [rad] against q [Pa] (``controls.rudder_limit_at``)
    pedal_force: Any = None  #: ``controls.pedal_force`` or None

    @cached_property
    def packed(self) -> PackedTables:
        """:attr:`tables` packed into one array, the form the compiled model reads (:mod:`flighttest.ground.packed`)."""
        return pack_tables(self.tables)

    def at_speed(self, V_cas: float) -> AirParameters:
        """The parameters at calibrated airspeed ``V_cas`` [m/s]: TAS, the climb's alpha and theta, the trim."""
        p, t = self.params, self.tables
        V = float(cas_to_tas(V_cas, self.atmosphere))
        qS = 0.5 * p.air_density * V * V * p.wing_area
        thrust = float(self.thrust(V)) * t.thrust_scale  # all engines, before the cut
        live = np.arange(thrust.size) != p.failed_engine
        W = p.mass * p.gravity
        # the climb after the failure (the flight the recovery settles into; flighttest.air.climb)
        gamma, alpha, theta = climb_attitude(V, W, float(thrust[live].sum()), p.air_density, p.wing_area,
                                             self.climb_C_D, p.windmill_drag_coefficient, self.C_L_0, self.C_L_alpha,
                                             self.C_L_max)
        if self.pitch_attitude is not None:
            theta = self.pitch_attitude
        # all-engines trim, wings level, r = p = 0: side force, yawing and rolling moment zero
        N_T = -float(np.sum(thrust * t.engine_lateral)) * np.cos(p.thrust_angle)
        L_T = -float(np.sum(thrust * t.engine_lateral)) * np.sin(p.thrust_angle)
        C_Y_beta = p.C_Y_beta - p.C_D if p.side_force_wind else p.C_Y_beta
        A = np.array([[C_Y_beta, p.C_Y_da, p.C_Y_dr], [p.C_n_beta, p.C_n_da, p.C_n_dr], [p.C_l_beta, p.C_l_da, p.C_l_dr]])
        rhs = np.array([0.0, -N_T / (qS * p.span), -L_T / (qS * p.span)])
        beta0, da0, dr0 = np.linalg.solve(A, rhs)
        return p._replace(V=V, alpha=float(alpha), theta=float(theta), rudder_trim=float(dr0), aileron_trim=float(da0)), \
            float(beta0)


def steady_controls(model: AirModel, params: AirParameters, thrust: np.ndarray) -> tuple[float, float, float]:
    """(beta, aileron, rudder) [rad] of straight steady flight at the pilot's bank with ``thrust`` [N] per engine.

    The balance the run settles into (the static balance of :mod:`flighttest.air.equations` at this speed, bank
    and pitch attitude, with the wind-axis side force linearised): side force, rolling and yawing moment zero,
    p = r = 0.
    """
    p, t = params, model.tables
    qS = 0.5 * p.air_density * p.V * p.V * p.wing_area
    N_T = -float(np.sum(thrust * t.engine_lateral)) * np.cos(p.thrust_angle)
    L_T = -float(np.sum(thrust * t.engine_lateral)) * np.sin(p.thrust_angle)
    C_Y_beta = p.C_Y_beta - p.C_D if p.side_force_wind else p.C_Y_beta
    A = np.array([[C_Y_beta, p.C_Y_da, p.C_Y_dr], [p.C_n_beta, p.C_n_da, p.C_n_dr], [p.C_l_beta, p.C_l_da, p.C_l_dr]])
    rhs = np.array([-p.mass * p.gravity * np.sin(p.bank_target) * np.cos(p.theta) / qS, -N_T / (qS * p.span),
                    -L_T / (qS * p.span)])
    beta, da, dr = np.linalg.solve(A, rhs)
    return float(beta), float(da), float(dr)


def build_air_model(aircraft: Aircraft, conditions: AirConditions, bank_target: float) -> AirModel:
    """Resolve an aircraft at a V_MCA point into an :class:`AirModel`.

    Parameters
    ----------
    aircraft : Aircraft
        With the simulated V_MCA's data (``aircraft.missing_for("vmca_dynamic") == []``).
    conditions : AirConditions
        The point; its ``failed_engine`` (``critical``: :func:`flighttest.critical_engine.engine_for_single_case`).
    bank_target : float
        Bank the pilot holds toward the live engine, magnitude [rad] (the static balance's, at most
        ``conditions.bank_limit``).
    """
    aircraft = aircraft.configured(conditions.configuration)
    missing = aircraft.missing_for("vmca_dynamic")
    if missing:
        raise ValueError(f"aircraft {aircraft.name!r} lacks data for the simulated V_MCA: {', '.join(missing)}")
    if conditions.engine_failure not in ENGINE_FAILURES:
        raise ValueError(f"engine_failure: expected one of {', '.join(ENGINE_FAILURES)}, found {conditions.engine_failure!r}")
    prop, ctl, air, g, mass = (aircraft.propulsion, aircraft.controls, aircraft.aerodynamics.air, aircraft.geometry,
                               aircraft.mass)
    if conditions.engine_failure == "idle" and prop.idle_thrust is None:
        raise ValueError("engine_failure idle needs propulsion.idle_thrust in the aircraft file")
    index = engine_for_single_case(aircraft.engines, conditions.failed_engine)
    side = float(np.sign(aircraft.engines[index].lateral))
    atm = isa(conditions.altitude, conditions.delta_isa)
    thrust = point_thrust(prop, atm, conditions.altitude)
    gains = dict(AIR_PILOT_DEFAULTS) if aircraft.pilot is None else {k: getattr(aircraft.pilot.air, k)
                                                                      for k in AIR_PILOT_DEFAULTS}
    schedule = ctl.rudder_schedule
    values = dict(
        mass=conditions.mass, roll_inertia=mass.roll_inertia_at(conditions.mass),
        yaw_inertia=mass.yaw_inertia_at(conditions.mass),
        product_of_inertia_xz=mass.product_of_inertia_xz_at(conditions.mass),
        wing_area=g.wing_area, span=g.span, air_density=atm.density, gravity=G0, V=0.0, alpha=0.0, theta=0.0,
        C_Y_beta=air.C_Y_beta, C_Y_da=air.C_Y_da, C_Y_dr=air.C_Y_dr, C_Y_p=air.C_Y_p, C_Y_r=air.C_Y_r,
        side_force_wind=air.side_force_axes == "wind", C_D=air.C_D,
        C_n_beta=air.C_n_beta, C_n_da=air.C_n_da, C_n_dr=air.C_n_dr, C_n_p=air.C_n_p, C_n_r=air.C_n_r,
        C_l_beta=air.C_l_beta, C_l_da=air.C_l_da, C_l_dr=air.C_l_dr, C_l_p=air.C_l_p, C_l_r=air.C_l_r,
        static_thrust=thrust.static_thrust, speed_lapse=thrust.speed_lapse, speed_lapse_2=thrust.speed_lapse_2,
        thrust_angle=prop.installation_angle,
        spool_down_time_constant=prop.spool_down_time_constant or 0.0,
        windmill_drag_coefficient=prop.windmill_coefficient(g.wing_area),
        engine_failure=ENGINE_FAILURES.index(conditions.engine_failure),
        idle_thrust=(prop.idle_thrust or 0.0) * atm.density_ratio,
        failed_engine=index, failed_side=side,
        rudder_limit=ctl.rudder_limit, aileron_limit=ctl.aileron_limit,
        pedal_limited_rudder=(np.inf if ctl.pedal_force is None else
                              conditions.pedal_force_limit * ctl.pedal_force.dynamic_pressure / ctl.pedal_force.gradient),
        pedal_force_gradient=0.0 if ctl.pedal_force is None else ctl.pedal_force.gradient / ctl.pedal_force.dynamic_pressure,
        pedal_force_limit=conditions.pedal_force_limit,
        rudder_time_constant=ctl.rudder_time_constant, aileron_time_constant=ctl.aileron_time_constant,
        rudder_trim=0.0, aileron_trim=0.0, bank_target=-side * bank_target,  # toward the live engine
        **gains, t_pd=conditions.t_pd, failure_time=0.0, roll_check=False,
        sideslip_limit=air.sideslip_limit if air.sideslip_limit is not None else SIDESLIP_DEPARTURE,
        bank_safe_limit=conditions.bank_safe_limit, heading_limit=conditions.heading_limit,
    )
    # plain floats (an int or numpy scalar would be a new type to numba: a recompile)
    params = AirParameters(**{k: float(v) if k in _FLOATS else v for k, v in values.items()})
    tables = AirTables(
        engine_lateral=np.array([e.lateral for e in aircraft.engines], dtype=float),
        thrust_table=np.concatenate([thrust.table_tas, thrust.table_thrust]).astype(float),
        thrust_scale=np.array([e.thrust_scale * conditions.thrust_scale for e in aircraft.engines], dtype=float),
        spool_time=np.asarray(prop.spool_down.time if prop.spool_down else [], dtype=float),
        spool_fraction=np.asarray(prop.spool_down.thrust_fraction if prop.spool_down else [], dtype=float),
        rudder_schedule_q=np.asarray(schedule.dynamic_pressure if schedule else [], dtype=float),
        rudder_schedule_limit=np.asarray(schedule.limit if schedule else [], dtype=float),
    )
    return AirModel(params, tables, tuple(e.name for e in aircraft.engines), aircraft.engines[index].name, atm,
                    thrust, air.C_L_0, air.C_L_alpha, air.C_L_max, air.C_D, conditions.pitch_attitude,
                    ctl.rudder_limit_at, ctl.pedal_force)
