"""The one registry of condition and result columns.

Every column of ``results.csv`` / ``results.parquet``, every condition of a point record, every
column of ``flighttest check`` and every condition the report shows is a :class:`Column` of
:data:`COLUMNS`, in this order. A column's ``name`` carries the unit of its stored value
(``weight_kg``, ``t_pd_s``, ``vmcg_mps``): SI, except angles in degrees and the CG in % MAC.
``display`` converts a stored value to the unit a person reads (knots, feet, degC, kN). The condition
columns are those of the condition keys (:mod:`flighttest.core.condition_keys`), declared there once.

This module is plain Python (no pint): the converters are the exact factors of :mod:`flighttest.units`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Literal

from ..core.condition_keys import ALWAYS, CONDITION_KEYS, ConditionKey
from ..units import KNOT, in_unit

__all__ = ["Column", "COLUMNS", "CONDITIONS", "RESULT_COLUMNS", "column", "conditions_record", "result_row",
           "display", "format_value", "conditions_markdown", "vmcg_below_floor"]

Kind = Literal["vmcg", "vmca", "vmcl"]


def _scale(factor: float, offset: float = 0.0) -> Callable[[float], float]:
    return lambda x: x / factor + offset


def _same(x: Any) -> Any:
    return x




@dataclass(frozen=True)
class Column:
    """One column: what it holds, in which unit, and how it is shown."""

    name: str  #: column / record key, with the stored unit in it, e.g. ``altitude_m``
    label: str  #: heading for people, e.g. ``Pressure altitude``
    unit: str  #: unit of the stored value (``""`` for text and pure numbers)
    display_unit: str  #: unit shown in the report and by ``flighttest check``
    digits: int  #: decimals shown
    dtype: Literal["float", "text", "bool"] = "float"
    #: stored value -> display value (identity when the display unit is the stored one)
    to_display: Callable[[Any], Any] = _same
    #: for a condition: the kinds of point that carry it, and how it is read from their conditions
    kinds: tuple[Kind, ...] = ()
    of_conditions: Callable[[Any], Any] | None = None
    #: for a result: how it is read from a point record (``docs/contracts.md``)
    of_record: Callable[[dict], Any] | None = None
    #: for a condition added after campaigns existed: the value that reproduces a point written before
    #: it; :func:`flighttest.campaign.identity.point_id` leaves the condition out at that value, so
    #: that existing points keep their ids (:data:`ALWAYS`: the condition always counts)
    id_default: Any = ALWAYS

    @property
    def is_condition(self) -> bool:
        return self.of_conditions is not None


def _deg(x: float | None) -> float | None:
    return None if x is None else math.degrees(x)


def _kt(x: float | None) -> float | None:
    return in_unit(x, KNOT)


def _peak(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert((_part(record, "vmcg").get("peaks") or {}).get(key))


def _part(record: dict, part: str) -> dict:
    return record.get(part) or {}


def _vmcg(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert(_part(record, "vmcg").get(key))


def _balance(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert(_part(record, "balance").get(key))


def _vmca(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert(_part(record, "vmca").get(key))


def _window(i: int) -> Callable[[dict], Any]:
    return lambda record: (_part(record, "vmcg").get("window") or (None, None))[i]


def vmcg_below_floor(vmcg: dict | None) -> bool | None:
    """Whether a stored V_MCG result (``VmcgResult.to_dict()``) is controllable down to the lowest
    speed its search tried, so that V_mcg is an upper bound ("at or below";
    :attr:`flighttest.core.results.VmcgResult.below_floor`). None without a V_mcg, or in a record
    written before the flag existed."""
    if not vmcg or vmcg.get("status") != "ok" or vmcg.get("V_mcg") is None or "below_floor" not in vmcg:
        return None
    return bool(vmcg["below_floor"])


def _failed_engine(record: dict) -> Any:
    return (_part(record, "vmcg").get("failed_engine") or _part(record, "vmca").get("failed_engine")
            or (_part(record, "vmcl").get("static") or {}).get("failed_engine"))


def _vmca_dynamic(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert(_part(record, "vmca_dynamic").get(key))


def _vmcl(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert(_part(record, "vmcl").get(key))


def _vmcl_static(key: str, convert: Callable = _same) -> Callable[[dict], Any]:
    return lambda record: convert((_part(record, "vmcl").get("static") or {}).get(key))


def _message(record: dict) -> Any:
    """Why a point is not ok, in words; for a V_MCA point with a simulated V_MCA, both readings' reasons."""
    static = _part(record, "vmca").get("reason")
    dynamic = record.get("vmca_dynamic")
    if record.get("vmcl"):
        landing = record["vmcl"]
        return (record.get("error") or landing.get("reason") or (landing.get("static") or {}).get("reason")
                or None)
    if record.get("error") or not dynamic:
        return record.get("error") or _part(record, "vmcg").get("reason") or static or None
    simulated = [dynamic.get("reason") or "",
                 "below the 1-g stall speed (stall-limited in practice)" if dynamic.get("below_stall") else ""]
    simulated = "; ".join(text for text in simulated if text)
    parts = [f"static balance: {static}" if static else "", f"simulated V_MCA: {simulated}" if simulated else ""]
    return "; ".join(text for text in parts if text) or None


def _condition_column(key: ConditionKey) -> Column:
    display = key.display
    return Column(key.column, key.label, key.unit, display.unit if display else key.unit, key.digits,
                  "text" if key.is_text else "float",
                  _scale(display.factor, display.offset) if display else _same, kinds=key.kinds,
                  of_conditions=key.stored, id_default=key.legacy)


#: Every column, in the order of results.csv.
COLUMNS: tuple[Column, ...] = (
    Column("point_id", "Point", "", "", 0, "text", of_record=lambda r: r["point_id"]),
    Column("label", "Label", "", "", 0, "text", of_record=lambda r: r.get("label")),
    Column("kind", "Kind", "", "", 0, "text", of_record=lambda r: r["kind"]),
    Column("status", "Status", "", "", 0, "text", of_record=lambda r: r["status"]),
    # conditions: one column per condition key (flighttest.core.condition_keys), in its order
    *(_condition_column(k) for k in CONDITION_KEYS),
    # vmcg (CAS)
    Column("vmcg_mps", "V_MCG", "m/s", "m/s", 1, of_record=_vmcg("V_mcg")),
    Column("vmcg_kt", "V_MCG", "kt", "KCAS", 1, of_record=_vmcg("V_mcg", _kt)),
    Column("vmcg_balance_mps", "V_MCG (balance)", "m/s", "m/s", 1, of_record=_balance("V_mcg")),
    Column("vmcg_balance_kt", "V_MCG (balance)", "kt", "KCAS", 1, of_record=_balance("V_mcg", _kt)),
    Column("beta_k_balance_deg", "beta_k (balance)", "deg", "deg", 1, of_record=_balance("beta_k", _deg)),
    Column("d_max_m", "d_max", "m", "m", 2, of_record=_vmcg("d_max")),
    Column("d_max_main_gear_m", "d_max (main gear)", "m", "m", 2,
           of_record=lambda r: (_part(r, "vmcg").get("governing") or {}).get("d_max_main_gear")),
    Column("vmcg_below_floor", "V_MCG at or below the lowest speed searched", "", "", 0, "bool",
           of_record=lambda r: vmcg_below_floor(r.get("vmcg"))),
    Column("window_low_mps", "Window low", "m/s", "m/s", 1, of_record=_window(0)),
    Column("window_high_mps", "Window high", "m/s", "m/s", 1, of_record=_window(1)),
    Column("failed_engine", "Failed engine", "", "", 0, "text", of_record=_failed_engine),
    # peaks of the governing run, cut to completed recovery (flighttest.core.results.RunPeaks)
    Column("v1_mcg_mps", "V1(MCG)", "m/s", "m/s", 1, of_record=_peak("V1_mcg")),
    Column("v1_mcg_kt", "V1(MCG)", "kt", "KCAS", 1, of_record=_peak("V1_mcg", _kt)),
    Column("peak_rudder_deg", "Peak rudder", "deg", "deg", 1, of_record=_peak("rudder", _deg)),
    Column("peak_heading_deg", "Peak heading change", "deg", "deg", 2, of_record=_peak("heading", _deg)),
    Column("peak_yaw_rate_deg_s", "Peak yaw rate", "deg/s", "deg/s", 2, of_record=_peak("yaw_rate", _deg)),
    Column("peak_beta_k_deg", "Peak path sideslip", "deg", "deg", 2, of_record=_peak("beta_k", _deg)),
    Column("min_nose_wheel_load_N", "Minimum nose-wheel load", "N", "kN", 1, to_display=_scale(1000.0),
           of_record=_peak("min_nose_wheel_load")),
    Column("peak_pedal_force_N", "Peak pedal force", "N", "N", 0, of_record=_peak("pedal_force")),
    # vmca (TAS unless named cas)
    Column("vmca_mps", "V_MCA (TAS)", "m/s", "m/s", 1, of_record=_vmca("V_mca_tas")),
    Column("vmca_kt", "V_MCA (TAS)", "kt", "KTAS", 1, of_record=_vmca("V_mca_tas", _kt)),
    Column("vmca_cas_mps", "V_MCA", "m/s", "m/s", 1, of_record=_vmca("V_mca_cas")),
    Column("vmca_cas_kt", "V_MCA", "kt", "KCAS", 1, of_record=_vmca("V_mca_cas", _kt)),
    Column("branch", "Branch", "", "", 0, "text", of_record=_vmca("branch")),
    Column("beta_deg", "Sideslip", "deg", "deg", 1, of_record=_vmca("beta", _deg)),
    Column("rudder_deg", "Rudder", "deg", "deg", 1, of_record=_vmca("delta_r", _deg)),
    Column("aileron_deg", "Aileron", "deg", "deg", 1, of_record=_vmca("delta_a", _deg)),
    Column("vstall_mps", "V_S (TAS)", "m/s", "m/s", 1, of_record=_vmca("V_stall_tas")),
    Column("vstall_kt", "V_S (TAS)", "kt", "KTAS", 1, of_record=_vmca("V_stall_tas", _kt)),
    Column("vmca_to_vstall", "V_MCA / V_S", "", "", 3, of_record=_vmca("ratio_to_stall")),
    Column("meets_113_vsr", "V_MCA <= 1.13 V_SR", "", "", 0, "bool", of_record=_vmca("meets_113_vsr")),
    Column("asymmetric_thrust_N", "Asymmetric thrust", "N", "kN", 1, to_display=_scale(1000.0),
           of_record=_vmca("thrust")),
    Column("vmca_bank_deg", "Bank (static V_MCA)", "deg", "deg", 2, of_record=_vmca("bank", _deg)),
    # the simulated V_MCA (CAS; flighttest.core.results.VmcaDynamicResult), empty without its data
    Column("vmca_dynamic_cas_mps", "V_MCA (simulated)", "m/s", "m/s", 1, of_record=_vmca_dynamic("V_mca_dynamic")),
    Column("vmca_dynamic_kt", "V_MCA (simulated)", "kt", "KCAS", 1, of_record=_vmca_dynamic("V_mca_dynamic", _kt)),
    Column("vmca_dynamic_status", "Simulated V_MCA status", "", "", 0, "text", of_record=_vmca_dynamic("status")),
    Column("vmca_dynamic_heading_change_deg", "Heading change at the simulated V_MCA", "deg", "deg", 2,
           of_record=_vmca_dynamic("heading_change", _deg)),
    Column("vmca_dynamic_peak_bank_deg", "Peak bank at the simulated V_MCA", "deg", "deg", 2,
           of_record=_vmca_dynamic("peak_bank", _deg)),
    Column("vmca_dynamic_peak_pedal_force_N", "Peak pedal force at the simulated V_MCA", "N", "N", 0,
           of_record=_vmca_dynamic("peak_pedal_force")),
    Column("vmca_dynamic_below_stall", "Simulated V_MCA below V_S", "", "", 0, "bool",
           of_record=_vmca_dynamic("below_stall")),
    Column("vmca_dynamic_below_floor", "Simulated V_MCA at or below the lowest speed searched", "", "", 0, "bool",
           of_record=_vmca_dynamic("below_floor")),
    # vmcl (CAS; flighttest.core.results.VmclResult): the balance in the landing configuration and the roll check
    Column("vmcl_cas_mps", "V_MCL", "m/s", "m/s", 1, of_record=_vmcl("V_mcl")),
    Column("vmcl_kt", "V_MCL", "kt", "KCAS", 1, of_record=_vmcl("V_mcl", _kt)),
    Column("vmcl_status", "V_MCL status", "", "", 0, "text", of_record=_vmcl("status")),
    Column("vmcl_static_kt", "V_MCL (static balance)", "kt", "KCAS", 1, of_record=_vmcl_static("V_mca_cas", _kt)),
    Column("vmcl_branch", "V_MCL branch", "", "", 0, "text", of_record=_vmcl_static("branch")),
    Column("vmcl_bank_deg", "Bank (V_MCL balance)", "deg", "deg", 2, of_record=_vmcl_static("bank", _deg)),
    Column("vmcl_time_to_roll_20_s", "Time to roll 20 deg at V_MCL", "s", "s", 2, of_record=_vmcl("time_to_roll_20")),
    Column("vmcl_roll_limited", "V_MCL set by the roll check", "", "", 0, "bool", of_record=_vmcl("roll_limited")),
    # why a point is not ok
    Column("message", "Message", "", "", 0, "text", of_record=_message),
)

_BY_NAME = {c.name: c for c in COLUMNS}
#: The condition columns, in results order.
CONDITIONS: tuple[Column, ...] = tuple(c for c in COLUMNS if c.is_condition)
#: Names of the results.csv columns, in order.
RESULT_COLUMNS: tuple[str, ...] = tuple(c.name for c in COLUMNS)


def column(name: str) -> Column | None:
    """The registered column ``name``, or None for a key the registry does not know."""
    return _BY_NAME.get(name)


def conditions_record(kind: Kind, conditions: Any) -> dict[str, Any]:
    """The conditions of a point of ``kind`` as a flat dict keyed by column name (stored units)."""
    return {c.name: c.of_conditions(conditions) for c in CONDITIONS if kind in c.kinds}


def result_row(record: dict) -> dict[str, Any]:
    """One results-table row from a point record: every column, None where it does not apply."""
    conditions = record.get("conditions") or {}
    return {name: conditions.get(name) if of_record is None else of_record(record) for name, of_record in _ROW}


#: Per column of a results row: its name and how a result is read (None for a condition), looked up
#: once rather than for every cell of a 10,000-row table.
_ROW = tuple((c.name, None if c.is_condition else c.of_record) for c in COLUMNS)


def display(name: str, value: Any) -> Any:
    """A stored value in its column's display unit; numbers stay numbers, others pass through."""
    col = _BY_NAME.get(name)
    if col is None or value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        return value
    return col.to_display(value)


def format_value(name: str, value: Any) -> str:
    """A stored value as text in its display unit (``""`` for None or NaN), e.g. ``"120.5 kt"``."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    col = _BY_NAME.get(name)
    if col is None or col.dtype != "float" or isinstance(value, bool):
        return str(value)
    text = f"{display(name, value):.{col.digits}f}"
    return f"{text} {col.display_unit}" if col.display_unit else text


def conditions_markdown(conditions: dict) -> list[str]:
    """A record's conditions as the rows of a Markdown table: each condition column's label and its value
    in the display unit, in results order; a condition without a value (None) is left out. For the
    recording's point summaries (a stored ``9.143999999999998`` reads ``9.14 m``)."""
    rows = ["| condition | value |", "|---|---|"]
    for c in CONDITIONS:
        text = format_value(c.name, conditions.get(c.name))
        if text:
            rows.append(f"| {c.label} | {text} |")
    return rows
