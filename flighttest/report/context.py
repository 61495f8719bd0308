"""Turn a run directory into the plain data a report shows.

:func:`build_context` reads ``points/*.json``, ``manifest.json`` and the stored copies of the
campaign and aircraft files (docs/contracts.md) and returns nested dicts and lists of numbers and
strings: no HTML, no figures. Numbers stay numbers, converted to the units the report prints, the
unit named in the key (``vmcg_kt`` is calibrated airspeed in knots, ``beta_k_deg`` degrees). The
templates format them; the tests check them as data.

Which points get a detail page: every V_MCG point of a small campaign; in a larger one only the
governing point of each configuration (the highest V_MCG over weight and CG, the values 25.149(e)
asks for) and every point that did not demonstrate control.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from pathlib import Path
from typing import Any

import yaml

from .. import __version__
from ..aircraft import load_aircraft
from ..constants import DEVIATION_LIMIT, PEDAL_FORCE_LIMIT
from ..errors import InputError
from ..store import read_run
from ..units import DIMENSIONS, UnitError, from_si, registry

__all__ = ["build_context", "governing_points", "DETAIL_ALL_MAX", "DETAIL_MAX"]

#: A campaign with at most this many V_MCG points gets a detail page for every point.
DETAIL_ALL_MAX = 12
#: Most detail pages in a larger campaign (see :func:`_select_details`).
DETAIL_MAX = 12
#: Largest campaign whose points are all listed in the conditions and comparison tables.
LIST_ALL_MAX = 40
#: Longest manifest table or list shown in full in the report.
MANIFEST_ITEMS_MAX = 12
#: 25.149(c): V_MC may not exceed this multiple of the reference stall speed V_SR.
VSR_FACTOR = 1.13

# Condition columns the report knows: key -> (label, display unit, converter from SI, digits).
# Keys not listed here are shown under their own name, unconverted.
_CONDITIONS: dict[str, tuple[str, str, Any, int]] = {
    "weight_kg": ("Weight", "kg", None, 0),
    "cg_mac_percent": ("CG", "% MAC", None, 1),
    "altitude_m": ("Pressure altitude", "ft", "ft", 0),
    "delta_isa_K": ("ISA deviation", "K", None, 1),
    "temperature_K": ("OAT", "°C", "degC", 1),
    "t_pd_s": ("t_pd", "s", None, 2),
    "failed_engine_requested": ("Failed engine", "", None, 0),
    "failed_engine": ("Failed engine", "", None, 0),
    "wind_speed_mps": ("Wind", "kt", "kt", 1),
    "wind_from_deg": ("Wind from", "deg", None, 0),
    "rolling_friction": ("Rolling friction", "", None, 3),
    "nose_wheel": ("Nose wheel", "", None, 0),
    "rotation_speed_mps": ("V_R", "KCAS", "kt", 1),
    "deviation_limit_m": ("Deviation limit", "m", None, 2),
    "deviation_at": ("Deviation at", "", None, 0),
    "bank_deg": ("Bank", "deg", None, 1),
    "thrust_N": ("Asymmetric thrust", "kN", "kN", 1),
}
# Conditions that a configuration does not include: 25.149(e) takes the most unfavourable of them.
_NOT_CONFIGURATION = ("weight_", "mass_", "cg_", "failed_engine")
# Matrix factors in the order the summaries use them.
_FACTORS = ("weight_kg", "cg_mac_percent", "t_pd_s", "altitude_m", "delta_isa_K")


def _kt(v: float | None) -> float | None:
    return None if v is None else from_si(v, "kt")


def _deg(a: float | None) -> float | None:
    return None if a is None else math.degrees(a)


def _diff(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None else a - b


def _condition_columns(records: list[dict]) -> tuple[list[dict], list[dict]]:
    """Split the condition keys of ``records`` into varying columns and constant values."""
    keys: list[str] = []
    for record in records:
        for key in record["conditions"]:
            if key not in keys:
                keys.append(key)
    order = {k: i for i, k in enumerate(_CONDITIONS)}
    keys.sort(key=lambda k: order.get(k, len(order)))
    varying, constant = [], []
    for key in keys:
        values = [r["conditions"].get(key) for r in records]
        label, unit, _, digits = _CONDITIONS.get(key, (key, "", None, 3))
        column = {"key": key, "label": label, "unit": unit, "digits": digits}
        if len({json.dumps(v) for v in values}) > 1:
            varying.append(column)
        else:
            constant.append({**column, "value": _display(key, values[0])})
    return varying, constant


def _display(key: str, value: Any) -> Any:
    """A condition value in its display unit (numbers stay numbers)."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or key not in _CONDITIONS:
        return value
    converter = _CONDITIONS[key][2]
    if converter == "degC":
        return value - 273.15
    return from_si(value, converter) if converter else value


def _conditions_section(records: list[dict], columns: list[dict], constant: list[dict]) -> dict:
    """Test conditions: values common to all points, the levels of each varying condition and,
    for a campaign of at most :data:`LIST_ALL_MAX` points, one row per point."""
    levels = []
    for c in columns:
        values = {json.dumps(_display(c["key"], r["conditions"].get(c["key"]))) for r in records}
        decoded = [json.loads(v) for v in values]
        levels.append({**c, "values": sorted(decoded, key=lambda v: (v is None, str(type(v)), v if v is not None else 0))})
    rows = [{"point_id": r["point_id"], "label": r.get("label") or "", "values": _conditions_row(r, columns)}
            for r in records] if len(records) <= LIST_ALL_MAX else []
    return {"n_points": len(records), "columns": columns, "constant": constant, "levels": levels, "rows": rows}


def _conditions_row(record: dict, columns: list[dict]) -> list[Any]:
    return [_display(c["key"], record["conditions"].get(c["key"])) for c in columns]


def _configuration(record: dict) -> tuple:
    return tuple(sorted(
        (k, json.dumps(v)) for k, v in record["conditions"].items() if not k.startswith(_NOT_CONFIGURATION)
    ))


def governing_points(records: list[dict]) -> dict[tuple, dict]:
    """The governing V_MCG point of each configuration.

    A configuration is a set of equal conditions apart from weight, CG and failed engine. Its
    governing point is the one with the highest V_MCG; a point that did not demonstrate control
    governs over any that did (its configuration has no V_MCG).

    Parameters
    ----------
    records : list of dict
        V_MCG point records.

    Returns
    -------
    dict
        configuration key -> ``{"point_id", "status", "vmcg_mps", "n_points", "n_failed"}``.
    """
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for record in records:
        groups[_configuration(record)].append(record)
    out = {}
    for key, group in groups.items():
        failed = [r for r in group if r["status"] != "ok"]
        if failed:
            top = failed[0]
        else:
            top = max(group, key=lambda r: r["vmcg"]["V_mcg"])
        out[key] = {
            "point_id": top["point_id"],
            "status": top["status"],
            "vmcg_mps": (top.get("vmcg") or {}).get("V_mcg"),
            "n_points": len(group),
            "n_failed": len(failed),
        }
    return out


def _status_text(record: dict) -> str:
    if record["status"] == "error":
        return f"error: {record.get('error') or 'no message'}"
    vmcg = record.get("vmcg") or {}
    if record["status"] == "not_demonstrable":
        return vmcg.get("reason") or "control not demonstrable"
    d_max, limit = vmcg.get("d_max"), vmcg.get("deviation_limit", DEVIATION_LIMIT)
    if d_max is None:
        return "demonstrated"
    return f"demonstrated: d_max {d_max:.2f} m ≤ {limit:g} m"


def _table1_row(record: dict, columns: list[dict]) -> dict:
    vmcg = record.get("vmcg") or {}
    balance = record.get("balance") or {}
    V_dyn = vmcg.get("V_mcg") if record["status"] == "ok" else None
    V_bal = balance.get("V_mcg") if balance.get("status") == "ok" else None
    return {
        "point_id": record["point_id"],
        "label": record.get("label") or record["point_id"],
        "conditions": _conditions_row(record, columns),
        "t_pd_s": record["conditions"].get("t_pd_s"),
        "status": record["status"],
        "status_text": _status_text(record),
        "dynamic_mps": V_dyn,
        "dynamic_kt": _kt(V_dyn),
        "d_max_m": vmcg.get("d_max") if V_dyn is not None else None,
        "balance_status": balance.get("status"),
        "balance_method": balance.get("method"),
        "balance_reason": balance.get("reason") or "",
        "balance_mps": V_bal,
        "balance_kt": _kt(V_bal),
        "beta_k_deg": _deg(balance.get("beta_k")) if V_bal is not None else None,
        "diff_mps": _diff(V_dyn, V_bal),
        "diff_kt": _diff(_kt(V_dyn), _kt(V_bal)),
        "reference": _reference_row(record.get("reference"), record["status"], V_dyn, V_bal, balance.get("beta_k")),
    }


def _reference_row(ref: dict | None, status: str, V_dyn: float | None, V_bal: float | None,
                   beta_k: float | None) -> dict | None:
    """The point's published values beside ours, with the differences (ours - published)."""
    if not ref:
        return None
    beta_deg = abs(_deg(beta_k)) if beta_k is not None and V_bal is not None else None
    return {
        "source": ref["source"],
        "dynamic_mps": ref.get("vmcg_mps"),
        "not_demonstrable": ref.get("vmcg_not_demonstrable", False),
        "dynamic_diff_mps": _diff(V_dyn, ref.get("vmcg_mps")),
        "status_agrees": (status == "not_demonstrable") == ref.get("vmcg_not_demonstrable", False),
        "balance_mps": ref.get("vmcg_balance_mps"),
        "balance_diff_mps": _diff(V_bal, ref.get("vmcg_balance_mps")),
        "beta_k_deg": ref.get("beta_k_balance_deg"),
        "beta_k_diff_deg": _diff(beta_deg, ref.get("beta_k_balance_deg")),
    }


def _run_rows(vmcg: dict) -> list[dict]:
    rows = []
    for run in vmcg.get("runs") or []:
        rows.append({
            "V_ef_mps": run["V_ef"], "V_ef_kt": _kt(run["V_ef"]), "outcome": run["outcome"],
            "d_max_m": run["d_max"], "x_d_max_m": run.get("x_d_max"), "t_d_max_s": run.get("t_d_max"),
            "d_max_main_gear_m": run.get("d_max_main_gear"), "ended_by": run.get("ended_by"),
            "t_end_s": run.get("t_end"), "V_end_kt": _kt(run.get("V_end")),
        })
    return rows


def _detail(record: dict, out: Path, why: str) -> dict:
    vmcg = record.get("vmcg") or {}
    history = out / "histories" / f"{record['point_id']}.parquet"
    window = vmcg.get("window")
    conditions = [
        {"label": _CONDITIONS.get(k, (k,))[0], "unit": _CONDITIONS.get(k, ("", ""))[1],
         "digits": _CONDITIONS.get(k, ("", "", None, 3))[3], "value": _display(k, v)}
        for k, v in record["conditions"].items()
    ]
    governing = vmcg.get("governing")
    return {
        "point_id": record["point_id"],
        "label": record.get("label") or record["point_id"],
        "why": why,
        "status": record["status"],
        "status_text": _status_text(record),
        "conditions": conditions,
        "t_pd_s": record["conditions"].get("t_pd_s"),
        "failed_engine": vmcg.get("failed_engine") or record["conditions"].get("failed_engine"),
        "vmcg_mps": vmcg.get("V_mcg") if record["status"] == "ok" else None,
        "vmcg_kt": _kt(vmcg.get("V_mcg")) if record["status"] == "ok" else None,
        "deviation_limit_m": vmcg.get("deviation_limit", record["conditions"].get("deviation_limit_m", DEVIATION_LIMIT)),
        "window_mps": list(window) if window else None,
        "window_kt": [_kt(v) for v in window] if window else None,
        "tolerance_mps": vmcg.get("tolerance"),
        "governing": None if not governing else {
            "V_ef_kt": _kt(governing["V_ef"]), "d_max_m": governing["d_max"], "x_d_max_m": governing.get("x_d_max"),
            "t_d_max_s": governing.get("t_d_max"), "d_max_main_gear_m": governing.get("d_max_main_gear"),
            "ended_by": governing.get("ended_by"), "V_end_kt": _kt(governing.get("V_end")),
        },
        "runs": _run_rows(vmcg),
        "history_path": str(history) if history.is_file() else None,
        "error": record.get("error"),
    }


def _detail_order(detail: dict) -> list:
    """Order of the detail pages: by condition values (weight, CG, ..., t_pd last)."""
    values = {c["label"]: c["value"] for c in detail["conditions"]}
    t_pd = values.pop("t_pd", None)
    return [(0, v) if isinstance(v, (int, float)) else (1, str(v)) for v in values.values()] + [(0, t_pd or 0.0)]


def _select_details(vmcg_records: list[dict], governing: dict) -> tuple[list[tuple[dict, str]], int]:
    """Which V_MCG points get a detail page, and why; and how many candidates the cap left out.

    A small campaign shows every point. A larger one shows, within :data:`DETAIL_MAX` pages, the
    configurations without a V_MCG (one point each, at most half the pages) and the governing
    points with the highest V_MCG (those set V_EF under 25.107(e)).
    """
    if len(vmcg_records) <= DETAIL_ALL_MAX:
        return [(r, "every point of a small campaign") for r in vmcg_records], 0
    by_id = {r["point_id"]: r for r in vmcg_records}
    ok = sorted((g for g in governing.values() if g["status"] == "ok"), key=lambda g: -g["vmcg_mps"])
    failed = [g for g in governing.values() if g["status"] != "ok"]
    n_failed = min(len(failed), max(DETAIL_MAX // 2, DETAIL_MAX - len(ok)))
    chosen = [(by_id[g["point_id"]], "a configuration that did not demonstrate control") for g in failed[:n_failed]]
    chosen += [(by_id[g["point_id"]], f"governing point of its configuration (V_MCG rank {i + 1} of {len(ok)})")
               for i, g in enumerate(ok[:DETAIL_MAX - len(chosen)])]
    return chosen, len(ok) + len(failed) - len(chosen)


def _matrix(vmcg_records: list[dict], columns: list[dict], governing: dict) -> dict | None:
    """Summaries of a V_MCG matrix: points per factor and pivot tables of V_MCG [KCAS]."""
    varying = [c["key"] for c in columns]
    factors = [k for k in _FACTORS if k in varying]
    if len(factors) < 2:
        return None
    labels = {c["key"]: c for c in columns}
    points = []
    for r in vmcg_records:
        V = (r.get("vmcg") or {}).get("V_mcg") if r["status"] == "ok" else None
        points.append({"status": r["status"], "vmcg_kt": _kt(V),
                       **{k: _display(k, r["conditions"].get(k)) for k in factors}})
    col_factor = "t_pd_s" if "t_pd_s" in factors else factors[-1]
    row_factors = [k for k in ("weight_kg", "cg_mac_percent") if k in factors and k != col_factor]
    group_factors = [k for k in varying if k not in row_factors and k != col_factor]
    col_values = sorted({p[col_factor] for p in points})
    pivots: dict[tuple, dict] = {}
    for r, p in zip(vmcg_records, points):
        gkey = tuple(_display(k, r["conditions"].get(k)) for k in group_factors)
        rkey = tuple(p[k] for k in row_factors)
        table = pivots.setdefault(gkey, {})
        table.setdefault(rkey, {})[p[col_factor]] = {"vmcg_kt": p["vmcg_kt"], "status": p["status"]}
    tables = []
    for gkey in sorted(pivots, key=lambda k: [str(x) if isinstance(x, str) else x for x in k]):
        rows = [{"keys": list(rkey), "cells": [pivots[gkey][rkey].get(v) for v in col_values]}
                for rkey in sorted(pivots[gkey])]
        tables.append({"group": [{**labels[k], "value": v} for k, v in zip(group_factors, gkey)], "rows": rows})
    by_id = {r["point_id"]: r for r in vmcg_records}
    governing_rows = []
    for g in governing.values():
        r = by_id[g["point_id"]]
        governing_rows.append({
            "point_id": g["point_id"], "status": g["status"], "vmcg_kt": _kt(g["vmcg_mps"]), "vmcg_mps": g["vmcg_mps"],
            "conditions": _conditions_row(r, columns), "n_points": g["n_points"], "n_failed": g["n_failed"],
        })
    governing_rows.sort(key=lambda g: [x if isinstance(x, (int, float)) else str(x) for x in g["conditions"]])
    return {
        "factors": [labels[k] for k in factors],
        "points": points,
        "column": {**labels[col_factor], "values": col_values},
        "row_columns": [labels[k] for k in row_factors],
        "tables": tables,
        "governing": governing_rows,
    }


def _vmca_group(records: list[dict], aircraft_path: Path) -> dict:
    """One V_MCA sweep: the points of one configuration (all conditions but weight equal)."""
    rows = []
    for r in sorted(records, key=lambda r: r["conditions"].get("weight_kg", 0.0)):
        v = r.get("vmca") or {}
        ok = r["status"] == "ok" and v.get("status", "ok") == "ok"
        w = r["conditions"].get("weight_kg")
        rows.append({
            "point_id": r["point_id"], "status": r["status"] if ok else (v.get("status") or r["status"]),
            "reason": v.get("reason") or r.get("error") or "",
            "weight_kg": w, "weight_lb": from_si(w, "lb") if w is not None else None,
            "branch": v.get("branch") if ok else None,
            "vmca_ktas": _kt(v.get("V_mca_tas")) if ok else None,
            "vmca_kcas": _kt(v.get("V_mca_cas")) if ok else None,
            "vmca_cas_mps": v.get("V_mca_cas") if ok else None,
            "vstall_ktas": _kt(v.get("V_stall_tas")),
            "vstall_kcas": _kt(v.get("V_stall_cas")),
            "ratio_to_stall": v.get("ratio_to_stall") if ok else None,
            "meets_113_vsr": v.get("meets_113_vsr") if ok else None,
            "beta_deg": _deg(v.get("beta")) if ok else None,
            "rudder_deg": _deg(v.get("delta_r")) if ok else None,
            "aileron_deg": _deg(v.get("delta_a")) if ok else None,
            "thrust_kN": v["thrust"] / 1e3 if v.get("thrust") is not None else None,
            "vmca_tas_mps": v.get("V_mca_tas") if ok else None,
            "vstall_tas_mps": v.get("V_stall_tas"),
            "vstall_cas_mps": v.get("V_stall_cas"),
        })
    branches = []
    for name in ("rudder_limited", "aileron_limited"):
        sel = [row for row in rows if row["branch"] == name]
        if sel:
            branches.append({
                "branch": name, "n_points": len(sel),
                "weight_min_lb": min(s["weight_lb"] for s in sel), "weight_max_lb": max(s["weight_lb"] for s in sel),
                "weight_min_kg": min(s["weight_kg"] for s in sel), "weight_max_kg": max(s["weight_kg"] for s in sel),
                "vmca_min_kcas": min(s["vmca_kcas"] for s in sel), "vmca_max_kcas": max(s["vmca_kcas"] for s in sel),
                "ratio_min": min(s["ratio_to_stall"] for s in sel), "ratio_max": max(s["ratio_to_stall"] for s in sel),
            })
    # the crossover lies between the heaviest rudder-limited and the lightest aileron-limited weight
    crossover = None
    ok_rows = [row for row in rows if row["branch"]]
    for a, b in zip(ok_rows, ok_rows[1:]):
        if a["branch"] != b["branch"]:
            crossover = {"below_kg": a["weight_kg"], "above_kg": b["weight_kg"],
                         "below_lb": a["weight_lb"], "above_lb": b["weight_lb"],
                         "below_branch": a["branch"], "above_branch": b["branch"]}
            break
    if crossover is not None:
        exact = _exact_crossover(records[0]["conditions"], aircraft_path)
        crossover.update(exact_kg=exact, exact_lb=from_si(exact, "lb") if exact is not None else None)
    failing = [row for row in rows if row["meets_113_vsr"] is False]
    constant = [c for c in _condition_columns(records)[1] if c["key"] != "weight_kg"]
    return {
        "conditions": constant,
        "rows": rows,
        "branches": branches,
        "crossover": crossover,
        "n_fail_113": len(failing),
        "n_no_solution": sum(1 for row in rows if row["branch"] is None),
        "max_vmca_kcas": max((row["vmca_kcas"] for row in ok_rows), default=None),
        # the columns of flighttest.air.vmca_sweep, which plot_vmca_weight draws
        "sweep": [
            {"weight_kg": row["weight_kg"], "weight_lb": row["weight_lb"], "branch": row["branch"],
             "vmca_tas_mps": row["vmca_tas_mps"], "vmca_kt": row["vmca_ktas"], "vmca_cas_mps": row["vmca_cas_mps"],
             "beta_deg": row["beta_deg"], "rudder_deg": row["rudder_deg"], "aileron_deg": row["aileron_deg"],
             "vstall_tas_mps": row["vstall_tas_mps"], "vstall_kt": row["vstall_ktas"],
             "vstall_cas_mps": row["vstall_cas_mps"],
             "ratio_to_stall": row["ratio_to_stall"], "meets_113_vsr": row["meets_113_vsr"],
             "status": "ok" if row["branch"] else "no_solution", "reason": row["reason"]}
            for row in rows
        ],
    }


def _exact_crossover(conditions: dict, aircraft_path: Path) -> float | None:
    """Crossover mass [kg] of the branches by the closed form of :func:`flighttest.air.crossover_mass`.

    A direct solve of eqs 1-3 with both surfaces at their limits, from the stored aircraft file and
    the point's conditions (not a recomputation of any point); None when it cannot be evaluated.
    """
    from ..air import crossover_mass
    from ..conditions import AirConditions

    try:
        aircraft = load_aircraft(aircraft_path)
        thrust = conditions.get("thrust_N")
        cond = AirConditions(
            mass=conditions["weight_kg"], bank=math.radians(conditions.get("bank_deg", 5.0)),
            altitude=conditions.get("altitude_m", 0.0), delta_isa=conditions.get("delta_isa_K", 0.0),
            failed_engine=conditions.get("failed_engine_requested") or conditions.get("failed_engine") or "critical",
            thrust=thrust,
        )
        return crossover_mass(aircraft, cond)
    except (InputError, KeyError, ValueError):
        return None


def _vmca(records: list[dict], aircraft_path: Path) -> list[dict]:
    """The V_MCA sweeps of a campaign, one per configuration (conditions other than weight)."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in records:
        key = tuple(sorted((k, json.dumps(v)) for k, v in r["conditions"].items()
                           if k not in ("weight_kg", "temperature_K")))
        groups[key].append(r)
    return [_vmca_group(group, aircraft_path) for _, group in sorted(groups.items())]


def _si_unit(text: str) -> str:
    """The SI unit flighttest stores a quantity string in (``"150 kt"`` -> ``"m/s"``).

    pint counts angles as dimensionless, so the power of the angle units is read from the
    string's units and the rest matched against :data:`flighttest.units.DIMENSIONS`.
    """
    ureg = registry()
    try:
        quantity = ureg.Quantity(text.replace("^", "**"))
    except Exception:  # noqa: BLE001 - not a quantity string: shown as given
        return ""
    if not isinstance(quantity, ureg.Quantity):
        return ""
    angle_power = sum(p for u, p in quantity.unit_items() if u in ("degree", "radian", "arcminute", "arcsecond"))
    if angle_power:
        return {1: "rad", -1: "1/rad"}.get(angle_power, f"rad^{angle_power:g}")
    if quantity.dimensionless:
        return ""
    for name, (unit, _) in DIMENSIONS.items():
        if name != "temperature_difference" and unit and ureg.Quantity(1.0, unit).dimensionality == quantity.dimensionality:
            return unit.replace("**", "^")
    return ""


def _flatten(data: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(data, dict):
        return [item for k, v in data.items() for item in _flatten(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(data, list) and data and all(isinstance(v, dict) for v in data):
        return [item for i, v in enumerate(data) for item in _flatten(v, f"{prefix}.{i}")]
    return [(prefix, data)]


def _aircraft(out: Path) -> dict:
    """The aircraft file as stored with the run: each value as given and as used (SI)."""
    path = out / "aircraft.yaml"
    if not path.is_file():
        return {"stored": False, "name": None, "description": "", "rows": [], "problem": "no aircraft.yaml in the run directory"}
    raw = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    try:
        model = load_aircraft(path).model_dump()
        problem = ""
    except (InputError, UnitError) as exc:
        model, problem = {}, str(exc)
    used = dict(_flatten(model))
    rows = []
    for key, given in _flatten(raw):
        if key in ("format", "name", "description"):
            continue
        si = used.get(key)
        if isinstance(given, list):
            unit = _si_unit(str(given[0])) if given and isinstance(given[0], str) else ""
            given = ", ".join(str(g) for g in given)
        else:
            unit = _si_unit(given) if isinstance(given, str) else ""
        if isinstance(si, list):
            si = ", ".join(f"{v:.6g}" for v in si)
        section, _, name = key.partition(".")
        rows.append({"section": section, "name": name or section, "given": given, "si": si, "unit": unit})
    return {"stored": True, "name": raw.get("name"), "description": raw.get("description", ""), "rows": rows,
            "problem": problem}


def _campaign_title(out: Path, manifest: dict) -> str:
    path = out / "campaign.yaml"
    if path.is_file():
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError:
            data = None
        if isinstance(data, dict) and data.get("title"):
            return str(data["title"])
    return str(manifest.get("title") or manifest.get("campaign", {}).get("title") or out.name)


def _hashes(manifest: dict) -> list[dict]:
    """Input-file hashes and the run id for the cover (the per-point hashes stay in the manifest)."""
    out = [{"name": f"{k} sha256", "value": str(manifest[k]["sha256"])}
           for k in ("campaign", "aircraft") if isinstance(manifest.get(k), dict) and manifest[k].get("sha256")]
    if manifest.get("run_id"):
        out.append({"name": "run id", "value": str(manifest["run_id"])})
    return out


def _manifest_rows(data: Any, prefix: str = "") -> list[dict]:
    """The manifest flattened to key/value rows; long tables and lists (per-point hashes and
    timings) are summarised, they stay in manifest.json."""
    if isinstance(data, dict) and len(data) > MANIFEST_ITEMS_MAX:
        return [{"key": prefix, "value": f"{len(data)} entries (see manifest.json)"}]
    if isinstance(data, list) and len(data) > MANIFEST_ITEMS_MAX:
        return [{"key": prefix, "value": f"{len(data)} items (see manifest.json)"}]
    if isinstance(data, dict):
        return [row for k, v in data.items() for row in _manifest_rows(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(data, list) and any(isinstance(v, (dict, list)) for v in data):
        return [row for i, v in enumerate(data) for row in _manifest_rows(v, f"{prefix}.{i}")]
    if isinstance(data, list):
        return [{"key": prefix, "value": " ".join(str(v) for v in data) if prefix.endswith("command") else ", ".join(str(v) for v in data)}]
    return [{"key": prefix, "value": data}]


def build_context(out_dir: str | Path) -> dict:
    """Everything a report of the run directory ``out_dir`` shows, as plain data.

    Parameters
    ----------
    out_dir : str or Path
        A run directory (docs/contracts.md).

    Returns
    -------
    dict
        Keys: ``title``, ``aircraft``, ``cover``, ``criteria``, ``conditions``, ``table1``,
        ``details``, ``matrix``, ``vmca``, ``failed``, ``manifest``, ``points``. Speeds in knots are
        calibrated airspeeds (KCAS) unless a key says ``ktas``.

    Raises
    ------
    flighttest.errors.InputError
        If ``out_dir`` is not a readable run directory.
    """
    out = Path(out_dir)
    records, manifest = read_run(out)
    vmcg_records = [r for r in records if r["kind"] == "vmcg"]
    vmca_records = [r for r in records if r["kind"] == "vmca"]
    aircraft = _aircraft(out)

    vmcg_columns, vmcg_constant = _condition_columns(vmcg_records) if vmcg_records else ([], [])
    vmca_columns, vmca_constant = _condition_columns(vmca_records) if vmca_records else ([], [])
    table1_columns = [c for c in vmcg_columns if c["key"] != "t_pd_s"]
    governing = governing_points(vmcg_records)
    detail_records, n_left_out = _select_details(vmcg_records, governing)
    governing_ids = {g["point_id"] for g in governing.values()}

    table1_source = vmcg_records if len(vmcg_records) <= LIST_ALL_MAX else [
        r for r in vmcg_records if r["point_id"] in governing_ids]
    table1 = [_table1_row(r, table1_columns) for r in table1_source]
    table1.sort(key=lambda row: ([x if isinstance(x, (int, float)) else str(x) for x in row["conditions"]],
                                 row["t_pd_s"] if row["t_pd_s"] is not None else -1.0))

    limits = sorted({r["conditions"].get("deviation_limit_m", (r.get("vmcg") or {}).get("deviation_limit", DEVIATION_LIMIT))
                     for r in vmcg_records} or {DEVIATION_LIMIT})
    banks = sorted({r["conditions"]["bank_deg"] for r in vmca_records if r["conditions"].get("bank_deg") is not None})
    ok_vmcg = [g for g in governing.values() if g["status"] == "ok"]
    status_counts = defaultdict(int)
    for r in records:
        status_counts[r["status"]] += 1

    runs = manifest.get("runs") or [{}]
    last_run = runs[-1] if isinstance(runs[-1], dict) else {}
    started = last_run.get("finished") or last_run.get("started") or manifest.get("finished") or manifest.get("started") or ""
    return {
        "title": _campaign_title(out, manifest),
        "aircraft": aircraft,
        "cover": {
            "aircraft_name": aircraft["name"] or "aircraft file not stored",
            "run_date": str(started)[:10],
            "flighttest_version": __version__,
            "run_version": (manifest.get("versions") or {}).get("flighttest"),
            "hashes": _hashes(manifest),
            "n_points": len(records),
            "n_vmcg": len(vmcg_records),
            "n_vmca": len(vmca_records),
            "status_counts": dict(sorted(status_counts.items())),
            "run_dir": str(out.resolve()),
        },
        "criteria": {
            "deviation_limits_m": limits,
            "deviation_limits_ft": [from_si(v, "ft") for v in limits],
            "pedal_force_N": PEDAL_FORCE_LIMIT,
            "pedal_force_lbf": from_si(PEDAL_FORCE_LIMIT, "lbf"),
            "banks_deg": banks or [5.0],
            "vsr_factor": VSR_FACTOR,
            "vef_min_kt": _kt(max((g["vmcg_mps"] for g in ok_vmcg), default=None)),
            "vef_min_mps": max((g["vmcg_mps"] for g in ok_vmcg), default=None),
        },
        "conditions": {
            "vmcg": _conditions_section(vmcg_records, vmcg_columns, vmcg_constant),
            "vmca": _conditions_section(vmca_records, vmca_columns, vmca_constant),
        },
        "table1": {"columns": table1_columns, "rows": table1, "all_points": len(table1_source) == len(vmcg_records)},
        "details": sorted((_detail(r, out, why) for r, why in detail_records), key=_detail_order),
        "details_left_out": n_left_out,
        "matrix": _matrix(vmcg_records, vmcg_columns, governing),
        "vmca": _vmca(vmca_records, out / "aircraft.yaml"),
        "failed": [{"point_id": r["point_id"], "kind": r["kind"], "status": r["status"], "label": r.get("label") or "",
                    "reason": _status_text(r) if r["kind"] == "vmcg" else (r.get("error") or (r.get("vmca") or {}).get("reason", ""))}
                   for r in records if r["status"] != "ok"],
        "manifest": _manifest_rows(manifest),
    }
