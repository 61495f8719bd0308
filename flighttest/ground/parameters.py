"""The numeric ground-run model of one test point: an aircraft at a CG, weight and atmosphere.

:func:`build_model` turns an :class:`~flighttest.aircraft.model.Aircraft` and
:class:`~flighttest.core.conditions.GroundConditions` into :class:`GroundParameters` and
:class:`GroundTables`, the named floats and tables that the compiled equations of motion
(:mod:`flighttest.ground.model`) read.
Everything point-specific is resolved here once: arms from the test CG, moment coefficients
transferred to that CG, air density, thrust at the density ratio, wind components, the rudder
direction. Symbols are those of HUANG 2011 and ``docs/nomenclature.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Any, NamedTuple, get_type_hints

import numpy as np

from ..core.atmosphere import Atmosphere, cas_to_tas, isa
from ..core.conditions import GroundConditions
from ..core.constants import G0, V1_RECOGNITION_TIME
from ..core.critical_engine import engine_index
from ..core.technique import (AILERON_LAWS, ELEVATOR_LAWS, ENGINE_FAILURES, RECOVERY_GAINS, RECOVERY_LAWS, RUDDER_INPUTS,
                              technique, technique_problems)
from ..core.thrust import ground_run_thrust
from .packed import PackedTables, pack_tables

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["GroundParameters", "GroundTables", "GroundModel", "build_model", "NO_ENGINE"]

#: ``GroundParameters.failed_engine`` when all engines run.
NO_ENGINE = -1


class GroundParameters(NamedTuple):
    """Everything the compiled ground-run model reads, SI, for one test point and failed engine.

    A named tuple of floats, which numba passes to compiled functions as they are (fields by name,
    no lookup at run time). Moment coefficients are about the test CG; derivatives per radian.
    Replace fields with ``params._replace(name=value)``.
    """

    mass: float  #: m [kg]
    yaw_inertia: float  #: I_z about the CG [kg m^2]
    wing_area: float  #: S [m^2]
    span: float  #: b [m]
    mac: float  #: mean aerodynamic chord c [m]
    air_density: float  #: rho [kg/m^3]
    gravity: float  #: g [m/s^2]
    rolling_friction: float  #: mu [-]
    cg_height: float  #: z_cg, CG above the ground [m]
    main_gear_arm: float  #: x_m, main gear aft of the CG [m] (HUANG eq. 14)
    nose_gear_arm: float  #: x_n, nose gear forward of the CG [m]
    main_gear_half_track: float  #: y_m = y_mL = y_mR [m]
    C_L: float  #: lift coefficient in the ground-run attitude [-]
    C_D: float  #: drag coefficient [-]
    C_m_0: float  #: pitching moment, elevator neutral [-]
    C_m_de: float  #: per elevator [1/rad]
    C_Y_beta: float  #: side force per sideslip [1/rad]
    C_Y_dr: float  #: per rudder [1/rad]
    C_Y_da: float  #: per aileron [1/rad]
    C_n_beta: float  #: yawing moment per sideslip [1/rad]
    C_n_dr: float  #: per rudder [1/rad]
    C_n_da: float  #: per aileron [1/rad]
    C_n_r: float  #: per r b / (2 V_a) [1/rad]
    C_l_beta: float  #: rolling moment per sideslip [1/rad]
    C_l_dr: float  #: per rudder [1/rad]
    C_l_da: float  #: per aileron [1/rad]
    static_thrust: float  #: T_0, static thrust of one engine at this density [N]
    speed_lapse: float  #: k_1 of T_i0 = T_0 (1 + k_1 V_a + k_2 V_a^2) [s/m]
    speed_lapse_2: float  #: k_2 [s^2/m^2]
    #: cos and sin of phi_T, the thrust line nose up (eq. 7): taken once per point, not four times per
    #: RK4 step (the compiled derivative is called, and cannot hoist them out of the integrator's loop)
    cos_thrust_angle: float
    sin_thrust_angle: float
    spool_down_time_constant: float  #: T_p of eq. 25 [s]
    windmill_drag_coefficient: float  #: C_D,eng, windmilling drag of the failed engine on wing area [-]
    rudder_time_constant: float  #: T_r [s] (Fig. 3)
    aileron_time_constant: float  #: [s]
    elevator_time_constant: float  #: [s]
    rudder_limit: float  #: full rudder, magnitude [rad]
    aileron_limit: float  #: magnitude [rad]
    elevator_limit: float  #: magnitude [rad]
    nose_wheel_load: float  #: nose-wheel load the pilot holds, fraction of the load on the wheels [-]
    nose_wheel_fixed: bool  #: True: fixed along the body axis (delta_n = 0); False: castoring
    wind_x: float  #: wind velocity (where the air moves) along the runway [m/s]
    wind_y: float  #: wind velocity right of the runway [m/s]
    rudder_sign: float  #: +1: rudder trailing edge left after the reaction (right engine failed), -1 mirror, 0 none
    failed_engine: int  #: index of the failed engine, :data:`NO_ENGINE` for none
    rudder_trim: float  #: rudder held before the reaction (crosswind trim) [rad]
    rotation_speed_tas: float  #: V_R as true airspeed [m/s]
    # --- pilot technique and engine failure (issue 12; law indices into flighttest.core.technique's tuples) ---
    t_pd: float  #: pilot's reaction after the cut [s] (start of the ramp rudder)
    rudder_input: int  #: index into ``technique.RUDDER_INPUTS`` (0 step, 1 ramp)
    rudder_rate: float  #: rate of the ramp command [rad/s] (0 for a step)
    elevator_law: int  #: index into ``technique.ELEVATOR_LAWS`` (0 unload_nose_wheel, 1 fixed, 2 forward_stick)
    elevator_fixed: float  #: the pre-cut elevator the ``fixed`` law holds [rad] (set by the run)
    aileron_law: int  #: index into ``technique.AILERON_LAWS`` (0 wings_level, 1 neutral)
    engine_failure: int  #: index into ``technique.ENGINE_FAILURES`` (0 fuel_cut, 1 idle)
    idle_thrust: float  #: net idle thrust of the failed engine at this density [N] (``idle``)
    # --- the pilot from t1 on, the pedal force, the runway (issue 20) ---
    recovery_law: int  #: index into ``technique.RECOVERY_LAWS`` (0 track_centerline, 1 hold_full_rudder)
    aim_time: float  #: T_a, the pilot aims at the centerline V_k T_a ahead [s]
    track_time_constant: float  #: T_chi of the track loop [s]
    yaw_rate_time_constant: float  #: T_r of the yaw-rate loop [s]
    #: pedal force per rudder and dynamic pressure, gradient / q_ref [N/(rad Pa)]; 0: no pedal-force relation
    pedal_force_gradient: float
    pedal_force_limit: float  #: largest pedal force [N] (25.149(e): 667 N)
    #: F_lim q_ref / gradient [rad Pa]: the rudder the pedal-force limit allows is this over q (inf: no relation)
    pedal_limited_rudder: float
    runway_half_width: float  #: half the runway width [m]: a main wheel beyond it has left the runway


class GroundTables(NamedTuple):
    """The tables of the ground-run model (1-D float arrays): engines, tire, rudder schedule.

    The compiled model reads them packed into one array (:attr:`GroundModel.packed`,
    :mod:`flighttest.ground.packed`).
    """

    engine_lateral: np.ndarray  #: y_Ti, lateral position of each engine, right positive [m]
    engine_thrust_height: np.ndarray  #: l_T of eq. 9, height of each thrust line above the CG [m]
    tire_slip: np.ndarray  #: tire table slip angles [rad] (Fig. 2)
    tire_K: np.ndarray  #: tire table K [1/rad]
    rudder_schedule_q: np.ndarray  #: rudder-limit schedule, dynamic pressure [Pa] (empty: constant limit)
    rudder_schedule_limit: np.ndarray  #: rudder-limit schedule, limit [rad]
    #: available thrust of one engine against airspeed at this point (:mod:`flighttest.core.thrust`): n
    #: true airspeeds [m/s] ascending from 0, then the n thrusts [N] at them; empty: the polynomial of
    #: ``static_thrust``, ``speed_lapse*``
    thrust_table: np.ndarray
    thrust_scale: np.ndarray  #: factor on each engine's available thrust (engine's x the point's) [-]
    spool_time: np.ndarray  #: spool-down table, time since the cut [s] (empty: the time constant)
    spool_fraction: np.ndarray  #: spool-down table, remaining fraction of the transient [-]


_FLOATS = frozenset(name for name, kind in get_type_hints(GroundParameters).items() if kind is float)


@dataclass(frozen=True)
class GroundModel:
    """Numeric model of one ground run: the compiled model's parameters and what names them."""

    params: GroundParameters
    tables: GroundTables
    engine_names: tuple[str, ...]
    failed_engine: str | None  #: None: all engines running
    atmosphere: Atmosphere
    t_pd: float  #: pilot reaction delay [s]
    #: rudder pedal force relation (``aircraft.controls.pedal_force``), for the results; None: not given
    pedal_force: Any = None
    v1_recognition_time: float = V1_RECOGNITION_TIME  #: the 25.107(a)(2) interval of V1(MCG) [s]

    @cached_property
    def packed(self) -> PackedTables:
        """:attr:`tables` packed into one array, the form the compiled model reads."""
        return pack_tables(self.tables)

    def with_failed(self, engine: str | None, index: int | None) -> "GroundModel":
        """The same model with another failed engine (``None``: all engines running)."""
        params = self.params._replace(
            failed_engine=NO_ENGINE if index is None else index,
            rudder_sign=0.0 if index is None else float(np.sign(self.tables.engine_lateral[index])),
        )
        return GroundModel(params, self.tables, self.engine_names, engine, self.atmosphere, self.t_pd, self.pedal_force,
                           self.v1_recognition_time)


def _first(*values):
    """The first value that is not None (a point's override, then the aircraft's)."""
    return next(v for v in values if v is not None)


def build_model(aircraft: Aircraft, conditions: GroundConditions, failed_engine: str | None) -> GroundModel:
    """Resolve an aircraft at a test point into a :class:`GroundModel`.

    Parameters
    ----------
    aircraft : Aircraft
        Validated aircraft with ground-run data (``aircraft.missing_for("vmcg") == []``).
    conditions : GroundConditions
        Weight, CG, atmosphere, wind, options of the point.
    failed_engine : str or None
        Name of the engine that fails; ``None`` runs with all engines.
    """
    aircraft = aircraft.configured(conditions.configuration)
    missing = aircraft.missing_for("vmcg")
    if missing:
        raise ValueError(f"aircraft {aircraft.name!r} lacks data for V_MCG: {', '.join(missing)}")
    problems = technique_problems(aircraft, conditions)
    if problems:
        raise ValueError("; ".join(f"{key}: {message}" for key, message in problems))
    pilot = technique(aircraft, conditions)
    # the recovery gains: the aircraft file's pilot section, else the defaults
    gains = {k: getattr(aircraft.pilot, k) if aircraft.pilot else v for k, v in RECOVERY_GAINS.items()}
    g, gear, aero, prop, ctl = aircraft.geometry, aircraft.gear, aircraft.aerodynamics, aircraft.propulsion, aircraft.controls
    ga = aero.ground_run
    atm = isa(conditions.altitude, conditions.delta_isa)
    x_cg = g.cg_station(conditions.cg)
    x_ref = g.cg_station(aero.reference_cg)
    # Moment transfer from the reference CG to the test CG (stations aft positive):
    # N_cg = N_ref + (x_cg - x_ref) Y  =>  C_n,cg = C_n,ref + C_Y (x_cg - x_ref) / b, and
    # M_cg = M_ref + (x_cg - x_ref) L  =>  C_m,cg = C_m,ref + C_L (x_cg - x_ref) / c.
    dxb = (x_cg - x_ref) / g.span
    dxc = (x_cg - x_ref) / g.mac
    schedule = ctl.rudder_schedule
    nose = conditions.nose_wheel or gear.nose_wheel
    v_r = (aircraft.takeoff.rotation_speed_at(conditions.mass, conditions.altitude) if conditions.rotation_speed is None
           else conditions.rotation_speed)
    thrust = ground_run_thrust(prop, atm, conditions.altitude, v_r, conditions.wind_speed)
    values = dict(
        mass=conditions.mass,
        yaw_inertia=aircraft.mass.yaw_inertia_at(conditions.mass),
        wing_area=g.wing_area,
        span=g.span,
        mac=g.mac,
        air_density=atm.density,
        gravity=G0,
        rolling_friction=gear.rolling_friction if conditions.rolling_friction is None else conditions.rolling_friction,
        cg_height=g.cg_height,
        main_gear_arm=gear.main_station - x_cg,
        nose_gear_arm=x_cg - gear.nose_station,
        main_gear_half_track=0.5 * gear.main_track,
        C_L=ga.C_L,
        C_D=ga.C_D,
        C_m_0=ga.C_m_0 + ga.C_L * dxc,
        C_m_de=ga.C_m_de,
        C_Y_beta=ga.C_Y_beta,
        C_Y_dr=ga.C_Y_dr,
        C_Y_da=ga.C_Y_da,
        C_n_beta=ga.C_n_beta + ga.C_Y_beta * dxb,
        C_n_dr=ga.C_n_dr + ga.C_Y_dr * dxb,
        C_n_da=ga.C_n_da + ga.C_Y_da * dxb,
        C_n_r=ga.C_n_r,
        C_l_beta=ga.C_l_beta,
        C_l_dr=ga.C_l_dr,
        C_l_da=ga.C_l_da,
        static_thrust=thrust.static_thrust,
        speed_lapse=thrust.speed_lapse,
        speed_lapse_2=thrust.speed_lapse_2,
        cos_thrust_angle=math.cos(prop.installation_angle),
        sin_thrust_angle=math.sin(prop.installation_angle),
        spool_down_time_constant=_first(conditions.spool_down_time_constant, prop.spool_down_time_constant,
                                        0.0),  # 0: unused, the table applies
        windmill_drag_coefficient=prop.windmill_coefficient(g.wing_area),
        rudder_time_constant=_first(conditions.rudder_time_constant, ctl.rudder_time_constant),
        aileron_time_constant=ctl.aileron_time_constant,
        elevator_time_constant=ctl.elevator_time_constant,
        rudder_limit=ctl.rudder_limit,
        aileron_limit=ctl.aileron_limit,
        elevator_limit=ctl.elevator_limit,
        nose_wheel_load=aircraft.takeoff.nose_wheel_load,
        nose_wheel_fixed=nose == "fixed",
        # Wind blowing from `wind_from` (0 = headwind): the air moves toward -(cos, sin) of it.
        wind_x=-conditions.wind_speed * np.cos(conditions.wind_from),
        wind_y=-conditions.wind_speed * np.sin(conditions.wind_from),
        rudder_sign=0.0,
        failed_engine=NO_ENGINE,
        rudder_trim=0.0,
        rotation_speed_tas=cas_to_tas(v_r, atm),
        t_pd=conditions.t_pd,
        rudder_input=RUDDER_INPUTS.index(pilot.rudder_input),
        rudder_rate=pilot.rudder_rate if pilot.rudder_input == "ramp" else 0.0,
        elevator_law=ELEVATOR_LAWS.index(pilot.elevator_law),
        elevator_fixed=0.0,
        aileron_law=AILERON_LAWS.index(pilot.aileron_law),
        engine_failure=ENGINE_FAILURES.index(conditions.engine_failure),
        # idle thrust ~ density ratio, constant with airspeed (aircraft.Propulsion.idle_thrust)
        idle_thrust=(prop.idle_thrust or 0.0) * atm.density_ratio,
        recovery_law=RECOVERY_LAWS.index(pilot.recovery_law),
        **gains,
        pedal_force_gradient=0.0 if ctl.pedal_force is None else ctl.pedal_force.gradient / ctl.pedal_force.dynamic_pressure,
        pedal_force_limit=conditions.pedal_force_limit,
        pedal_limited_rudder=(np.inf if ctl.pedal_force is None else
                              conditions.pedal_force_limit * ctl.pedal_force.dynamic_pressure / ctl.pedal_force.gradient),
        runway_half_width=0.5 * conditions.runway_width,
    )
    # Plain floats throughout (an int or numpy scalar would be a new type to numba: a recompile).
    params = GroundParameters(**{k: float(v) if k in _FLOATS else v for k, v in values.items()})
    tables = GroundTables(
        engine_lateral=np.array([e.lateral for e in aircraft.engines], dtype=float),
        engine_thrust_height=np.array([e.height - g.cg_height for e in aircraft.engines], dtype=float),
        tire_slip=np.asarray(gear.tire.slip, dtype=float),
        # the runway's friction factor scales the side-force curve (docs/method.md, runway state)
        tire_K=np.asarray(gear.tire.K, dtype=float) * conditions.runway_friction_factor,
        rudder_schedule_q=np.asarray(schedule.dynamic_pressure if schedule else [], dtype=float),
        rudder_schedule_limit=np.asarray(schedule.limit if schedule else [], dtype=float),
        thrust_table=np.concatenate([thrust.table_tas, thrust.table_thrust]).astype(float),
        thrust_scale=np.array([e.thrust_scale * conditions.thrust_scale for e in aircraft.engines], dtype=float),
        spool_time=np.asarray(prop.spool_down.time if prop.spool_down else [], dtype=float),
        spool_fraction=np.asarray(prop.spool_down.thrust_fraction if prop.spool_down else [], dtype=float),
    )
    model = GroundModel(params=params, tables=tables, engine_names=tuple(e.name for e in aircraft.engines),
                        failed_engine=None, atmosphere=atm, t_pd=conditions.t_pd, pedal_force=ctl.pedal_force,
                        v1_recognition_time=conditions.v1_recognition_time)
    index = None if failed_engine is None else engine_index(aircraft.engines, failed_engine)
    return model.with_failed(failed_engine, index)
