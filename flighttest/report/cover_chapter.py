"""What the report's cover states: the limits applied and the governing result, and why it governs.

The deviation limit is stated as the points applied it (their stored ``deviation_limit_m``), in the
unit it was set in: ``30 ft (9.14 m)`` for the rule's 30 ft, ``9 m (29.5 ft)`` for HUANG 2011's 9 m, with
where it comes from (the campaign's ``deviation_limit``, its ``rules:``, or HUANG 2011's 9 m when the
campaign gives neither).

The governing V_MCG is conservative: the highest of the predicted V_MCG (the campaign's V_MCG points)
and each flown build-up's flight-test V_MCG corrected to its standard conditions (as measured when no
corrected value exists). 25.107(a)(1) keeps V_EF at or above V_MCG, so where prediction and flight test
differ the higher one governs. The flight-test V_MCG as measured is at the as-flown conditions, not
the standard ones; the cover shows it beside the others but it does not govern.

The governing V_MCA and V_MCL are the highest of the campaign's points: for a V_MCA point the higher of
its static balance and its simulated sudden failure (the pilot's delay included), as V2 may not be lower
than 1.10 V_MCA (25.107(b)(2)) and V_REF not lower than V_MCL (25.125(b)(2)(ii)(B)). A point that is
not demonstrable (its minimum control speed above every speed searched, or none at all) is named under
the result: the governing value is then no bound for its conditions.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ..core.constants import DEVIATION_LIMIT
from ..plan.rules import RuleSet
from ..units import FOOT, KNOT, in_unit
from .conditions_chapter import result

__all__ = ["deviation_limits", "governing_air", "governing_result", "limit_text", "not_demonstrated"]

#: How close a limit must be to a whole number of feet or metres to be read as set in that unit [-].
_WHOLE = 1e-6


def limit_text(limit_m: float) -> str:
    """A deviation limit in the unit it was most likely set in, the other in brackets:
    ``"30 ft (9.14 m)"``, ``"9 m (29.5 ft)"``."""
    feet = limit_m / FOOT
    in_feet = abs(feet - round(feet)) < _WHOLE * max(1.0, feet) and abs(limit_m - round(limit_m)) > _WHOLE
    if in_feet:
        return f"{feet:.0f} ft ({limit_m:.2f} m)"
    metres = f"{limit_m:.0f}" if abs(limit_m - round(limit_m)) < _WHOLE else f"{limit_m:.2f}"
    return f"{metres} m ({feet:.1f} ft)"


def _campaign_sets_deviation_limit(data: Any) -> bool:
    """Whether a campaign file's data give ``deviation_limit`` anywhere (defaults, points, matrices)."""
    if isinstance(data, dict):
        return "deviation_limit" in data or any(_campaign_sets_deviation_limit(v) for v in data.values())
    if isinstance(data, list):
        return any(_campaign_sets_deviation_limit(v) for v in data)
    return False


def _stored_campaign(out: Path) -> Any:
    import yaml

    try:
        return yaml.safe_load((out / "campaign.yaml").read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return None


def deviation_limits(limits_m: list[float], rules: RuleSet, out: Path) -> list[dict]:
    """Each deviation limit the V_MCG points applied: ``m``, ``ft``, ``text`` (:func:`limit_text`) and
    ``source``, where it comes from: ``campaign`` (its ``deviation_limit``), ``rules`` (its ``rules:``,
    ``citation``), ``huang2011`` (neither given: HUANG 2011's 9 m) or ``records`` (none of these)."""
    from_campaign = _campaign_sets_deviation_limit(_stored_campaign(out))
    rule_value = rules.deviation_limit.value
    rows = []
    for limit in limits_m:
        if from_campaign:
            source = "campaign"
        elif rules.name != "default" and rule_value is not None and math.isclose(limit, rule_value, rel_tol=1e-9):
            source = "rules"
        elif math.isclose(limit, DEVIATION_LIMIT, rel_tol=1e-9):
            source = "huang2011"
        else:
            source = "records"
        rows.append({"m": limit, "ft": limit / FOOT, "text": limit_text(limit), "source": source,
                     "citation": rules.deviation_limit.citation})
    return rows


def _candidate(kind: str, v_mps: float | None, where: str) -> dict:
    return {"kind": kind, "vmcg_mps": v_mps, "vmcg_kt": in_unit(v_mps, KNOT), "where": where,
            "governs": kind != "measured"}


def governing_result(vef_min_mps: float | None, governing_label: str | None, flights: dict | None) -> dict | None:
    """The V_MCG the cover headlines as the floor of V_EF; None when there is none.

    Parameters
    ----------
    vef_min_mps : float or None
        The highest predicted V_MCG of the campaign's V_MCG points [m/s CAS].
    governing_label : str or None
        The label of the point that gives it.
    flights : dict or None
        :func:`flighttest.report.flights_chapter.flights`.

    Returns
    -------
    dict or None
        The governing candidate (``kind``: ``predicted``, ``corrected`` (a build-up's flight-test V_MCG
        corrected to its standard conditions) or ``measured_only`` (as measured, the build-up has no
        corrected value); ``vmcg_mps``, ``vmcg_kt``, ``where``: the point's label or the build-up) with
        ``candidates``: every value considered, each with ``is_governing``, and the build-ups' V_MCG as
        measured (``kind`` ``measured``, ``governs`` false: at the as-flown conditions).
    """
    candidates = []
    if vef_min_mps is not None:
        candidates.append(_candidate("predicted", vef_min_mps, governing_label or ""))
    for g in (flights or {}).get("groups", []):
        corrected, measured = g["corrected"].get("vmcg_mps"), g["measured"].get("vmcg_mps")
        if corrected is not None:
            candidates.append(_candidate("corrected", corrected, g["group"]))
            if measured is not None:
                candidates.append(_candidate("measured", measured, g["group"]))
        elif measured is not None:
            candidates.append(_candidate("measured_only", measured, g["group"]))
    eligible = [c for c in candidates if c["governs"]]
    if not eligible:
        return None
    top = max(eligible, key=lambda c: c["vmcg_mps"])
    for c in candidates:
        c["is_governing"] = c is top
    return {**top, "candidates": candidates, "n_compared": len(eligible)}


def _air_values(record: dict) -> list[tuple[float, str]]:
    """A V_MCA or V_MCL point's solved values [m/s CAS], each with how it was found."""
    if record["kind"] == "vmcl":
        d = record.get("vmcl") or {}
        return [(d["V_mcl"], "static balance in the landing configuration")] \
            if d.get("status") == "ok" and d.get("V_mcl") is not None else []
    static, dynamic = record.get("vmca") or {}, record.get("vmca_dynamic") or {}
    values = []
    if static.get("status") == "ok" and static.get("V_mca_cas") is not None:
        values.append((static["V_mca_cas"], "static balance"))
    if dynamic.get("status") == "ok" and dynamic.get("V_mca_dynamic") is not None:
        values.append((dynamic["V_mca_dynamic"], f"simulated sudden failure, t_pd {dynamic.get('t_pd', 0.0):g} s"))
    return values


def governing_air(records: list[dict]) -> list[dict]:
    """The governing V_MCA and V_MCL of the campaign's points, each present kind one dict: ``kind``
    (``vmca``, ``vmcl``), ``v_mps``, ``v_kt``, ``how`` (the method that gave it), ``where`` (the point's
    label), ``n_points`` (the points of the kind) and ``simulated`` (whether a V_MCA point's simulated
    sudden failure gave a value to compare with the balances)."""
    out = []
    for kind in ("vmca", "vmcl"):
        points = [r for r in records if r["kind"] == kind]
        found = [(v, how, r.get("label") or r["point_id"]) for r in points for v, how in _air_values(r)]
        if not found:
            continue
        v, how, where = max(found, key=lambda f: f[0])
        out.append({"kind": kind, "v_mps": v, "v_kt": in_unit(v, KNOT), "how": how, "where": where,
                    "n_points": len(points), "simulated": any(how.startswith("simulated") for _, how, _ in found)})
    return out


def not_demonstrated(records: list[dict]) -> list[dict]:
    """The points that are not demonstrable, campaign order: ``kind``, ``where`` (label) and ``reason``."""
    return [{"kind": r["kind"], "where": r.get("label") or r["point_id"], "reason": result("message", r) or ""}
            for r in records if r["status"] == "not_demonstrable"]
