"""Flown cuts against the model: each cut predicted at its as-flown conditions and corrected to
standard conditions, and each group of cuts turned into a flight-test V_MCG (``docs/flights.md``).

- **As flown**: the model's engine failure at the measured V_EF with the cut's weight, CG, wind,
  atmosphere and t_pd (the flight's own, else measured from the rudder onset).
- **Standard**: the same V_EF with zero wind and the campaign's standard t_pd (its defaults'
  ``t_pd``, else 1.5 s); every other condition as flown.
- **Corrected d_max** = measured + (standard - as flown) (:func:`~flighttest.flight.vmcg.corrected_d_max`).
- **Flight-test V_MCG** of a group: :func:`~flighttest.flight.vmcg.interpolate_vmcg` of the measured
  and of the corrected d_max against V_EF, beside the model's V_MCG at the standard conditions.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

from ..atmosphere import isa, tas_to_cas
from ..conditions import GroundConditions
from ..critical_engine import engine_for_single_case
from .measured import MeasuredRun
from .reduction import Reduction, reduce_run
from .vmcg import FlightVmcg, corrected_d_max, interpolate_vmcg

if TYPE_CHECKING:
    from ..aircraft import Aircraft
    from ..results import EngineFailureRun, VmcgResult

__all__ = ["FlightReview", "GroupVmcg", "measured_v_ef", "review_flight", "review_group", "standard_conditions"]


@dataclass(frozen=True)
class FlightReview:
    """One flown cut, reduced, with the model's runs at its V_EF."""

    label: str
    failed_engine: str  #: the engine cut (an engine name of the aircraft)
    conditions: GroundConditions  #: as flown (t_pd the one used for the prediction)
    t_pd_source: str  #: ``given`` (the campaign) or ``rudder onset`` (measured)
    reduction: Reduction
    v_ef: float  #: V_EF, CAS [m/s] (measured CAS, else from ground speed and wind)
    predicted: EngineFailureRun  #: the model as flown, with its history
    standard: EngineFailureRun  #: the model at standard conditions, same V_EF
    d_max_corrected: float  #: measured d_max corrected to standard conditions [m]


@dataclass(frozen=True)
class GroupVmcg:
    """The flight-test V_MCG of a group of cuts, measured and corrected, beside the prediction."""

    group: str
    measured: FlightVmcg  #: from the measured d_max
    corrected: FlightVmcg  #: from the d_max corrected to standard conditions
    predicted: VmcgResult  #: the model's V_MCG at the standard conditions
    standard: GroundConditions


def standard_conditions(conditions: GroundConditions, t_pd: float) -> GroundConditions:
    """``conditions`` with zero wind and the standard pilot delay ``t_pd`` [s]."""
    return dataclasses.replace(conditions, wind_speed=0.0, wind_from=0.0, t_pd=t_pd)


def measured_v_ef(reduction: Reduction, conditions: GroundConditions) -> float:
    """V_EF, CAS [m/s]: the measured CAS at the cut; without it, the airspeed from the ground speed
    and the as-flown wind (wind from ``wind_from``, 0 = headwind) converted to CAS."""
    if reduction.v_ef_cas is not None:
        return reduction.v_ef_cas
    head = conditions.wind_speed * math.cos(conditions.wind_from)
    cross = conditions.wind_speed * math.sin(conditions.wind_from)
    tas = math.hypot(reduction.ground_speed_at_cut + head, cross)
    return float(tas_to_cas(tas, isa(conditions.altitude, conditions.delta_isa)))


def review_flight(aircraft: Aircraft, run: MeasuredRun, conditions: GroundConditions, *, label: str,
                  t_cut: float, t_pd_given: bool, standard_t_pd: float) -> FlightReview:
    """Reduce one measured cut and run the model at its V_EF, as flown and at standard conditions.

    Parameters
    ----------
    conditions : GroundConditions
        As flown; ``failed_engine`` an engine name or ``critical``; ``t_pd`` is used when
        ``t_pd_given`` (else the rudder onset, or ``conditions.t_pd`` when the file has no rudder).
    t_cut : float
        Time of the cut in the file's time base [s].
    standard_t_pd : float
        The campaign's standard pilot delay [s].
    """
    from ..ground import simulate_engine_failure

    failed = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)]
    engine, side = failed.name, math.copysign(1.0, failed.lateral)
    reduction = reduce_run(run, t_cut, side)
    source = "given"
    if not t_pd_given and reduction.t_pd is not None:
        conditions, source = dataclasses.replace(conditions, t_pd=reduction.t_pd), "rudder onset"
    v_ef = measured_v_ef(reduction, conditions)
    flown = simulate_engine_failure(aircraft, conditions, v_ef, failed_engine=engine)
    standard = simulate_engine_failure(aircraft, standard_conditions(conditions, standard_t_pd), v_ef,
                                       failed_engine=engine, keep_history=False)
    corrected = corrected_d_max(reduction.d_max, flown.summary.d_max, standard.summary.d_max)
    return FlightReview(label, engine, conditions, source, reduction, v_ef, flown, standard, corrected)


def review_group(aircraft: Aircraft, group: str, reviews: Sequence[FlightReview], standard_t_pd: float) -> GroupVmcg:
    """The flight-test V_MCG of ``reviews`` (one group), and the model's at the standard conditions
    of the group's first cut."""
    from ..ground import find_vmcg

    limit = reviews[0].conditions.deviation_limit
    v = [r.v_ef for r in reviews]
    measured = interpolate_vmcg(v, [r.reduction.d_max for r in reviews], limit)
    corrected = interpolate_vmcg(v, [r.d_max_corrected for r in reviews], limit)
    standard = dataclasses.replace(standard_conditions(reviews[0].conditions, standard_t_pd),
                                   failed_engine=reviews[0].failed_engine)
    return GroupVmcg(group, measured, corrected, find_vmcg(aircraft, standard), standard)
