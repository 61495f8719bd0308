"""Resolution: a point's values, the campaign's defaults and the aircraft's data become the
conditions the physics receives (:class:`~flighttest.conditions.GroundConditions` or
:class:`~flighttest.conditions.AirConditions`), or the problems that prevent it.

A point's own value wins over the default; a default applies only to the kinds of point that use
its key; a point's own ``temperature`` or ``delta_isa`` replaces both defaults. What neither gives
comes from the aircraft file (CG, rolling friction, nose wheel, V_R, from its schedule at the
point's weight and pressure altitude) or the defaults below. A point's ``configuration`` selects
the aircraft's takeoff configuration first (every aircraft default then comes from it); a point the
aircraft's tables do not cover (thrust table, flat rating, V_R schedule) is a problem here, before
anything runs.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from ..atmosphere import isa
from ..conditions import INTEGRATION_STEP, AirConditions, GroundConditions
from ..constants import DEVIATION_LIMIT
from ..errors import Problem
from ..interpolation import OutsideTableError
from ..thrust import ground_run_thrust, point_thrust
from ..plausibility import point_problems
from ..yamlfile import line_of
from ..technique import technique, technique_problems
from .schema import CONDITION_KINDS

if TYPE_CHECKING:
    import yaml

    from ..aircraft import Aircraft
    from .expansion import Row

__all__ = ["DEFAULT_T_PD", "DEFAULT_BANK", "OUTSIDE_DATA", "resolve"]

#: The campaign keys that choose a pilot law (:func:`flighttest.technique.technique`).
_TECHNIQUE = ("rudder_input", "rudder_rate", "elevator_law", "aileron_law")
#: Default pilot delay [s] and V_MCA bank angle [rad] when the campaign gives none.
DEFAULT_T_PD = 1.5
DEFAULT_BANK = math.radians(5.0)
#: How the problem of a point outside the aircraft's tables begins (an AFM table leaves such a cell blank).
OUTSIDE_DATA = "the aircraft's data do not cover this point"


def resolve(row: Row, defaults: dict[str, Any], aircraft: Aircraft, file: str,
            root: yaml.Node | None) -> tuple[GroundConditions | AirConditions | None, list[Problem]]:
    """The conditions of the point ``row`` with the campaign's ``defaults`` (SI, by key), or None and
    the problems, each at the line of the value that causes it."""
    wrong = [k for k in row.values if row.kind not in CONDITION_KINDS[k]]
    if wrong:
        return None, [Problem(file, line_of(root, row.origins[k]), ".".join(map(str, row.origins[k])),
                              f"{k} applies to {next(iter(CONDITION_KINDS[k]))} points only, "
                              f"found it in a {row.kind} point") for k in wrong]
    values = {k: v for k, v in defaults.items() if row.kind in CONDITION_KINDS[k]}
    where = {k: ("defaults", k) for k in values}
    if "temperature" in row.values or "delta_isa" in row.values:  # the point's own temperature wins
        for k in ("temperature", "delta_isa"):
            values.pop(k, None)
    values.update(row.values)
    where.update(row.origins)
    return _conditions(row.kind, values, where, row.loc, aircraft, file, root)


def _conditions(kind: str, values: dict, where: dict, loc: tuple, aircraft: Aircraft, file: str, root):
    """The physics conditions of one point, or the problems that prevent them."""
    problems = []

    def problem(key: str | None, message: str):
        origin = where.get(key, loc) if key else loc
        line = line_of(root, origin) or line_of(root, loc)
        problems.append(Problem(file, line, ".".join(map(str, origin)), message))

    configuration = values.get("configuration")
    if configuration is not None and configuration not in aircraft.configuration_names:
        problem("configuration", f"expected a configuration of the aircraft ({', '.join(aircraft.configuration_names)}), "
                                 f"found {configuration!r}")
        return None, problems
    if aircraft.configurations:  # the column names the configuration of every point of such an aircraft
        configuration = configuration or aircraft.base_configuration
    aircraft = aircraft.configured(configuration)
    missing = aircraft.missing_for(kind)
    if missing:
        problem(None, f"{kind} points need aircraft data the aircraft file lacks: {', '.join(missing)}")
    if "weight" not in values:
        problem(None, "weight: required field is missing (give it in the point or in defaults)")
    if "temperature" in values and "delta_isa" in values:
        problem("delta_isa", "give temperature or delta_isa, not both")
    engine = values.get("failed_engine", "critical")
    names = [e.name for e in aircraft.engines]
    if engine != "critical" and engine not in names:
        problem("failed_engine", f"expected 'critical' or an engine of the aircraft ({', '.join(names)}), found {engine!r}")
    for key, message in point_problems(values, aircraft):  # weight against the reference mass
        problem(key, message)
    if problems:
        return None, problems

    altitude = values.get("altitude", 0.0)
    if "temperature" in values:
        delta_isa = values["temperature"] - float(isa(altitude).temperature)
        if not -80.0 <= delta_isa <= 60.0:
            problem("temperature", f"the temperature is {delta_isa:+.1f} K from ISA at this altitude; expected -80 to +60 K")
            return None, problems
    else:
        delta_isa = values.get("delta_isa", 0.0)
    common = dict(mass=values["weight"], altitude=altitude, delta_isa=delta_isa, failed_engine=engine,
                  configuration=configuration)
    atm = isa(altitude, delta_isa)
    try:  # the aircraft's tables cover the point (no extrapolation), or the point is an input error
        if kind == "vmca":
            if values.get("thrust") is None:
                point_thrust(aircraft.propulsion, atm, altitude)
        else:
            rotation_speed = values.get("rotation_speed")
            if rotation_speed is None:
                rotation_speed = aircraft.takeoff.rotation_speed_at(values["weight"], altitude)
            ground_run_thrust(aircraft.propulsion, atm, altitude, rotation_speed, values.get("wind_speed", 0.0))
    except OutsideTableError as exc:
        problem(None, f"{OUTSIDE_DATA}: {exc}")
        return None, problems
    if kind == "vmca":
        return AirConditions(bank=values.get("bank", DEFAULT_BANK), thrust=values.get("thrust"), **common), []
    # The pilot laws as used (the point's, else the aircraft file's pilot section, else today's); the
    # overrides stay None when not given (the aircraft's value applies, and existing point ids stay).
    laws = technique(aircraft, GroundConditions(mass=0.0, cg=0.0, **{k: values[k] for k in _TECHNIQUE if k in values}))
    conditions = GroundConditions(
        cg=values.get("cg", aircraft.aerodynamics.reference_cg),
        t_pd=values.get("t_pd", DEFAULT_T_PD),
        wind_speed=values.get("wind_speed", 0.0),
        wind_from=values.get("wind_from", 0.0),
        rolling_friction=values.get("rolling_friction", aircraft.gear.rolling_friction),
        nose_wheel=values.get("nose_wheel", aircraft.gear.nose_wheel),
        rotation_speed=rotation_speed,
        deviation_limit=values.get("deviation_limit", DEVIATION_LIMIT),
        deviation_at=values.get("deviation_at", "cg"),
        integration_step=values.get("integration_step", INTEGRATION_STEP),
        rudder_input=laws.rudder_input,
        rudder_rate=laws.rudder_rate,
        elevator_law=laws.elevator_law,
        aileron_law=laws.aileron_law,
        engine_failure=values.get("engine_failure", "fuel_cut"),
        thrust_scale=values.get("thrust_scale", 1.0),
        spool_down_time_constant=values.get("spool_down_time_constant"),
        rudder_time_constant=values.get("rudder_time_constant"),
        runway_friction_factor=values.get("runway_friction_factor", 1.0),
        balance_method=values.get("balance_method", "aero_thrust"),
        **common,
    )
    for key, message in technique_problems(aircraft, conditions):
        problem(key, message)
    return (None, problems) if problems else (conditions, [])
