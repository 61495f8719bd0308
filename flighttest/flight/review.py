"""Flown cuts against the model: each cut predicted at its as-flown conditions and corrected to
standard conditions, and each group of cuts turned into a flight-test V_MCG (``docs/flights.md``).

- **Cut time** between samples (:mod:`.cut_time`), and what its uncertainty does to the corrected
  d_max (the review repeated with the cut one standard deviation earlier and later).
- **As flown**: the model's engine failure at the measured V_EF with the cut's weight, CG, wind,
  atmosphere, t_pd (the flight's own, else measured from the rudder onset) and thrust: the
  ``thrust_scale`` that makes the model's live engines give the thrust measured on them from the
  cut to completed recovery (``thrust_<engine>`` channels), else the flight's ``thrust_scale``.
- **Standard**: the same V_EF at the standard conditions (``standard``: thrust, weight, CG,
  altitude, temperature, t_pd, wind; every other condition as flown).
- **Corrected d_max** = measured + (standard - as flown) (:func:`~flighttest.flight.flight_vmcg.corrected_d_max`).
- **Verdicts** (:func:`~flighttest.flight.flight_vmcg.verdict`): a cut demonstrated control only if its
  recovery was completed with the live engines at takeoff thrust; its correction only if both
  model runs completed recovery too (the standard one before V_R: else a failure at standard).
- **Flight-test V_MCG** of a group: :func:`~flighttest.flight.flight_vmcg.interpolate_vmcg` of the measured
  and of the corrected d_max against V_EF, beside the model's V_MCG at the standard conditions,
  with a warning when the cuts mix conditions beyond :data:`SPREADS` (the measured V_MCG then mixes
  them; the corrected one does not).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from ..core.atmosphere import isa, tas_to_cas
from ..core.conditions import GroundConditions
from ..core.critical_engine import engine_for_single_case
from .cut_time import CutTime, estimate_cut_time
from .flight_vmcg import FlightVmcg, corrected_d_max, interpolate_vmcg, verdict
from .measured import MeasuredRun
from .reduction import Reduction, reduce_run

if TYPE_CHECKING:
    from ..aircraft import Aircraft
    from ..core.results import EngineFailureRun, VmcgResult

__all__ = ["FlightReview", "GroupVmcg", "measured_v_ef", "review_flight", "review_group", "standard_conditions",
           "spread_warnings", "SPREADS"]

#: Largest spread of an as-flown condition among a group's cuts before the measured V_MCG is said to mix
#: conditions: key of GroundConditions -> (spread, unit factor, unit, why). Each is about 0.3-1 m of d_max
#: near V_MCG on the example twin (20 m of d_max per s of t_pd; 1.7 m/s of V_MCG per 5 % of thrust).
SPREADS = {
    "t_pd": (0.05, 1.0, "s", "1 m of d_max"),
    "thrust_scale": (0.01, 0.01, "%", "0.3 m/s of V_MCG"),
    "mass": (0.02, None, "%", "the weight's effect on the yaw inertia and tire loads"),
    "cg": (0.01, 0.01, "% MAC", "the rudder and tire arms"),
    "altitude": (150.0, 1.0, "m", "about 1.5 % of thrust"),
    "delta_isa": (5.0, 1.0, "K", "about 1.5 % of thrust above the flat rating"),
}


@dataclass(frozen=True)
class FlightReview:
    """One flown cut, reduced, with the model's runs at its V_EF."""

    label: str
    failed_engine: str  #: the engine cut (an engine name of the aircraft)
    conditions: GroundConditions  #: as flown (t_pd and thrust_scale those used for the prediction)
    #: ``given`` (the campaign's, the flight's or its defaults'), ``rudder onset`` (measured) or ``default``
    #: (flighttest's: t_pd to be measured, the rudder shows no onset and the campaign gives none)
    t_pd_source: str
    thrust_source: str  #: ``thrust channels`` (estimated) or ``as flown`` (the flight's thrust_scale)
    cut: CutTime
    reduction: Reduction
    v_ef: float  #: V_EF, CAS [m/s] (measured CAS, else from ground speed and wind)
    predicted: EngineFailureRun  #: the model as flown, with its history to V_R (``end="rotation"``)
    standard_conditions: GroundConditions
    standard: EngineFailureRun  #: the model at standard conditions, same V_EF
    d_max_corrected: float  #: measured d_max corrected to standard conditions [m]
    #: largest change of the corrected d_max with the cut moved by its uncertainty [m] (0: exact)
    d_max_corrected_cut_time: float
    verdict: str | None  #: measured: :data:`~flighttest.flight.flight_vmcg.VERDICTS`, None: excluded
    reason: str  #: why (empty for ``within`` and ``exceeded``)
    verdict_corrected: str | None  #: at standard conditions
    reason_corrected: str


@dataclass(frozen=True)
class GroupVmcg:
    """The flight-test V_MCG of a group of cuts, measured and corrected, beside the prediction."""

    group: str
    measured: FlightVmcg  #: from the measured d_max
    corrected: FlightVmcg  #: from the d_max corrected to standard conditions
    predicted: VmcgResult  #: the model's V_MCG at the standard conditions
    standard: GroundConditions  #: the group's standard conditions (its first cut's)
    curve: tuple[tuple[float, float], ...]  #: the model's (V_EF [m/s], d_max [m]) at ``standard``


def standard_conditions(conditions: GroundConditions, t_pd: float, **changes) -> GroundConditions:
    """``conditions`` with zero wind, the standard pilot delay ``t_pd`` [s] and any other ``changes``."""
    return dataclasses.replace(conditions, wind_speed=0.0, wind_from=0.0, t_pd=t_pd, **changes)


def measured_v_ef(reduction: Reduction, conditions: GroundConditions) -> float:
    """V_EF, CAS [m/s]: the measured CAS at the cut; without it, the airspeed from the ground speed
    and the as-flown wind (wind from ``wind_from``, 0 = headwind) converted to CAS."""
    if reduction.v_ef_cas is not None:
        return reduction.v_ef_cas
    head = conditions.wind_speed * math.cos(conditions.wind_from)
    cross = conditions.wind_speed * math.sin(conditions.wind_from)
    tas = math.hypot(reduction.ground_speed_at_cut + head, cross)
    return float(tas_to_cas(tas, isa(conditions.altitude, conditions.delta_isa)))


def _settling(aircraft: Aircraft, conditions: GroundConditions, engine: str) -> tuple[float, float]:
    """The model's times after the cut [s] at which the failed engine's spool-down and the controls have
    settled (as the simulation's completed recovery reads them, ``docs/method.md``)."""
    from ..ground.integrate import SETTLED, _ramp_time, _spool_settled
    from ..ground.parameters import build_model

    model = build_model(aircraft, conditions, engine)
    p, log_settled = model.params, math.log(1.0 / SETTLED)
    return (float(_spool_settled(p, model.packed, log_settled)),
            conditions.t_pd + float(_ramp_time(p)) + max(p.rudder_time_constant, p.aileron_time_constant) * log_settled)


def _thrust_scale(run: MeasuredRun, reduction: Reduction, predicted: EngineFailureRun, live: list[str],
                  scale: float) -> float | None:
    """The ``thrust_scale`` that gives the live engines' measured thrust: ``scale`` times the ratio of the
    measured to the model's thrust of the live engines (run at ``scale``), summed over the samples from
    the cut to completed recovery (or the throttle-back, or the record's end); None without their channels."""
    if not live or any(name not in run.thrust for name in live):
        return None
    h = predicted.history
    t = run.time - reduction.t_cut
    end = min(x for x in (reduction.t_recovered, reduction.t_throttled_back, t[-1], h.t[-1]) if x is not None)
    keep = (t >= 0.0) & (t <= end) & np.all([np.isfinite(run.thrust[n]) for n in live], axis=0)
    if keep.sum() < 3:
        return None
    measured = sum(float(np.sum(run.thrust[n][keep])) for n in live)
    model = sum(float(np.sum(np.interp(t[keep], h.t, h.thrust[:, h.engine_names.index(n)]))) for n in live)
    return scale * measured / model if model > 0.0 else None


def review_flight(aircraft: Aircraft, run: MeasuredRun, conditions: GroundConditions, *, label: str,
                  standard: GroundConditions, t_pd_given: bool, t_cut: float | None = None,
                  aborted: bool = False, t_pd_default: float | None = None) -> FlightReview:
    """Reduce one measured cut and run the model at its V_EF, as flown and at standard conditions.

    Parameters
    ----------
    conditions : GroundConditions
        As flown; ``failed_engine`` an engine name or ``critical``; ``t_pd`` is used when
        ``t_pd_given`` (else the rudder onset; without one ``t_pd_default``, else ``conditions.t_pd``,
        flighttest's default).
    standard : GroundConditions
        The cut's standard conditions (e.g. :func:`standard_conditions`).
    t_cut : float, optional
        Time of the cut in the file's time base [s], as given; default :func:`~.cut_time.estimate_cut_time`.
    aborted : bool
        The flight is marked aborted (the crew knocked it off): it did not demonstrate control.
    t_pd_default : float, optional
        The campaign defaults' t_pd [s], for a t_pd to be measured when the rudder shows no onset.

    Raises
    ------
    ValueError
        Nothing in the record locates the cut, or the cut is outside it.
    """
    from ..ground import simulate_engine_failure

    failed = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)]
    engine, side = failed.name, math.copysign(1.0, failed.lateral)
    live = [e.name for e in aircraft.engines if e.name != engine]
    cut = estimate_cut_time(run, engine, t_cut)
    if cut is None:
        raise ValueError("nothing locates the engine cut: give engine_cut_time, an engine_cut column or the "
                         f"failed engine's thrust_{engine} / n1_{engine}")
    settle_engine, settle_controls = _settling(aircraft, conditions, engine)

    def reviewed(at: float, thrust_scale: float | None):
        """(reduction, conditions, v_ef, flown, standard run, corrected d_max) with the cut at ``at``."""
        reduction = reduce_run(run, at, side, live_engines=tuple(live), failed_decay=cut.decay_time_constant,
                               settle_engine=settle_engine, settle_controls=settle_controls)
        flown_conditions = conditions
        if not t_pd_given and reduction.t_pd is not None:
            flown_conditions = dataclasses.replace(conditions, t_pd=reduction.t_pd)
        elif not t_pd_given and t_pd_default is not None:
            flown_conditions = dataclasses.replace(conditions, t_pd=t_pd_default)
        if thrust_scale is not None:
            flown_conditions = dataclasses.replace(flown_conditions, thrust_scale=thrust_scale)
        v_ef = measured_v_ef(reduction, flown_conditions)
        # to V_R, to overlay the whole record; d_max and the parallel point are those up to completed recovery
        flown = simulate_engine_failure(aircraft, flown_conditions, v_ef, failed_engine=engine, end="rotation")
        at_standard = simulate_engine_failure(aircraft, standard, v_ef, failed_engine=engine, keep_history=False)
        corrected = corrected_d_max(reduction.d_max, flown.summary.d_max, at_standard.summary.d_max)
        return reduction, flown_conditions, v_ef, flown, at_standard, corrected

    reduction, flown_conditions, v_ef, flown, at_standard, corrected = reviewed(cut.time, None)
    estimated = _thrust_scale(run, reduction, flown, live, flown_conditions.thrust_scale)
    if estimated is not None:
        reduction, flown_conditions, v_ef, flown, at_standard, corrected = reviewed(cut.time, estimated)
    effect = 0.0
    if cut.uncertainty > 0.0:
        effect = max(abs(reviewed(cut.time + k * cut.uncertainty, estimated)[5] - corrected) for k in (-1.0, 1.0))
    measured, reason = _verdict(reduction, flown_conditions.deviation_limit, aborted, run)
    corrected_verdict, corrected_reason = _corrected_verdict(measured, reason, corrected, flown, at_standard,
                                                             standard.deviation_limit)
    t_pd_source = ("given" if t_pd_given or t_pd_default is not None and reduction.t_pd is None else
                   "rudder onset" if reduction.t_pd is not None else "default")
    return FlightReview(label, engine, flown_conditions, t_pd_source,
                        "thrust channels" if estimated is not None else "as flown", cut, reduction, v_ef, flown,
                        standard, at_standard, corrected, effect, measured, reason, corrected_verdict, corrected_reason)


def _verdict(r: Reduction, limit: float, aborted: bool, run: MeasuredRun) -> tuple[str | None, str]:
    """The measured cut's verdict and its reason."""
    if aborted:
        return "aborted", "marked aborted in the campaign: control not demonstrated"
    throttled = r.t_throttled_back is not None and (r.t_recovered is None or r.t_throttled_back < r.t_recovered)
    if throttled:
        return "aborted", (f"{r.throttled_back_by} reduced {r.t_throttled_back:.2f} s after the cut, before "
                           f"completed recovery (deviation {r.d_max:.2f} m so far): control not demonstrated")
    found = verdict(r.d_max, limit, r.recovered)
    if r.recovered:
        return found, ""
    end = float(run.time[-1] - r.t_cut)
    what = "no return to parallel" if not r.parallel else "recovery not completed"
    if found is None:
        return None, (f"the record ends {end:.1f} s after the cut, {what} yet and {r.d_max:.2f} m so far: "
                      "control neither demonstrated nor lost (excluded)")
    return found, f"{what} in the record ({end:.1f} s after the cut); the deviation reached {r.d_max:.2f} m"


def _corrected_verdict(measured: str | None, reason: str, corrected: float, flown: EngineFailureRun,
                       at_standard: EngineFailureRun, limit: float) -> tuple[str | None, str]:
    """The verdict of the cut corrected to standard conditions, and its reason."""
    if measured in (None, "aborted", "not_recovered"):
        return measured, "as measured" + (f": {reason}" if reason else "")
    if flown.summary.t_recovered is None:
        return None, ("the model as flown does not complete recovery before V_R: no increment to correct with "
                      "(excluded)")
    if at_standard.summary.t_recovered is None:
        return "not_recovered", "the model at standard conditions does not complete recovery before V_R"
    return verdict(corrected, limit, True), ""


def spread_warnings(conditions: Sequence[GroundConditions]) -> list[str]:
    """A warning for each condition that spreads among ``conditions`` (a group's cuts as flown) beyond
    :data:`SPREADS`."""
    warnings = []
    for key, (spread, factor, unit, why) in SPREADS.items():
        values = [getattr(c, key) for c in conditions]
        low, high = min(values), max(values)
        wide = (high - low) > spread * (abs(high) if factor is None else 1.0)
        if not wide:
            continue
        scale = (100.0 / high) if factor is None else 1.0 / factor
        shown = ((f"{min(values) / 1000:.1f} to {max(values) / 1000:.1f} t") if key == "mass"
                 else f"{low * scale:.3g} to {high * scale:.3g} {unit}")
        limit = f"{spread * 100:g} %" if factor is None else f"{spread / factor:g} {unit}"
        warnings.append(f"the cuts mix {key} from {shown} (more than {limit} apart, {why}): the measured "
                        "V_MCG mixes them, the corrected one does not")
    return warnings


def review_group(aircraft: Aircraft, group: str, v_ef: Sequence[float], d_measured: Sequence[float],
                 d_corrected: Sequence[float], standard: GroundConditions, curve_margin: float = 5.0,
                 curve_step: float = 0.5, verdicts: Sequence[str | None] | None = None,
                 verdicts_corrected: Sequence[str | None] | None = None) -> GroupVmcg:
    """The flight-test V_MCG of one group of cuts at ``v_ef`` [m/s] with measured and corrected d_max [m]
    and their verdicts (None: the cut is excluded; default: from d_max alone), the model's V_MCG at
    ``standard`` (the group's standard conditions, an engine name), and the model's d_max against V_EF
    there, from ``curve_margin`` [m/s] below the slowest cut to as much above the fastest, every
    ``curve_step`` [m/s]."""
    from ..ground import find_vmcg, simulate_engine_failure

    limit = standard.deviation_limit
    speeds = np.arange(min(v_ef) - curve_margin, max(v_ef) + curve_margin + 1e-9, curve_step)
    curve = tuple((float(v), float(simulate_engine_failure(aircraft, standard, float(v), keep_history=False)
                                   .summary.d_max)) for v in speeds if v > 0.0)
    return GroupVmcg(group, _interpolate(v_ef, d_measured, limit, verdicts),
                     _interpolate(v_ef, d_corrected, limit, verdicts_corrected), find_vmcg(aircraft, standard),
                     standard, curve)


def _interpolate(v_ef, d, limit, verdicts) -> FlightVmcg:
    """:func:`interpolate_vmcg` of the cuts with a verdict (None: excluded)."""
    if verdicts is None:
        return interpolate_vmcg(v_ef, d, limit)
    keep = [i for i, k in enumerate(verdicts) if k is not None]
    return interpolate_vmcg([v_ef[i] for i in keep], [d[i] for i in keep], limit, [verdicts[i] for i in keep])
