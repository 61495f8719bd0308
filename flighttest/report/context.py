"""Turn a run directory into the plain data a report shows.

:func:`build_context` reads the run directory (:func:`flighttest.rundir.store.read_run`: point records and
manifest) and the stored copies of the campaign and aircraft files (docs/contracts.md), and returns
nested dicts and lists of numbers and strings: no HTML, no figures. Numbers stay numbers, converted
to the units the report prints, the unit named in the key (``vmcg_kt`` is calibrated airspeed in
knots, ``beta_k_deg`` degrees). The templates format them; the tests check them as data.

Nothing is recomputed: each part comes from its module, :mod:`.conditions` (the test conditions,
labels and units from :mod:`flighttest.rundir.columns`), :mod:`.vmcg`, :mod:`.vmca`, :mod:`.vmca_dynamic_chapter`
and :mod:`.provenance`.
"""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path

from .. import __version__
from ..core.condition_keys import KEYS
from ..core.constants import BANK_LIMIT, DEVIATION_LIMIT, G0, VMC_TO_VSR_LIMIT
from ..core.technique import elevator_law_word
from ..plan.rules import RuleSet, stored_rule_set
from ..rundir.store import read_run
from ..units import FOOT, KNOT, POUND, in_unit
from . import (
    afm_chapter,
    configurations_chapter,
    cover_chapter,
    flights_chapter,
    matrix_chapter,
    provenance,
    uncertainty_chapter,
    vmca_chapter,
    vmca_dynamic_chapter,
    vmcg_chapter,
    vmcl_chapter,
)
from .conditions_chapter import condition_columns, conditions_section, result

__all__ = ["build_context", "records_context"]



def _criteria(vmcg_records: list[dict], vmca_records: list[dict], governing: dict, rules: RuleSet, out: Path,
              flights: dict | None) -> dict:
    """The limits the report checks against (of the campaign's rule set, :mod:`flighttest.plan.rules`,
    and as the points and the flown cuts' build-ups applied them) and the V_EF the V_MCG results ask for
    (25.107(a)(1): V_EF >= V_MCG)."""
    applied = {r["conditions"].get("deviation_limit_m", (r.get("vmcg") or {}).get("deviation_limit", DEVIATION_LIMIT))
               for r in vmcg_records}
    applied |= {g["deviation_limit_m"] for g in (flights or {}).get("groups", []) if g.get("deviation_limit_m") is not None}
    limits = sorted(applied or {DEVIATION_LIMIT})
    banks = sorted({r["conditions"]["bank_deg"] for r in vmca_records if r["conditions"].get("bank_deg") is not None})
    # a point that names no bank: the lowest V_MCA over 0 .. its bank limit (a record older than the
    # free bank named 5 deg)
    bank_limits = sorted({r["conditions"].get("bank_limit_deg", math.degrees(BANK_LIMIT)) for r in vmca_records
                          if r["conditions"].get("bank_deg") is None})
    top = max((g for g in governing.values() if g["status"] == "ok"), key=lambda g: g["vmcg_mps"], default=None)
    vef_min = top["vmcg_mps"] if top else None
    labels = {r["point_id"]: r.get("label") or r["point_id"] for r in vmcg_records}
    return {
        "vmca_dynamic": vmca_dynamic_chapter.criteria(vmca_records),
        "deviation_limits_m": limits,
        "deviation_limits_ft": [v / FOOT for v in limits],
        "deviation_limits": cover_chapter.deviation_limits(limits, rules, out) if applied else [],
        "pedal_force_N": rules.pedal_force.value,
        "pedal_force_lbf": rules.pedal_force.value / (POUND * G0),  # 1 lbf = 1 lb x standard gravity
        # the force the simulated rudder was held to, where the aircraft gives the pedal-force relation
        "pedal_force_applied_N": sorted({p["pedal_force_limit"] for r in vmcg_records
                                         if (p := (r.get("vmcg") or {}).get("peaks") or {}).get("pedal_force_limit")}),
        "banks_deg": banks,
        "bank_limits_deg": bank_limits,
        "vsr_factor": VMC_TO_VSR_LIMIT,  # what meets_113_vsr checks; a requirement only where the rule set says
        "vsr_required": rules.vsr_factor.value is not None,
        "rules": {"name": rules.name, "title": rules.title,
                  **{k: getattr(rules, k).citation for k in ("deviation_limit", "pedal_force", "bank", "vsr_factor")}},
        "vef_min_kt": in_unit(vef_min, KNOT),
        "vef_min_mps": vef_min,
        "vef_min_label": labels[top["point_id"]] if top else None,
    }


#: The test-technique conditions the method text describes.
_TECHNIQUE = ("rudder_input", "elevator_law", "aileron_law", "recovery_law", "engine_failure")


def _technique(vmcg_records: list[dict]) -> dict:
    """The laws the V_MCG points used: for each law, its values with their number of points (most used
    first), and the ramp rates [deg/s]; the method text says which law each point used when they differ.
    An elevator law is named by its current word (``hold_nose_load`` -> ``unload_nose_wheel``)."""
    laws = {}
    for key in _TECHNIQUE:  # a record written before the key existed ran with its legacy value
        counts = Counter(elevator_law_word(r["conditions"].get(key) or KEYS[key].legacy) if key == "elevator_law"
                         else r["conditions"].get(key) or KEYS[key].legacy for r in vmcg_records)
        laws[key] = [{"value": v, "n_points": n} for v, n in counts.most_common()]
    rates = sorted({r["conditions"]["rudder_rate_deg_s"] for r in vmcg_records
                    if r["conditions"].get("rudder_input") == "ramp" and r["conditions"].get("rudder_rate_deg_s")})
    factors = sorted({r["conditions"].get("runway_friction_factor") or 1.0 for r in vmcg_records})
    return {**laws, "rudder_rates_deg_s": rates, "runway_friction_factors": factors,
            "n_points": len(vmcg_records)}


def _failed(records: list[dict]) -> list[dict]:
    """Every point that is not ok, with the reason."""
    return [{"point_id": r["point_id"], "kind": r["kind"], "status": r["status"], "label": r.get("label") or "",
             "reason": vmcg_chapter.status_text(r) if r["kind"] == "vmcg" else (result("message", r) or "")}
            for r in records if r["status"] != "ok"]


def build_context(out_dir: str | Path) -> dict:
    """Everything a report of the run directory ``out_dir`` shows, as plain data.

    Parameters
    ----------
    out_dir : str or Path
        A run directory (docs/contracts.md).

    Returns
    -------
    dict
        Keys: ``title``, ``aircraft``, ``cover``, ``criteria``, ``technique``, ``conditions``, ``table1``,
        ``details``, ``details_left_out``, ``matrix``, ``vmca``, ``vmca_dynamic`` (None without a simulated
        V_MCA), ``vmcl`` (None without vmcl points), ``configurations`` (None with one
        configuration), ``failed``, ``flights`` (None without flown cuts), ``afm`` (None without AFM
        tables), ``uncertainty`` (None without an uncertainty section; its sample and bound points are
        left out of the other keys), ``manifest``. Speeds in
        knots are calibrated airspeeds (KCAS) unless a key says ``ktas``.

    Raises
    ------
    flighttest.errors.InputError
        If ``out_dir`` is not a readable run directory.
    """
    out = Path(out_dir)
    records, manifest = read_run(out)
    generated = uncertainty_chapter.generated_ids(out)
    context = records_context([r for r in records if r["point_id"] not in generated], manifest, out)
    context["uncertainty"] = uncertainty_chapter.uncertainty(out, records)
    return context


def records_context(records: list[dict], manifest: dict, out: Path) -> dict:
    """:func:`build_context` of the ``records`` and ``manifest`` read from ``out``."""
    vmcg_records = [r for r in records if r["kind"] == "vmcg"]
    vmca_records = [r for r in records if r["kind"] == "vmca"]
    aircraft = provenance.aircraft(out)

    vmcg_columns, vmcg_constant = condition_columns(vmcg_records) if vmcg_records else ([], [])
    vmca_columns, vmca_constant = condition_columns(vmca_records) if vmca_records else ([], [])
    vmcl_records = [r for r in records if r["kind"] == "vmcl"]
    vmcl_columns, vmcl_constant = condition_columns(vmcl_records) if vmcl_records else ([], [])
    governing = vmcg_chapter.governing_points(vmcg_records)
    details, n_left_out = vmcg_chapter.details(vmcg_records, governing, out)

    runs = manifest.get("runs") or [{}]
    last_run = runs[-1] if isinstance(runs[-1], dict) else {}
    started = last_run.get("finished") or last_run.get("started") or manifest.get("finished") or manifest.get("started") or ""
    flights = flights_chapter.flights(out, manifest)
    criteria = _criteria(vmcg_records, vmca_records, governing, stored_rule_set(out / "campaign.yaml"), out, flights)
    return {
        "title": provenance.campaign_title(out, manifest),
        "aircraft": aircraft,
        "cover": {
            "aircraft_name": aircraft["name"] or "aircraft file not stored",
            "run_date": str(started)[:10],
            "flighttest_version": __version__,
            "run_version": (manifest.get("versions") or {}).get("flighttest"),
            "hashes": provenance.hashes(manifest),
            "n_points": len(records),
            "n_vmcg": len(vmcg_records),
            "n_vmca": len(vmca_records),
            "n_vmcl": len(vmcl_records),
            "status_counts": dict(sorted(Counter(r["status"] for r in records).items())),
            "run_dir": str(out.resolve()),
            "governing": cover_chapter.governing_result(criteria["vef_min_mps"], criteria["vef_min_label"], flights),
            "governing_air": cover_chapter.governing_air(records),
            "not_demonstrated": cover_chapter.not_demonstrated(records),
        },
        "criteria": criteria,
        "technique": _technique(vmcg_records),
        "conditions": {
            "vmcg": conditions_section(vmcg_records, vmcg_columns, vmcg_constant),
            "vmca": conditions_section(vmca_records, vmca_columns, vmca_constant),
            "vmcl": conditions_section(vmcl_records, vmcl_columns, vmcl_constant),
        },
        "table1": vmcg_chapter.table1(vmcg_records, [c for c in vmcg_columns if c["key"] != "t_pd_s"], governing),
        "details": details,
        "details_left_out": n_left_out,
        "matrix": matrix_chapter.matrix(vmcg_records, vmcg_columns, governing),
        "vmca": vmca_chapter.vmca(vmca_records),
        "vmca_points": vmca_chapter.single_weights(vmca_records),
        "vmca_dynamic": vmca_dynamic_chapter.vmca_dynamic(vmca_records),
        "vmcl": vmcl_chapter.vmcl(vmcl_records),
        "configurations": configurations_chapter.comparison(records),
        "failed": _failed(records),
        "flights": flights,
        "afm": afm_chapter.afm(out),
        "uncertainty": None,  # the samples are left out of ``records``: build_context adds the chapter
        "manifest": provenance.manifest_rows(manifest),
    }
