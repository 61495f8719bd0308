"""Where a report's numbers come from: the aircraft values as given and as used, the campaign
title, the input hashes and the manifest of the run, all read from the run directory."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from ..aircraft import load_aircraft
from ..errors import InputError
from ..fileformat.yamlfile import load_yaml
from ..units import DIMENSIONS, UnitError, registry

__all__ = ["MANIFEST_ITEMS_MAX", "aircraft", "campaign_title", "hashes", "manifest_rows"]

#: Longest manifest table or list shown in full in the report.
MANIFEST_ITEMS_MAX = 12


_ANGLES = ("degree", "radian", "arcminute", "arcsecond")


def _angle_power(quantity) -> int:
    """The power of the angle units in a pint quantity (pint counts angles as dimensionless)."""
    return sum(p for u, p in quantity.unit_items() if u in _ANGLES)


def _si_unit(text: str) -> str:
    """The SI unit flighttest stores a quantity string in (``"150 kt"`` -> ``"m/s"``, ``"20 N/deg"`` ->
    ``"N/rad"``, ``"60 deg/s"`` -> ``"rad/s"``).

    The unit of :data:`flighttest.units.DIMENSIONS` with the string's dimensionality and the same power of
    the angle units (which pint counts as dimensionless); ``""`` for a ratio or a string that is no quantity.
    """
    ureg = registry()
    try:
        quantity = ureg.Quantity(text.replace("^", "**"))
    except Exception:  # noqa: BLE001 - not a quantity string: shown as given
        return ""
    if not isinstance(quantity, ureg.Quantity):
        return ""
    power = _angle_power(quantity)
    for name, (unit, _) in DIMENSIONS.items():
        if name == "temperature_difference" or not unit:
            continue
        si = ureg.Quantity(1.0, unit)
        if si.dimensionality == quantity.dimensionality and _angle_power(si) == power:
            return unit.replace("**", "^")
    return "" if power == 0 else {1: "rad", -1: "1/rad"}.get(power, f"rad^{power:g}")


def _in_si(text: str, unit: str) -> float | str:
    """A quantity string the aircraft model keeps as given (a configuration's values, merged when a point
    uses it) converted to ``unit``; the text itself when it is no such quantity."""
    ureg = registry()
    try:
        return float(ureg.Quantity(text.replace("^", "**")).to(unit.replace("^", "**")).magnitude)
    except Exception:  # noqa: BLE001 - not a quantity of that unit: shown as given
        return text


def _flatten(data: Any, prefix: str = "") -> list[tuple[str, Any]]:
    if isinstance(data, dict):
        return [item for k, v in data.items() for item in _flatten(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(data, list) and data and all(isinstance(v, dict) for v in data):
        return [item for i, v in enumerate(data) for item in _flatten(v, f"{prefix}.{i}")]
    return [(prefix, data)]


def aircraft(out: Path) -> dict:
    """The aircraft file as stored with the run: each value as given and as used (SI).

    Returns
    -------
    dict
        ``stored``, ``name``, ``description``, ``rows`` (``section``, ``name``, ``given``, ``si``,
        ``unit``), ``nose_wheel_load`` (the fraction of the wheel load the pilot's elevator holds on
        the nose gear, or None) and ``problem`` (why the file could not be read as an aircraft, or ``""``).
    """
    path = out / "aircraft.yaml"
    if not path.is_file():
        return {"stored": False, "name": None, "description": "", "rows": [], "nose_wheel_load": None,
                "problem": "no aircraft.yaml in the run directory"}
    try:
        raw = load_yaml(path)[0]
    except InputError as exc:  # a damaged copy: the report says so instead of failing
        return {"stored": True, "name": None, "description": "", "rows": [], "nose_wheel_load": None,
                "problem": str(exc)}
    raw = raw if isinstance(raw, dict) else {}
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
        first = _first_leaf(given)
        unit = _si_unit(first) if isinstance(first, str) else ""
        if isinstance(given, list):
            given = _list_text(given, str)
        if isinstance(si, str) and unit:
            si = _in_si(si, unit)
        if isinstance(si, list):
            si = _list_text(si, lambda v: _si_text(_in_si(v, unit) if isinstance(v, str) and unit else v))
        section, _, name = key.partition(".")
        rows.append({"section": section, "name": name or section, "given": given, "si": si, "unit": unit})
    return {"stored": True, "name": raw.get("name"), "description": raw.get("description", ""), "rows": rows,
            "nose_wheel_load": used.get("takeoff.nose_wheel_load"), "problem": problem}


def _si_text(value: Any) -> str:
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def _first_leaf(value: Any) -> Any:
    """The first value that is not a list (a table's first entry), or None for an empty list."""
    while isinstance(value, list):
        if not value:
            return None
        value = value[0]
    return value


def _list_text(values: list, text) -> str:
    """A list as text, ``text`` applied to each value; nested lists (tables) in brackets."""
    return ", ".join(f"[{_list_text(v, text)}]" if isinstance(v, list) else text(v) for v in values)


def campaign_title(out: Path, manifest: dict) -> str:
    """The title of the stored campaign file, else of the manifest, else the run directory's name."""
    path = out / "campaign.yaml"
    if path.is_file():
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError:
            data = None
        if isinstance(data, dict) and data.get("title"):
            return str(data["title"])
    return str(manifest.get("title") or manifest.get("campaign", {}).get("title") or out.name)


def hashes(manifest: dict) -> list[dict]:
    """Input-file hashes and the run id for the cover (the per-point hashes stay in the manifest)."""
    out = [{"name": f"{k} sha256", "value": str(manifest[k]["sha256"])}
           for k in ("campaign", "aircraft") if isinstance(manifest.get(k), dict) and manifest[k].get("sha256")]
    if manifest.get("run_id"):
        out.append({"name": "run id", "value": str(manifest["run_id"])})
    return out


def manifest_rows(data: Any, prefix: str = "") -> list[dict]:
    """The manifest flattened to key/value rows; long tables and lists (per-point hashes and
    timings) are summarised, they stay in manifest.json; a float to 4 significant digits (a wall time
    of 343.55912456700025 s is shown 343.6)."""
    if isinstance(data, dict) and len(data) > MANIFEST_ITEMS_MAX:
        return [{"key": prefix, "value": f"{len(data)} entries (see manifest.json)"}]
    if isinstance(data, list) and len(data) > MANIFEST_ITEMS_MAX:
        return [{"key": prefix, "value": f"{len(data)} items (see manifest.json)"}]
    if isinstance(data, dict):
        return [row for k, v in data.items() for row in manifest_rows(v, f"{prefix}.{k}" if prefix else str(k))]
    if isinstance(data, list) and any(isinstance(v, (dict, list)) for v in data):
        return [row for i, v in enumerate(data) for row in manifest_rows(v, f"{prefix}.{i}")]
    if isinstance(data, list):
        return [{"key": prefix, "value": " ".join(str(v) for v in data) if prefix.endswith("command") else ", ".join(str(v) for v in data)}]
    return [{"key": prefix, "value": f"{data:.4g}" if isinstance(data, float) else data}]
