"""The numeric ground-run model of one test point: an aircraft at a CG, weight and atmosphere.

:func:`build_model` turns an :class:`~flighttest.aircraft.Aircraft` and
:class:`~flighttest.conditions.GroundConditions` into flat float arrays that the compiled
equations of motion (:mod:`flighttest.ground.model`) read by index. Everything point-specific is
resolved here once: arms from the test CG, moment coefficients transferred to that CG, air density,
thrust at the density ratio, wind components, the rudder direction.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import TYPE_CHECKING

import numpy as np

from ..atmosphere import Atmosphere, cas_to_tas, isa
from ..conditions import GroundConditions
from ..constants import G0
from ..critical_engine import engine_index

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["GroundModel", "build_model", "P"]


class P(IntEnum):
    """Indices into the parameter vector (all SI)."""

    MASS = 0  # m [kg]
    IZ = 1  # I_z [kg m^2]
    S = 2  # wing area [m^2]
    B = 3  # span [m]
    C = 4  # MAC [m]
    RHO = 5  # air density [kg/m^3]
    G = 6  # gravity [m/s^2]
    MU = 7  # rolling friction [-]
    H = 8  # CG height above ground z_cg [m]
    XM = 9  # main gear aft of the CG, x_m [m] (HUANG eq. 14)
    XN = 10  # nose gear forward of the CG, x_n [m]
    YM = 11  # half main-gear track y_mL = y_mR [m]
    CL = 12
    CD = 13
    CM0 = 14  # about the test CG
    CMDE = 15
    CYB = 16
    CYDR = 17
    CYDA = 18
    CNB = 19  # about the test CG
    CNDR = 20  # about the test CG
    CNDA = 21
    CNR = 22
    CLB = 23
    CLDR = 24
    CLDA = 25
    T0 = 26  # static thrust of one engine at this density [N]
    K1 = 27  # thrust speed lapse [s/m]
    K2 = 28  # [s^2/m^2]
    PHIT = 29  # installation angle phi_T [rad]
    TP = 30  # engine spool-down time constant T_p [s]
    CDWM = 31  # windmilling drag coefficient of the failed engine [-]
    TR = 32  # rudder time constant T_r [s]
    TA = 33  # aileron time constant [s]
    DRMAX = 34  # rudder limit [rad]
    DAMAX = 35  # aileron limit [rad]
    DEMAX = 36  # elevator limit [rad]
    NNLOAD = 37  # nose-wheel load the pilot holds, fraction of the load on the wheels [-]
    NOSE_FIXED = 38  # 1: nose wheel fixed along the body axis, 0: castoring
    WX = 39  # wind velocity (direction the air moves), along the runway [m/s]
    WY = 40  # wind velocity, right of the runway [m/s]
    RSIGN = 41  # +1: rudder trailing edge left after the reaction (right engine failed), -1 mirror
    FAILED = 42  # index of the failed engine, -1 for none
    DR0 = 43  # rudder held before the reaction (crosswind trim) [rad]
    VR = 44  # rotation speed as true airspeed [m/s]
    TE = 45  # elevator time constant [s]


@dataclass(frozen=True)
class GroundModel:
    """Numeric model of one ground run (flat arrays for the compiled equations)."""

    p: np.ndarray  #: parameter vector, indexed by :class:`P`
    engine_y: np.ndarray  #: lateral position of each engine from the CG, right positive [m]
    engine_lt: np.ndarray  #: height of each thrust line above the CG, l_T of eq. 9 [m]
    tire_slip: np.ndarray  #: tire table slip angles [rad]
    tire_K: np.ndarray  #: tire table K [1/rad]
    rudder_q: np.ndarray  #: rudder-limit schedule, dynamic pressure [Pa] (empty: constant limit)
    rudder_limit: np.ndarray  #: rudder-limit schedule, limit [rad]
    engine_names: tuple[str, ...]
    failed_engine: str | None  #: None: all engines running
    atmosphere: Atmosphere
    t_pd: float  #: pilot reaction delay [s]

    def with_failed(self, engine: str | None, index: int | None) -> "GroundModel":
        """The same model with another failed engine (``None``: all engines running)."""
        p = self.p.copy()
        p[P.FAILED] = -1 if index is None else index
        p[P.RSIGN] = 0.0 if index is None else float(np.sign(self.engine_y[index]))
        return GroundModel(p, self.engine_y, self.engine_lt, self.tire_slip, self.tire_K, self.rudder_q,
                           self.rudder_limit, self.engine_names, engine, self.atmosphere, self.t_pd)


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
    missing = aircraft.missing_for("vmcg")
    if missing:
        raise ValueError(f"aircraft {aircraft.name!r} lacks data for V_MCG: {', '.join(missing)}")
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

    p = np.zeros(len(P))
    p[P.MASS] = conditions.mass
    p[P.IZ] = aircraft.mass.yaw_inertia_at(conditions.mass)
    p[P.S], p[P.B], p[P.C] = g.wing_area, g.span, g.mac
    p[P.RHO] = atm.density
    p[P.G] = G0
    p[P.MU] = gear.rolling_friction if conditions.rolling_friction is None else conditions.rolling_friction
    p[P.H] = g.cg_height
    p[P.XM] = gear.main_station - x_cg
    p[P.XN] = x_cg - gear.nose_station
    p[P.YM] = 0.5 * gear.main_track
    p[P.CL], p[P.CD] = ga.C_L, ga.C_D
    p[P.CM0] = ga.C_m_0 + ga.C_L * dxc
    p[P.CMDE] = ga.C_m_de
    p[P.CYB], p[P.CYDR], p[P.CYDA] = ga.C_Y_beta, ga.C_Y_dr, ga.C_Y_da
    p[P.CNB] = ga.C_n_beta + ga.C_Y_beta * dxb
    p[P.CNDR] = ga.C_n_dr + ga.C_Y_dr * dxb
    p[P.CNDA] = ga.C_n_da + ga.C_Y_da * dxb
    p[P.CNR] = ga.C_n_r
    p[P.CLB], p[P.CLDR], p[P.CLDA] = ga.C_l_beta, ga.C_l_dr, ga.C_l_da
    p[P.T0] = prop.static_thrust * atm.density_ratio**prop.density_exponent
    p[P.K1], p[P.K2] = prop.speed_lapse, prop.speed_lapse_2
    p[P.PHIT] = prop.installation_angle
    p[P.TP] = prop.spool_down_time_constant
    p[P.CDWM] = prop.windmill_coefficient(g.wing_area)
    p[P.TR], p[P.TA], p[P.TE] = ctl.rudder_time_constant, ctl.aileron_time_constant, ctl.elevator_time_constant
    p[P.DRMAX], p[P.DAMAX], p[P.DEMAX] = ctl.rudder_limit, ctl.aileron_limit, ctl.elevator_limit
    p[P.NNLOAD] = aircraft.takeoff.nose_wheel_load
    nose = conditions.nose_wheel or gear.nose_wheel
    p[P.NOSE_FIXED] = 1.0 if nose == "fixed" else 0.0
    # Wind blowing from `wind_from` (0 = headwind): the air moves toward -(cos, sin) of it.
    p[P.WX] = -conditions.wind_speed * np.cos(conditions.wind_from)
    p[P.WY] = -conditions.wind_speed * np.sin(conditions.wind_from)
    v_r = aircraft.takeoff.rotation_speed if conditions.rotation_speed is None else conditions.rotation_speed
    p[P.VR] = float(cas_to_tas(v_r, atm))

    if ctl.rudder_schedule is not None:
        rq, rl = np.asarray(ctl.rudder_schedule.dynamic_pressure), np.asarray(ctl.rudder_schedule.limit)
    else:
        rq, rl = np.zeros(0), np.zeros(0)
    model = GroundModel(
        p=p,
        engine_y=np.array([e.lateral for e in aircraft.engines]),
        engine_lt=np.array([e.height - g.cg_height for e in aircraft.engines]),
        tire_slip=np.asarray(gear.tire.slip, dtype=float),
        tire_K=np.asarray(gear.tire.K, dtype=float),
        rudder_q=rq,
        rudder_limit=rl,
        engine_names=tuple(e.name for e in aircraft.engines),
        failed_engine=None,
        atmosphere=atm,
        t_pd=conditions.t_pd,
    )
    index = None if failed_engine is None else engine_index(aircraft.engines, failed_engine)
    return model.with_failed(failed_engine, index)
