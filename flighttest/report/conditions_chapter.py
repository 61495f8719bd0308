"""Conditions and stored values as the report shows them.

Labels, display units, digits, converters and the order of the conditions are those of the one
registry, :mod:`flighttest.rundir.columns`; a condition key the registry does not know is shown under its
own name, unconverted, after the known ones. Values stay numbers (the templates format them).
"""

from __future__ import annotations

import json
from typing import Any, Callable

from ..rundir.columns import COLUMNS, column, display

__all__ = ["LIST_ALL_MAX", "WIDE_COLUMNS_MAX", "describe", "condition_columns", "conditions_section", "conditions_row",
           "point_conditions", "configuration", "result", "usual_values", "changes"]

#: Most varying conditions shown as columns of the per-point conditions table (with more, each point
#: lists its changes from the usual conditions).
TABLE_COLUMNS_MAX = 8
#: Largest campaign whose points are all listed in the conditions and comparison tables.
LIST_ALL_MAX = 40
#: Most condition columns a results table shows beside its results; with more varying conditions it
#: shows, per row, the conditions that differ from the usual ones (:func:`changes`), in one column.
WIDE_COLUMNS_MAX = 4
#: Decimals of a condition the registry does not know.
_UNKNOWN_DIGITS = 3
_ORDER = {c.name: i for i, c in enumerate(COLUMNS)}


def describe(key: str) -> dict:
    """``key``, ``label``, display ``unit`` and ``digits`` of a condition column."""
    col = column(key)
    if col is None:
        return {"key": key, "label": key, "unit": "", "digits": _UNKNOWN_DIGITS}
    return {"key": key, "label": col.label, "unit": col.display_unit, "digits": col.digits}


def _in_registry_order(keys: list[str]) -> list[str]:
    # a stable sort: keys the registry does not know keep the order they were first met in
    return sorted(keys, key=lambda k: _ORDER.get(k, len(_ORDER)))


def condition_columns(records: list[dict]) -> tuple[list[dict], list[dict]]:
    """Split the condition keys of ``records`` into varying columns and constant values.

    Returns
    -------
    tuple of list of dict
        The varying columns (:func:`describe`) and the constant ones, each with its ``value`` in
        display units.
    """
    keys = list(dict.fromkeys(key for record in records for key in record["conditions"]))
    varying, constant = [], []
    for key in _in_registry_order(keys):
        values = [r["conditions"].get(key) for r in records]
        if len({json.dumps(v) for v in values}) > 1:
            varying.append(describe(key))
        else:
            constant.append({**describe(key), "value": display(key, values[0])})
    return varying, constant


def conditions_row(record: dict, columns: list[dict]) -> list[Any]:
    """The values of ``columns`` in ``record``'s conditions, in display units."""
    return [display(c["key"], record["conditions"].get(c["key"])) for c in columns]


def conditions_section(records: list[dict], columns: list[dict], constant: list[dict]) -> dict:
    """Test conditions: values common to all points, the levels of each varying condition and,
    for a campaign of at most :data:`LIST_ALL_MAX` points, one row per point.

    With more varying conditions than one table holds (:data:`TABLE_COLUMNS_MAX`, a build-up) the rows
    are ``compact``: the ``usual`` value of each varying condition once, and per point the ``changes``
    from it (the build-up example's 39 points x 21 conditions filled 8 pages of tables in 3 column
    groups); with fewer (a matrix such as the demo's 5), each row has its ``values`` in one table."""
    levels = []
    for c in columns:
        values = {json.dumps(display(c["key"], r["conditions"].get(c["key"]))) for r in records}
        decoded = [json.loads(v) for v in values]
        levels.append({**c, "values": sorted(decoded, key=lambda v: (v is None, str(type(v)), v if v is not None else 0))})
    listed = records if len(records) <= LIST_ALL_MAX else []
    compact = bool(listed) and len(columns) > TABLE_COLUMNS_MAX
    usual = usual_values(records, columns) if compact else {}
    rows = [{"point_id": r["point_id"], "label": r.get("label") or "",
             **({"changes": changes(r, columns, usual)} if compact else {"values": conditions_row(r, columns)})}
            for r in listed]
    return {"n_points": len(records), "columns": columns, "constant": constant, "levels": levels, "rows": rows, "compact": compact,
            "usual": [{**c, "value": display(c["key"], usual[c["key"]])} for c in columns] if compact else []}


def point_conditions(record: dict) -> list[dict]:
    """Every condition of one point (:func:`describe` and its ``value`` in display units)."""
    conditions = record["conditions"]
    return [{**describe(k), "value": display(k, conditions[k])} for k in _in_registry_order(list(conditions))]


def configuration(record: dict, ignore: Callable[[str], bool]) -> tuple:
    """A hashable key of ``record``'s conditions apart from the keys ``ignore`` accepts."""
    return tuple(sorted((k, json.dumps(v)) for k, v in record["conditions"].items() if not ignore(k)))


def result(name: str, record: dict) -> Any:
    """Result column ``name`` of :mod:`flighttest.rundir.columns` read from a point record (the value
    results.csv holds)."""
    return column(name).of_record(record)


def usual_values(records: list[dict], columns: list[dict]) -> dict[str, Any]:
    """The most common stored value of each of ``columns`` over ``records`` (the first met of equally
    common ones): the baseline a build-up changes one setting at a time from."""
    usual = {}
    for c in columns:
        texts = [json.dumps(r["conditions"].get(c["key"])) for r in records]
        usual[c["key"]] = json.loads(max(dict.fromkeys(texts), key=texts.count))
    return usual


def changes(record: dict, columns: list[dict], usual: dict[str, Any]) -> list[dict]:
    """The conditions of ``columns`` in which ``record`` differs from ``usual`` (:func:`usual_values`):
    each :func:`describe` with its ``value`` in display units (None: the aircraft file's value)."""
    conditions = record["conditions"]
    return [{**c, "value": display(c["key"], conditions.get(c["key"]))} for c in columns
            if json.dumps(conditions.get(c["key"])) != json.dumps(usual.get(c["key"]))]
