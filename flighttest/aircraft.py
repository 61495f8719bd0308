"""The aircraft file: mass, geometry, gear, engines, aerodynamics and controls, validated.

An aircraft file is YAML with ``format: flighttest-aircraft/1``. Every dimensional value is a
string with units (``"54 t"``, ``"25 deg"``, ``"-0.1 1/deg"``), converted once to SI here; the model
holds SI floats only (m, kg, s, N, rad, 1/rad). Unknown keys are rejected.

Sign conventions (written once, used everywhere)
-----------------------------------------------
- Body axes: x forward, y right, z down. Yaw rate r positive nose right. Sideslip beta positive
  when the air (or the path) comes from the right of the nose, i.e. the velocity has a positive
  body-y component (Cavanaugh: "nose left positive").
- Rudder deflection positive trailing edge left, which yaws the nose left: ``C_n_dr < 0``,
  ``C_Y_dr > 0`` for a conventional fin.
- Aileron deflection positive when it rolls the airplane to the right (right wing down), as in
  Cavanaugh's VMCAv1: ``C_l_da > 0``.
- Elevator deflection positive trailing edge down (nose down): ``C_m_de < 0``.
- Positions are given from one fixed datum: ``station`` aft of the datum positive (fuselage
  station, as in weight and balance), ``lateral`` right of the plane of symmetry positive, ``height``
  above the ground with the airplane on its wheels. The CG of a test point, in % MAC, sets every
  arm; moment coefficients are transferred from ``aerodynamics.reference_cg`` to that CG.
- Limits are positive magnitudes; their direction follows from the failed engine.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from .plausibility import check_aircraft
from .quantities import quantity
from .yamlfile import load_yaml, validate

__all__ = [
    "Aircraft",
    "AirAerodynamics",
    "Controls",
    "Engine",
    "GroundRunAerodynamics",
    "Propulsion",
    "TireCurve",
    "load_aircraft",
]

FORMAT = "flighttest-aircraft/1"


Mass = quantity("mass", gt=0)
Length = quantity("length")
PositiveLength = quantity("length", gt=0)
Area = quantity("area", gt=0)
Speed = quantity("speed", gt=0)
Time = quantity("time", gt=0)
Force = quantity("force", gt=0)
Angle = quantity("angle")
PositiveAngle = quantity("angle", gt=0)
PerAngle = quantity("per_angle")
PerSpeed = quantity("per_speed")
PerSpeedSquared = quantity("per_speed_squared")
Inertia = quantity("inertia", gt=0)
Pressure = quantity("pressure", ge=0)
Fraction = quantity("ratio", ge=0, le=1)


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class MassProperties(_Model):
    """Mass and yaw inertia."""

    reference_mass: Mass  #: mass at which ``yaw_inertia`` is given [kg]
    yaw_inertia: Inertia  #: I_z about the CG at ``reference_mass`` [kg m^2]
    #: how I_z changes with mass: ``proportional`` (I_z ~ m, fuel and payload near the CG's
    #: radius of gyration) or ``constant``
    inertia_scaling: Literal["proportional", "constant"] = "proportional"

    def yaw_inertia_at(self, mass: float) -> float:
        """I_z [kg m^2] at ``mass`` [kg]."""
        if self.inertia_scaling == "constant":
            return self.yaw_inertia
        return self.yaw_inertia * mass / self.reference_mass


class Geometry(_Model):
    """Reference geometry."""

    wing_area: Area  #: reference wing area S [m^2]
    span: PositiveLength  #: wing span b [m]
    mac: PositiveLength  #: mean aerodynamic chord c [m]
    lemac_station: Length | None = None  #: station of the MAC leading edge, aft of the datum [m]
    cg_height: PositiveLength | None = None  #: height of the CG above the ground on the wheels [m]

    def cg_station(self, cg: float) -> float:
        """Station [m] of a CG at ``cg`` (fraction of MAC, 0.25 = 25 % MAC)."""
        return self.lemac_station + cg * self.mac


class TireCurve(_Model):
    """Tire side-force coefficient K(beta) against slip angle (HUANG 2011, Fig. 2).

    The side force of a wheel is F_y = -K(beta) beta N (eqs 15-17), N its normal load. K is
    tabulated against |beta| and interpolated linearly; beyond the last slip angle the side force
    stays at K(beta_end) beta_end N (saturated tire).
    """

    slip: list[quantity("angle", ge=0)]  #: slip angles, ascending, from 0 [rad]
    K: list[PerAngle]  #: K at each slip angle [1/rad]

    @model_validator(mode="after")
    def _check_table(self):
        if len(self.slip) != len(self.K):
            raise ValueError(f"slip and K must have the same length, found {len(self.slip)} and {len(self.K)}")
        if len(self.slip) < 2:
            raise ValueError("the tire table needs at least two points")
        if self.slip[0] != 0.0:
            raise ValueError("the tire table must start at slip 0 deg")
        if np.any(np.diff(self.slip) <= 0):
            raise ValueError("slip angles must be strictly increasing (sorted, no repeats)")
        if min(self.K) < 0:
            raise ValueError("K must be non-negative (the tire force opposes the slip)")
        return self


class Gear(_Model):
    """Tricycle landing gear."""

    nose_station: Length  #: station of the nose-wheel contact point [m]
    main_station: Length  #: station of the main-wheel contact points [m]
    main_track: PositiveLength  #: lateral distance between the left and right main gear [m]
    tire: TireCurve  #: side-force curve of every wheel
    rolling_friction: Annotated[float, Field(ge=0, le=0.2)] = 0.02  #: rolling friction mu [-]
    #: nose wheel: ``fixed`` along the body axis (HUANG 2011 step 2) or ``castoring`` (no side force)
    nose_wheel: Literal["fixed", "castoring"] = "fixed"

    @model_validator(mode="after")
    def _check(self):
        if self.main_station <= self.nose_station:
            raise ValueError("main_station must be aft of nose_station (stations grow aft)")
        return self


class Propulsion(_Model):
    """Engine data common to all engines.

    Available thrust of one engine (maximum takeoff):
    T(V, sigma) = static_thrust * sigma**density_exponent * (1 + speed_lapse*V + speed_lapse_2*V^2),
    V true airspeed [m/s], sigma = rho/rho_0. A failed engine decays to -windmill drag with the
    first-order lag of HUANG 2011 eq. 25.
    """

    static_thrust: Force  #: sea-level static thrust of one engine [N]
    speed_lapse: PerSpeed = 0.0  #: linear thrust lapse with airspeed [s/m]
    speed_lapse_2: PerSpeedSquared = 0.0  #: quadratic thrust lapse with airspeed [s^2/m^2]
    density_exponent: Annotated[float, Field(ge=0, le=2)] = 1.0  #: thrust ~ sigma**n [-]
    installation_angle: Angle = 0.0  #: thrust line nose-up angle phi_T [rad] (eq. 7)
    spool_down_time_constant: Time  #: T_p of eq. 25 [s]
    #: windmilling (or feathering) drag of a failed engine as a coefficient on wing area [-];
    #: give this or ``inlet_diameter``
    windmill_drag_coefficient: Annotated[float, Field(ge=0)] | None = None
    #: engine inlet diameter d_i [m]; C_D,eng = 0.1934 d_i^2 / S (Torenbeek G-8, VMCAv1 line 40)
    inlet_diameter: PositiveLength | None = None

    @model_validator(mode="after")
    def _one_drag(self):
        if (self.windmill_drag_coefficient is None) == (self.inlet_diameter is None):
            raise ValueError("give exactly one of windmill_drag_coefficient and inlet_diameter")
        return self

    def windmill_coefficient(self, wing_area: float) -> float:
        """C_D of one failed engine on wing area [-]."""
        if self.windmill_drag_coefficient is not None:
            return self.windmill_drag_coefficient
        return 0.1934 * self.inlet_diameter**2 / wing_area

    def available_thrust(self, V, sigma):
        """Maximum thrust of one engine [N] at true airspeed ``V`` [m/s] and density ratio ``sigma``."""
        lapse = 1.0 + self.speed_lapse * V + self.speed_lapse_2 * V * V
        return self.static_thrust * sigma**self.density_exponent * np.maximum(lapse, 0.0)


class Engine(_Model):
    """Position of one engine."""

    name: Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$")]  #: e.g. ``right_outboard``
    lateral: Length  #: lateral position of the thrust line, right positive [m]
    station: Length | None = None  #: station of the thrust point [m] (V_MCG only)
    height: PositiveLength | None = None  #: height of the thrust line above the ground [m] (V_MCG only)


class GroundRunAerodynamics(_Model):
    """Aerodynamics of the takeoff-run configuration (gear down, takeoff flaps, in ground effect).

    Moment coefficients are about ``Aerodynamics.reference_cg``; derivatives are per radian after
    loading (give them per rad or per deg with units).
    """

    C_L: float  #: lift coefficient in the ground-run attitude [-]
    C_D: float = Field(gt=0)  #: drag coefficient in the ground-run attitude [-]
    C_m_0: float = 0.0  #: pitching moment coefficient, elevator neutral [-]
    C_m_de: PerAngle  #: pitching moment per elevator deflection [1/rad] (< 0)
    C_Y_beta: PerAngle  #: side force per sideslip [1/rad] (< 0)
    C_Y_dr: PerAngle  #: side force per rudder [1/rad] (> 0)
    C_Y_da: PerAngle = 0.0  #: side force per aileron [1/rad]
    C_n_beta: PerAngle  #: yawing moment per sideslip [1/rad] (> 0: weathercock stable)
    C_n_dr: PerAngle  #: yawing moment per rudder [1/rad] (< 0)
    C_n_da: PerAngle = 0.0  #: yawing moment per aileron [1/rad]
    C_n_r: PerAngle = 0.0  #: yaw damping per r b / (2 V) [1/rad] (< 0)
    C_l_beta: PerAngle  #: rolling moment per sideslip [1/rad] (< 0)
    C_l_dr: PerAngle = 0.0  #: rolling moment per rudder [1/rad]
    C_l_da: PerAngle  #: rolling moment per aileron [1/rad] (> 0, aileron positive rolls right)


class AirAerodynamics(_Model):
    """Lateral-directional aerodynamics in the air (gear up, takeoff flaps), for V_MCA."""

    C_L_max: float = Field(gt=0)  #: maximum lift coefficient (stall speed) [-]
    C_Y_beta: PerAngle
    C_Y_dr: PerAngle
    C_Y_da: PerAngle = 0.0
    C_n_beta: PerAngle
    C_n_dr: PerAngle
    C_n_da: PerAngle = 0.0
    C_l_beta: PerAngle
    C_l_dr: PerAngle = 0.0
    C_l_da: PerAngle


class Aerodynamics(_Model):
    """Aerodynamic data sets."""

    reference_cg: Fraction  #: CG (fraction of MAC, "25 %") about which moments are given
    ground_run: GroundRunAerodynamics | None = None  #: for V_MCG
    air: AirAerodynamics | None = None  #: for V_MCA


class RudderSchedule(_Model):
    """Rudder limit against dynamic pressure, e.g. from the 667 N pedal-force limit (25.149(e))."""

    dynamic_pressure: list[Pressure]  #: ascending [Pa]
    limit: list[PositiveAngle]  #: rudder limit at each dynamic pressure [rad]

    @model_validator(mode="after")
    def _check(self):
        if len(self.dynamic_pressure) != len(self.limit) or len(self.limit) < 2:
            raise ValueError("dynamic_pressure and limit need the same length, at least two")
        if np.any(np.diff(self.dynamic_pressure) <= 0):
            raise ValueError("dynamic_pressure must be strictly increasing")
        return self


class Controls(_Model):
    """Control limits (positive magnitudes) and first-order actuator lags (HUANG 2011, Fig. 3)."""

    rudder_limit: PositiveAngle  #: full rudder [rad]
    rudder_time_constant: Time  #: T_r [s]
    rudder_schedule: RudderSchedule | None = None  #: limit vs dynamic pressure; min with rudder_limit
    aileron_limit: PositiveAngle  #: full aileron [rad]
    aileron_time_constant: Time = 0.1  #: [s]
    elevator_limit: PositiveAngle  #: elevator travel either way [rad]
    elevator_time_constant: Time = 0.1  #: [s]

    def rudder_limit_at(self, q):
        """Usable rudder [rad] at dynamic pressure ``q`` [Pa] (float or array): the lesser of the
        limit and the schedule. The compiled ground model has its own copy
        (:func:`flighttest.ground.pilot.full_rudder`)."""
        if self.rudder_schedule is None:
            return np.full(np.shape(q), self.rudder_limit) if np.ndim(q) else self.rudder_limit
        s = self.rudder_schedule
        return np.minimum(self.rudder_limit, np.interp(q, s.dynamic_pressure, s.limit))


class Takeoff(_Model):
    """Takeoff-run settings."""

    rotation_speed: Speed  #: V_R, calibrated airspeed [m/s]; a run ends (liftoff) there
    #: light nose-wheel load the pilot holds with the elevator (HUANG 2011 eq. 23), as a fraction
    #: of the load on the wheels [-]
    nose_wheel_load: Fraction = 0.03


class Aircraft(_Model):
    """An aircraft file, validated, in SI."""

    format: Literal["flighttest-aircraft/1"]
    name: str
    description: str = ""
    mass: MassProperties | None = None
    geometry: Geometry
    gear: Gear | None = None
    propulsion: Propulsion
    engines: Annotated[list[Engine], Field(min_length=2)]
    aerodynamics: Aerodynamics
    controls: Controls
    takeoff: Takeoff | None = None

    @model_validator(mode="after")
    def _check(self):
        first: dict[str, int] = {}
        for i, engine in enumerate(self.engines):  # "engines.3.name: ..." locates the message (yamlfile)
            if engine.name in first:
                raise ValueError(f"engines.{i}.name: engine names must be unique, {engine.name!r} is "
                                 f"engines.{first[engine.name]}.name already")
            first[engine.name] = i
        return self

    def missing_for(self, kind: str) -> list[str]:
        """Fields this file lacks for a ``vmcg`` or ``vmca`` point (empty when complete)."""
        missing = []
        if kind == "vmcg":
            for name in ("mass", "gear", "takeoff"):
                if getattr(self, name) is None:
                    missing.append(name)
            for name in ("lemac_station", "cg_height"):
                if getattr(self.geometry, name) is None:
                    missing.append(f"geometry.{name}")
            if self.aerodynamics.ground_run is None:
                missing.append("aerodynamics.ground_run")
            for i, e in enumerate(self.engines):
                for name in ("station", "height"):
                    if getattr(e, name) is None:
                        missing.append(f"engines.{i}.{name}")
        elif kind == "vmca":
            if self.aerodynamics.air is None:
                missing.append("aerodynamics.air")
        else:
            raise ValueError(f"unknown point kind {kind!r}")
        return missing


def load_aircraft(path: str | Path) -> Aircraft:
    """Load and validate an aircraft file.

    Raises
    ------
    flighttest.errors.InputError
        Listing every problem with file, line and field.
    """
    data, root, _ = load_yaml(path)
    aircraft = validate(Aircraft, data, str(path), root)
    check_aircraft(aircraft, str(path), root)  # bounds and signs the schema does not check
    return aircraft
