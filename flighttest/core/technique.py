"""The test technique of a V_MCG point: the pilot's laws and how the engine is failed.

The names are the words of the aircraft file's ``pilot:`` section and of the campaign keys; the
compiled ground model reads each law as its index in these tuples
(:class:`flighttest.ground.parameters.GroundParameters`), so that no coefficient value selects a
law. :func:`technique_problems` is the one check that a point's chosen laws are possible with the
aircraft's data (used by the campaign resolution and by ``build_model``).

- ``rudder_input``: ``step`` (full rudder commanded at t_pd, HUANG 2011 eq. 21) or ``ramp`` (the
  command moves from its pre-failure value toward full rudder at ``rudder_rate`` from t_pd);
  both through the rudder actuator lag.
- ``recovery_law``: what the pilot does from HUANG's t1 on, once the path is parallel again and the
  asymmetry has settled: ``track_centerline`` (rudder flies the airplane back to and along the
  centerline, a closed loop) or ``hold_full_rudder`` (full rudder kept to the end of the run, the
  open-loop law of issue 12): see :mod:`flighttest.ground.pilot`.
- ``elevator_law``: ``forward_stick`` (HUANG eq. 23: neutral, forward stick where the nose-wheel
  load would fall below its minimum), ``unload_nose_wheel`` (the deflection that brings the
  nose-wheel load to ``takeoff.nose_wheel_load``: aft stick on a nose-heavy airplane; the word
  ``hold_nose_load`` of issue 12 still reads as it) or ``fixed`` (held at its pre-failure value).
  Without a law named anywhere: ``forward_stick``, or ``fixed`` when ``C_m_de`` is 0.
- ``aileron_law``: ``wings_level`` (eq. 22) or ``neutral``.
- ``engine_failure``: ``fuel_cut`` (thrust decays to windmilling drag, eq. 25) or ``idle``
  (throttle chop: thrust decays to ``propulsion.idle_thrust``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:
    from ..aircraft import Aircraft
    from .conditions import GroundConditions

__all__ = ["RUDDER_INPUTS", "RECOVERY_LAWS", "ELEVATOR_LAWS", "AILERON_LAWS", "ENGINE_FAILURES",
           "ELEVATOR_LAW_WORDS", "RECOVERY_GAINS", "DEFAULT_LAWS", "AIR_PILOT_DEFAULTS", "Technique", "technique",
           "technique_problems", "elevator_law_word", "default_elevator_law"]

RUDDER_INPUTS = ("step", "ramp")
RECOVERY_LAWS = ("track_centerline", "hold_full_rudder")
ELEVATOR_LAWS = ("unload_nose_wheel", "fixed", "forward_stick")
#: The words a file may give for an elevator law: the laws, and issue 12's name of ``unload_nose_wheel``.
ELEVATOR_LAW_WORDS = {**{law: law for law in ELEVATOR_LAWS}, "hold_nose_load": "unload_nose_wheel"}
AILERON_LAWS = ("wings_level", "neutral")
#: Default gains of ``track_centerline`` [s] (the aircraft file's ``pilot:`` section may set each; the
#: choice of the values: :class:`flighttest.aircraft_technique.Pilot`).
RECOVERY_GAINS = {"aim_time": 4.0, "track_time_constant": 0.8, "yaw_rate_time_constant": 0.5}
ENGINE_FAILURES = ("fuel_cut", "idle")
#: The pilot laws of a point when neither the point nor the aircraft file's ``pilot:`` names one
#: (HUANG 2011 eqs 21-23: full rudder as a step at t_pd, the elevator holding the nose-wheel load, wings level).
DEFAULT_LAWS = {"rudder_input": "step", "rudder_rate": None, "elevator_law": None, "aileron_law": "wings_level",
                "recovery_law": "track_centerline"}
#: The pilot of the sudden failure in the air when the aircraft file's ``pilot.air`` gives none
#: (:class:`flighttest.aircraft.pilot.AirPilot`, which states their source): loop frequencies [rad/s],
#: dampings [-], the integral time [s].
AIR_PILOT_DEFAULTS = {"heading_frequency": 1.0, "heading_damping": 0.7, "heading_integral_time": 5.0,
                      "bank_frequency": 2.0, "bank_damping": 0.7}


class Technique(NamedTuple):
    """The pilot laws of a point, resolved."""

    rudder_input: str  #: a word of :data:`RUDDER_INPUTS`
    rudder_rate: float | None  #: rate of the ramp [rad/s]; None: not given
    elevator_law: str  #: a word of :data:`ELEVATOR_LAWS`
    aileron_law: str  #: a word of :data:`AILERON_LAWS`
    recovery_law: str = "track_centerline"  #: a word of :data:`RECOVERY_LAWS`


def elevator_law_word(word: str | None) -> str | None:
    """The elevator law a file's word names (``hold_nose_load`` -> ``unload_nose_wheel``); unknown words as given."""
    return None if word is None else ELEVATOR_LAW_WORDS.get(word, word)


def default_elevator_law(aircraft: Aircraft) -> str:
    """The elevator law where neither the point nor the aircraft file names one: the paper's
    ``forward_stick``, or ``fixed`` when the elevator has no effect (``C_m_de`` = 0: what such a file meant
    before laws were named)."""
    ga = aircraft.aerodynamics.ground_run
    return "fixed" if ga is not None and ga.C_m_de == 0.0 else "forward_stick"


def technique(aircraft: Aircraft, conditions: GroundConditions) -> Technique:
    """The pilot laws of a point: the point's own, else the aircraft file's ``pilot:``, else the defaults."""
    pilot = aircraft.pilot
    elevator = elevator_law_word(conditions.elevator_law) or (pilot.elevator_law if pilot else None)
    return Technique(
        conditions.rudder_input or (pilot.rudder_input if pilot else DEFAULT_LAWS["rudder_input"]),
        conditions.rudder_rate if conditions.rudder_rate is not None else (pilot.rudder_rate if pilot else None),
        elevator or default_elevator_law(aircraft),
        conditions.aileron_law or (pilot.aileron_law if pilot else DEFAULT_LAWS["aileron_law"]),
        conditions.recovery_law or (pilot.recovery_law if pilot else DEFAULT_LAWS["recovery_law"]),
    )


def technique_problems(aircraft: Aircraft, conditions: GroundConditions) -> list[tuple[str, str]]:
    """Why the point's technique is impossible with this aircraft: (campaign key, message) pairs, empty if none."""
    t = technique(aircraft, conditions)
    problems = []
    for key, value, allowed in (("rudder_input", t.rudder_input, RUDDER_INPUTS),
                                ("elevator_law", t.elevator_law, ELEVATOR_LAWS),
                                ("aileron_law", t.aileron_law, AILERON_LAWS),
                                ("recovery_law", t.recovery_law, RECOVERY_LAWS),
                                ("engine_failure", conditions.engine_failure, ENGINE_FAILURES)):
        if value not in allowed:
            problems.append((key, f"expected one of {', '.join(allowed)}, found {value!r}"))
    if problems:
        return problems
    ga = aircraft.aerodynamics.ground_run
    if t.rudder_input == "ramp" and not (t.rudder_rate or 0.0) > 0.0:
        problems.append(("rudder_rate", "rudder_input ramp needs a positive rudder_rate (the campaign's or the "
                                        "aircraft file's pilot.rudder_rate), such as '60 deg/s'"))
    if ga is not None and t.elevator_law in ("unload_nose_wheel", "forward_stick") and ga.C_m_de == 0.0:
        problems.append(("elevator_law", f"elevator_law {t.elevator_law} moves the elevator to set the nose-wheel "
                                         "load, but aerodynamics.ground_run.C_m_de is 0 (the elevator has no "
                                         "effect): use elevator_law fixed, or give C_m_de"))
    if ga is not None and t.aileron_law == "wings_level" and ga.C_l_da == 0.0:
        problems.append(("aileron_law", "aileron_law wings_level needs aerodynamics.ground_run.C_l_da, which is 0: "
                                        "use aileron_law neutral, or give C_l_da"))
    if ga is not None and t.recovery_law == "track_centerline" and ga.C_n_dr == 0.0:
        problems.append(("recovery_law", "recovery_law track_centerline steers with the rudder, but "
                                         "aerodynamics.ground_run.C_n_dr is 0: use recovery_law hold_full_rudder, "
                                         "or give C_n_dr"))
    prop = aircraft.propulsion
    if conditions.engine_failure == "idle" and prop.idle_thrust is None:
        problems.append(("engine_failure", "engine_failure idle needs propulsion.idle_thrust in the aircraft file"))
    if conditions.spool_down_time_constant is not None and prop.spool_down is not None:
        problems.append(("spool_down_time_constant", "the aircraft file gives the spool-down as a table "
                                                     "(propulsion.spool_down): a time constant cannot override it"))
    return problems
