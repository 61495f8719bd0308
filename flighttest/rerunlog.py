"""Time histories of a campaign's simulated runs as one Rerun recording (``.rrd``).

Only reads result objects (:mod:`flighttest.results`); nothing here feeds back into the physics.
A worker writes the time histories of each batch of points it ran to a part file of its own with
:func:`save_points`; :func:`merge_parts` logs them, the V_MCA sweeps and the failed points from the
run's records into ``OUT/timehistories.rrd``, with the default blueprint
(:func:`default_blueprint`). ``flighttest run`` merges beside the report, on the core it leaves idle.

What logging costs is set by the number of component columns (each is a chunk column to build
and encode, about as costly as its values), not by the samples: series styles are given
only where the blueprint's view defaults cannot give them, and all series of a panel share one
entity.

Layout of the recording (application id ``flighttest``, recording id = the run's id)
-------------------------------------------------------------------------------------
Timelines: ``sim_time`` (duration since the engine cut [s]), ``search_step`` (order in which the
V_MCG search tried its engine-failure speeds) and ``weight_kg`` (V_MCA sweep, the weight rounded
to 1 kg).

``/points/<point_id>/summary``
    Markdown summary of the point (static).
``/points/<point_id>/governing/<signal>``
    The run that sets V_MCG, each signal group of :data:`SIGNALS` (one entity per plot panel:
    ``deviation_m`` CG and main gear with the +- limit lines, ``heading_deg`` heading, track and
    path sideslip, ``controls_deg`` rudder and aileron, ``thrust_kN``), at every integration step.
    When control was not demonstrable, ``closest/<signal>`` holds the closest attempt instead.
``/points/<point_id>/runs/<signal>``
    Every run of the search that kept its history (the shown one too, its series marked "sets
    V_MCG" or "closest attempt"), each signal of :data:`RUN_SIGNALS` (deviation, distance, speeds,
    heading, track, sideslip, yaw rate, rudder, aileron, thrusts, wheel loads and tire side
    forces), k series per run, longest run first (:func:`run_series_order`), named
    ``#<step> V_ef ...``, at its :func:`search_samples` (10 Hz, on the grid the runs share); a row
    holds the runs still going, so an ended run simply stops (no NaN padding).
``/points/<point_id>/search``
    The search log (text) and, as scalars, the speeds tried, d_max and the limit, on ``search_step``.
``/points/<point_id>/world``
    3D view in runway axes (x along the runway from the engine cut, y right, z down [m]), static:
    the runway surface, its edges, centerline and +- limit lines, the CG paths of the search in
    grey (at the samples of ``runs/``) and the shown run's CG and main-gear tracks in color;
    ``world/airplane`` (pose on ``sim_time``) with ``world/airplane/body``.
``/vmca/<group>/{speeds_mps,angles_deg,log}``
    V_MCA points on ``weight_kg``, one group per set of conditions other than the weight.

The shown run of a point (in color in the plots, and in 3D) is its governing run; when control
was not demonstrable it is the closest attempt: the run that came back parallel with the smallest
d_max, else the last run tried. The summary says which.
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, fields, replace
from pathlib import Path
from types import SimpleNamespace
from typing import Callable

import numpy as np
import pyarrow as pa
import rerun as rr
import rerun.blueprint as rrb

from .aircraft import Aircraft, load_aircraft
from .results import EngineFailureRun, RunSummary, TimeHistory, VmcaResult, VmcgResult
from .units import KNOT

__all__ = [
    "APPLICATION_ID",
    "RUN_SIGNALS",
    "SIGNALS",
    "default_blueprint",
    "save_points",
    "merge_parts",
    "point_path",
]

#: Rerun application id of every flighttest recording.
APPLICATION_ID = "flighttest"
#: Duration timeline: time since the engine cut [s].
SIM_TIME = "sim_time"
#: Sequence timeline: index of a run in its V_MCG search.
SEARCH_STEP = "search_step"
#: Sequence timeline of the V_MCA sweeps: weight rounded to 1 kg.
WEIGHT = "weight_kg"
#: Width of the runway drawn in the 3D view [m] (display only: a 45 m runway, ICAO code letter E).
RUNWAY_WIDTH = 45.0
#: Sampling interval of the search's runs in ``runs/`` [s]: every run is logged at 10 Hz (and at
#: its last sample); the shown (governing) run at every integration step. Full-rate histories of
#: every run cost as much to log as the search costs to compute, and make a file of ~1 MB per point.
RUN_SAMPLE_INTERVAL = 0.1
#: Most V_MCG points that get a tab of their own in the default blueprint; the rest are in the
#: recording and reachable from the viewer's entity tree.
MAX_POINT_TABS = 24

_GREY = (150, 150, 150)
_RED = (220, 50, 47)
_BLUE = (38, 139, 210)
_ORANGE = (203, 75, 22)
_GREEN = (133, 153, 0)
_VIOLET = (108, 113, 196)
_TEAL = (42, 161, 152)
_PALETTE = (_BLUE, _ORANGE, _GREEN, _VIOLET, _TEAL, (211, 54, 130), (181, 137, 0), (88, 110, 117))


@dataclass(frozen=True)
class Signal:
    """One logged group of time series of an engine-failure run: the series one plot panel shows."""

    name: str  #: entity name, with its unit
    values: Callable[[TimeHistory], np.ndarray]  #: samples (``len(t)``, or ``len(t) x k``) in the unit
    series: Callable[[TimeHistory], list[str]]  #: name of each component
    #: RGB of each component, where the viewer's automatic colors would not tell them apart
    colors: Callable[[TimeHistory], list[tuple[int, int, int]]] | None = None


def _names(*names: str) -> Callable[[TimeHistory], list[str]]:
    return lambda h: list(names)


def _rgb(*colors: tuple[int, int, int]) -> Callable[[TimeHistory], list[tuple[int, int, int]]]:
    return lambda h: list(colors)


def _gear_forces(h: TimeHistory) -> np.ndarray:
    return np.column_stack([h.N_main_left, h.N_main_right, h.N_nose, h.Fy_main_left, h.Fy_main_right, h.Fy_nose]) * 1e-3  # [N] -> [kN]


_DISTANCE = Signal("distance_m", lambda h: h.x, _names("distance along the runway x"))
_SPEED = Signal("speed_mps", lambda h: np.column_stack([h.V_cas, h.V]), _names("CAS", "ground speed V_k"))
_HEADING = Signal("heading_deg", lambda h: np.degrees(np.column_stack([h.psi, h.chi, h.beta_k])),
                  _names("heading psi", "track chi", "path sideslip beta_k"))
_YAW_RATE = Signal("yaw_rate_degps", lambda h: np.degrees(h.r), _names("yaw rate r"))
_THRUST = Signal("thrust_kN", lambda h: h.thrust * 1e-3, lambda h: list(h.engine_names))
_GEAR_FORCES = Signal("gear_forces_kN", _gear_forces,
                      _names("wheel load main left", "wheel load main right", "wheel load nose",
                             "tire side force main left", "tire side force main right", "tire side force nose"))

#: The signals of the shown run (``governing/`` or ``closest/``) at every integration step, in
#: the units of their names (deg, kN, m); one entity each: the panels of the default blueprint.
#: Its other signals (distance, speeds, yaw rate, gear forces) are in ``runs/`` with every run's,
#: under a series name that says so: an entity costs more to log than its samples. The panels get
#: colors (the viewer's automatic ones can coincide, and the shown run must stand out of the grey
#: runs of the search); ``deviation_m`` also holds the +- limit lines (:func:`_log_shown`).
SIGNALS: tuple[Signal, ...] = (
    Signal("deviation_m", lambda h: np.column_stack([h.y, h.y_main_gear]),
           _names("CG deviation y", "outer main gear (failed side)"), _rgb(_BLUE, _TEAL)),
    replace(_HEADING, colors=_rgb(_BLUE, _ORANGE, _GREEN)),
    Signal("controls_deg", lambda h: np.degrees(np.column_stack([h.delta_r, h.delta_a])),
           _names("rudder delta_r", "aileron delta_a"), _rgb(_BLUE, _ORANGE)),
    replace(_THRUST, colors=lambda h: [_PALETTE[j % len(_PALETTE)] for j in range(len(h.engine_names))]),
)

#: The signals of every run of the search (``runs/``), one entity each, k series per run. The
#: deviation is the CG's (the main gear's is in the search log and the shown run); rudder and
#: aileron are apart so that the rudder panel draws the rudder of every run.
RUN_SIGNALS: tuple[Signal, ...] = (
    Signal("deviation_m", lambda h: h.y, _names("CG deviation y")),
    _DISTANCE, _SPEED, _HEADING, _YAW_RATE,
    Signal("rudder_deg", lambda h: np.degrees(h.delta_r), _names("rudder delta_r")),
    Signal("aileron_deg", lambda h: np.degrees(h.delta_a), _names("aileron delta_a")),
    _THRUST, _GEAR_FORCES,
)

#: Array fields of a TimeHistory that :data:`RUN_SIGNALS` read (one sample per row).
_HISTORY_ARRAYS = ("x", "y", "V", "V_cas", "psi", "chi", "beta_k", "r", "delta_r", "delta_a", "thrust",
                   "N_main_left", "N_main_right", "N_nose", "Fy_main_left", "Fy_main_right", "Fy_nose")

#: Line width of the shown run where it is drawn over the runs of the search [ui points].
_SHOWN_WIDTH = 2.5


def point_path(point_id: str) -> str:
    """Entity path of a test point, ``/points/<point_id>`` (the id escaped as one path part)."""
    return f"/points/{rr.escape_entity_path_part(point_id)}"


def _templates() -> dict[str, tuple[pa.DataType, dict[bytes, bytes], pa.Array]]:
    """Arrow type, Rerun field metadata and an example row of the components built here without
    the SDK's wrappers.

    Taken once from columns the SDK builds, so that they are exactly what it would send; the
    example row is the value of the constant components (view coordinates, fill mode, labels off).
    """
    out = {}
    for archetype, example in (
        (rr.Scalars, {"scalars": [0.0]}),
        (rr.SeriesLines, {"names": ["a"], "colors": [0], "widths": [1.0]}),
        (rr.LineStrips3D, {"strips": [[[0, 0, 0], [1, 1, 1]]], "colors": [0], "radii": [1.0], "labels": ["a"],
                           "show_labels": [False]}),
        (rr.Boxes3D, {"centers": [[0, 0, 0]], "half_sizes": [[1, 1, 1]], "colors": [0], "labels": ["a"],
                      "fill_mode": [rr.components.FillMode.Solid], "show_labels": [False]}),
        (rr.Transform3D, {"translation": [[0, 0, 0]], "quaternion": [[0, 0, 0, 1]]}),
        (rr.ViewCoordinates, {"xyz": [rr.ViewCoordinates.FRD]}),
        (rr.TextLog, {"text": ["a"], "level": [rr.TextLogLevel.INFO]}),
    ):
        for column in archetype.columns(**example).partition([1]):
            d = column.component_descriptor()
            meta = {b"rerun:archetype": d.archetype.encode(), b"rerun:component": d.component.encode(),
                    b"rerun:component_type": d.component_type.encode(), b"rerun:kind": b"data"}
            array = column.as_arrow_array()
            out[d.component] = (array.type, meta, array)
    return out


_TEMPLATES: dict[str, tuple[pa.DataType, dict[bytes, bytes], pa.Array]] = {}


def _rgba(colors) -> pa.Array:
    """RGB triples (opaque) or RGBA quadruples (0-255) as Rerun's packed 0xRRGGBBAA colors."""
    c = np.array([(*color, 255)[:4] for color in colors], dtype=np.uint32).reshape(-1, 4)
    return pa.array((c[:, 0] << 24) | (c[:, 1] << 16) | (c[:, 2] << 8) | c[:, 3], pa.uint32())


def _vectors(type_: pa.DataType, values) -> pa.Array:
    """Rows of ``values`` (``n x d``) as fixed-size float32 vectors of Arrow type ``type_``."""
    return pa.FixedSizeListArray.from_arrays(pa.array(np.asarray(values, dtype=np.float32).ravel()), type=type_)


def _instance_type(component: str) -> pa.DataType:
    """Arrow type of one instance of ``component`` (a column holds a list of them per row)."""
    return _TEMPLATES[component][0].value_type


class _Batch:
    """Columns of several entities on one index, sent to Rerun as a single Arrow record batch.

    This is Rerun's columnar path (what ``send_columns`` does per entity) with one call per batch
    instead of one per entity, and with the frequent components (scalars, series styles, line
    strips) encoded here with numpy: per entity, the SDK's Python wrappers cost more than the
    physics of a whole engine-failure run. Rerun still stores one chunk per entity.

    Parameters
    ----------
    timeline : str, optional
        Name of the index; None makes every column static (one row each).
    duration : array_like, optional
        Index values of a duration timeline [s].
    sequence : array_like, optional
        Index values of a sequence timeline [-].
    """

    def __init__(self, timeline: str | None = None, *, duration=None, sequence=None):
        if not _TEMPLATES:
            _TEMPLATES.update(_templates())
        self.timeline = timeline
        self.fields: list[pa.Field] = []
        self.arrays: list[pa.Array] = []
        self.entities: dict[str, None] = {}  #: entity paths of the columns, in order
        if duration is not None:
            ns = np.round(np.asarray(duration, dtype=float) * 1e9).astype(np.int64)
            self._index(pa.array(ns, pa.duration("ns")))
        elif sequence is not None:
            self._index(pa.array(np.asarray(sequence, dtype=np.int64), pa.int64()))
        self.rows = len(self.arrays[0]) if self.arrays else 1
        self._first_row_offsets: dict[int, pa.Array] = {}
        self._rest_null: pa.Array | None = None

    def _index(self, array: pa.Array) -> None:
        self.fields.append(pa.field(self.timeline, array.type, nullable=False))
        self.arrays.append(array)

    def _add(self, entity: str, array: pa.Array, meta: dict[bytes, bytes]) -> None:
        if len(array) != self.rows:
            raise ValueError(f"{entity}: {len(array)} rows for an index of {self.rows}")
        meta = {**meta, b"rerun:entity_path": entity.encode()}
        self.fields.append(pa.field(f"{entity}:{meta[b'rerun:component'].decode()}", array.type, metadata=meta))
        self.arrays.append(array)
        self.entities[entity] = None

    def _first_row(self, entity: str, component: str, values: pa.Array) -> None:
        """``values`` as the batch of ``component`` in the first row, null in the others.

        Series styles need no row of their own: a plot takes them from the latest row at or
        before each sample, so giving them once at the start styles the whole series.
        """
        type_, meta, _ = _TEMPLATES[component]
        n = len(values)
        if n not in self._first_row_offsets:
            offsets = np.full(self.rows + 1, n, dtype=np.int32)
            offsets[0] = 0
            self._first_row_offsets[n] = pa.array(offsets)
        if self._rest_null is None and self.rows > 1:
            mask = np.ones(self.rows, dtype=bool)
            mask[0] = False
            self._rest_null = pa.array(mask)
        self._add(entity, pa.ListArray.from_arrays(self._first_row_offsets[n], values, type=type_,
                                                   mask=self._rest_null), meta)

    def column(self, entity: str, component: str, values: pa.Array | None = None) -> None:
        """``component`` of ``entity`` from its instances ``values``: all of them in the one row of a
        static batch, else one per row; None gives the template's constant (static batches)."""
        type_, meta, constant = _TEMPLATES[component]
        if values is None:
            self._add(entity, constant, meta)
            return
        offsets = [0, len(values)] if self.timeline is None else np.arange(self.rows + 1, dtype=np.int32)
        self._add(entity, pa.ListArray.from_arrays(pa.array(offsets, pa.int32()), values, type=type_), meta)

    def scalars(self, entity: str, values, *, counts: np.ndarray | None = None, names: Sequence[str] | None = None,
                colors=None, widths: Sequence[float] | None = None) -> None:
        """``Scalars`` of ``entity``: one value per row, or a row of k series (``rows x k``), or, with
        ``counts``, ``counts[r]`` values in row r taken in order from the flat ``values`` (series that
        have ended are left out of a row: Rerun draws a row's i-th value as series i); with the
        series' ``SeriesLines`` names, RGB colors and widths [ui points] if given.

        Every style column costs about as much to log as the values: give only what the viewer's
        defaults and the blueprint's view defaults do not."""
        values = np.asarray(values, dtype=float)
        type_, meta, _ = _TEMPLATES["Scalars:scalars"]
        if counts is None:
            k = 1 if values.ndim == 1 else values.shape[1]
            offsets = np.arange(0, self.rows * k + 1, k, dtype=np.int32)
        else:
            offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
        self._add(entity, pa.ListArray.from_arrays(pa.array(offsets), pa.array(values.ravel()), type=type_), meta)
        if names is not None:
            self._first_row(entity, "SeriesLines:names", pa.array(list(names), pa.utf8()))
        if colors is not None:
            self._first_row(entity, "SeriesLines:colors", _rgba(colors))
        if widths is not None:
            self._first_row(entity, "SeriesLines:widths", pa.array(widths, pa.float32()))

    def line_strips(self, entity: str, points: np.ndarray, lengths: Sequence[int], colors, radii: Sequence[float],
                    labels: Sequence[str]) -> None:
        """``LineStrips3D`` in one row (static batches): the strips one after the other in ``points``
        (``n x 3`` [m]), ``lengths[j]`` points each; per strip RGB colors, radii [m] and labels (shown
        on hover only)."""
        offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
        strip = _instance_type("LineStrips3D:strips")
        self.column(entity, "LineStrips3D:strips",
                    pa.ListArray.from_arrays(pa.array(offsets), _vectors(strip.value_type, points), type=strip))
        self.column(entity, "LineStrips3D:colors", _rgba(colors))
        self.column(entity, "LineStrips3D:radii", pa.array(radii, pa.float32()))
        self.column(entity, "LineStrips3D:labels", pa.array(list(labels), pa.utf8()))
        self.column(entity, "LineStrips3D:show_labels")

    def boxes(self, entity: str, centers, half_sizes, colors, labels: Sequence[str] | None = None) -> None:
        """Solid ``Boxes3D`` in one row (static batches): centers and half sizes (``n x 3`` [m]),
        RGB colors, labels (shown on hover only)."""
        self.column(entity, "Boxes3D:centers", _vectors(_instance_type("Boxes3D:centers"), centers))
        self.column(entity, "Boxes3D:half_sizes", _vectors(_instance_type("Boxes3D:half_sizes"), half_sizes))
        self.column(entity, "Boxes3D:colors", _rgba(colors))
        self.column(entity, "Boxes3D:fill_mode")
        if labels is not None:
            self.column(entity, "Boxes3D:labels", pa.array(list(labels), pa.utf8()))
            self.column(entity, "Boxes3D:show_labels")

    def archetype(self, entity: str, archetype, n: int, **values) -> None:
        """``n`` instances of ``archetype`` in one row (static batches), built by the SDK: ``values``
        hold ``n`` values each (for the rare components: text documents)."""
        for column in archetype.columns(**values).partition([n]):
            self.component(entity, column)

    def component(self, entity: str, column: rr.ComponentColumn) -> None:
        """One component column, as the SDK built it (its rows must match the index)."""
        d = column.component_descriptor()
        meta = {b"rerun:component": d.component.encode(), b"rerun:kind": b"data"}
        if d.archetype:
            meta[b"rerun:archetype"] = d.archetype.encode()
        if d.component_type:
            meta[b"rerun:component_type"] = d.component_type.encode()
        self._add(entity, column.as_arrow_array(), meta)

    def send(self, sink: _Sink) -> None:
        """Log the batch (nothing when it holds no component)."""
        if self.entities:
            sink.entities.update(self.entities)
            batch = pa.RecordBatch.from_arrays(self.arrays, schema=pa.schema(self.fields))
            sink.recording.send_record_batch(batch, index=[self.timeline] if self.timeline else None)


@dataclass
class _Sink:
    """The recording being written, and the entity paths logged to it (for the blueprint)."""

    recording: rr.RecordingStream
    entities: set[str]


# ---------------------------------------------------------------------------------------------
# V_MCG points
# ---------------------------------------------------------------------------------------------


def _run_label(k: int, run: EngineFailureRun) -> str:
    s = run.summary
    return f"#{k} V_ef {s.V_ef:.2f} m/s ({s.V_ef / KNOT:.1f} kt)"


def _log_shown(batch: _Batch, prefix: str, h: TimeHistory, limit: float) -> None:
    """Every signal of the shown run under ``prefix``, with series names; ``deviation_m`` with the
    +- ``limit`` lines [m] in red after the run's own series."""
    for signal in SIGNALS:
        values, names = signal.values(h), signal.series(h)
        colors = signal.colors(h) if signal.colors else None
        if signal.name == "deviation_m":
            values = np.column_stack([values, np.full(len(h.t), limit), np.full(len(h.t), -limit)])
            names, colors = names + [f"+{limit:g} m limit", f"-{limit:g} m limit"], colors + [_RED, _RED]
        # wide lines where the panel draws the runs of the search too (elsewhere the view's default)
        widths = [_SHOWN_WIDTH] * len(names) if signal.name in ("deviation_m", "controls_deg") else None
        batch.scalars(f"{prefix}/{signal.name}", values, names=names, colors=colors, widths=widths)


def search_samples(h: TimeHistory) -> np.ndarray:
    """Indices of the samples of a search run logged in ``runs/``: every :data:`RUN_SAMPLE_INTERVAL`
    seconds from the cut, up to the run's end.

    All runs of a search share one integration grid, so these are common times; the final sample
    of a run, at its end event between two steps, is left out (it is less than one interval after
    the last sample kept; the run's d_max is in the search log and the shown run has every step).
    """
    n = len(h.t)
    if n < 3:
        return np.arange(n)
    stride = max(1, int(round(RUN_SAMPLE_INTERVAL / (h.t[1] - h.t[0]))))
    return np.arange(0, n - 1, stride)


def run_series_order(runs: Sequence[tuple[int, EngineFailureRun]]) -> list[int]:
    """Order of the runs' series in ``runs/``: longest first (ties in search order).

    A row then holds the values of the runs still going, a prefix of the series: ended runs are
    left out instead of padded with NaN. Rerun expects as many scalars in every row and marks the
    view with a warning sign, but draws each run's line up to its end; NaN padding would keep the
    viewer quiet and break ``rerun rrd compare`` (it finds NaN unequal to NaN), on which the
    determinism of the log is checked, and a null is drawn as 0.
    """
    lengths = [len(search_samples(run.history)) for _, run in runs]
    return sorted(range(len(runs)), key=lambda j: -lengths[j])


def _log_runs(batch: _Batch, prefix: str, runs: list[tuple[int, EngineFailureRun]], grid: np.ndarray,
              shown_step: int | None, shown_as: str) -> None:
    """Every signal of :data:`RUN_SIGNALS` of every run of the search in one entity per signal, k
    series per run.

    The runs' series come in :func:`run_series_order` (longest first), k per run for a
    k-component signal, at the runs' :func:`search_samples`; ``grid`` [s] holds those times of the
    longest run, which every run shares from the cut until it ends. A row holds the runs still
    going (a prefix of the series). The series names carry the search step and V_ef, and mark the
    shown run ("sets V_MCG" or "closest attempt"), drawn in color from ``<shown_as>/``. No style is logged: the blueprint draws these in
    translucent grey under the shown run; elsewhere the viewer gives each run its own color.
    """
    runs = [runs[j] for j in run_series_order(runs)]
    samples = [search_samples(run.history) for _, run in runs]
    lengths = np.array([len(i) for i in samples])
    for (_, run), i in zip(runs, samples):
        if not np.array_equal(run.history.t[i], grid[:len(i)]):
            raise ValueError("the runs of a search do not share one time grid")
    # the logged samples of every run, row by row and in each row run by run (the runs still
    # going), picked from the runs' histories end to end: each signal is computed once for all
    starts = np.cumsum([0] + [len(run.history.t) for _, run in runs[:-1]])
    rows = np.concatenate([np.arange(n) for n in lengths])
    picked = np.concatenate([start + i for start, i in zip(starts, samples)])[np.argsort(rows, kind="stable")]
    stacked = SimpleNamespace(engine_names=runs[0][1].history.engine_names, **{
        name: np.concatenate([getattr(run.history, name) for _, run in runs])[picked] for name in _HISTORY_ARRAYS})
    going = np.bincount(rows, minlength=len(grid))
    shown = " (sets V_MCG)" if shown_as == "governing" else " (closest attempt)"
    labels = [_run_label(step, run) + (shown if step == shown_step else "") for step, run in runs]
    for signal in RUN_SIGNALS:
        values = np.asarray(signal.values(stacked), dtype=float).reshape(len(rows), -1)
        k = values.shape[1]
        series = signal.series(runs[0][1].history)
        names = labels if k == 1 else [f"{label} {n}" for label in labels for n in series]
        batch.scalars(f"{prefix}/runs/{signal.name}", values, counts=going * k, names=names)


def _log_search(prefix: str, result: VmcgResult, governing_index: int | None) -> _Batch:
    """The search log as text and as scalars on ``search_step``."""
    batch = _Batch(SEARCH_STEP, sequence=np.arange(len(result.runs)))
    lines, levels = [], []
    for k, run in enumerate(result.runs):
        s = run.summary
        text = (f"{_run_label(k, run)}: d_max {s.d_max:.2f} m (main gear {s.d_max_main_gear:.2f} m), "
                f"{s.outcome}, ended by {s.ended_by} at {s.t_end:.2f} s")
        if k == governing_index:
            text += "  <- sets V_MCG"
        lines.append(text)
        levels.append("INFO" if s.outcome == "recovered" else "WARN")
    batch.column(f"{prefix}/search", "TextLog:text", pa.array(lines, pa.utf8()))
    batch.column(f"{prefix}/search", "TextLog:level", pa.array(levels, pa.utf8()))
    batch.scalars(f"{prefix}/search", [[r.summary.V_ef, r.summary.d_max, result.deviation_limit] for r in result.runs],
                  names=["engine-failure speed V_ef [m/s]", "d_max [m]", "deviation limit [m]"])
    return batch


@dataclass(frozen=True)
class _Airframe:
    """Boxes of a simple airplane body and its wheel arms, in body axes about the CG [m]."""

    centers: np.ndarray  #: box centers, x forward, y right, z down from the CG on the ground [m]
    half_sizes: np.ndarray  #: box half sizes [m]
    colors: list  #: RGB of each box
    labels: list[str]  #: name of each box
    main_gear: np.ndarray  #: (x, y) of the left and right main-gear contact points [m]


def _airframe(aircraft: Aircraft, cg: float, failed_engine: str) -> _Airframe:
    """A body of boxes scaled from the aircraft's span, stations and gear; the failed engine red.

    Proportions not in the aircraft file (fuselage length 0.9 span, diameter 0.1 span, tail sizes)
    are display choices only.
    """
    g, gear = aircraft.geometry, aircraft.gear
    b, c = g.span, g.mac
    cg_station = g.cg_station(cg)
    h = g.cg_height

    def bx(station: float) -> float:  # stations grow aft, body x forward
        return cg_station - station

    length, diameter = 0.9 * b, 0.1 * b
    nose_tip = gear.nose_station - 0.06 * b
    tail = nose_tip + length
    boxes = [
        ("fuselage", (bx(nose_tip + length / 2), 0.0, -h), (length / 2, diameter / 2, diameter / 2), (200, 205, 215)),
        ("wing", (bx(g.lemac_station + c / 2), 0.0, -h), (c / 2, b / 2, 0.04 * c + 0.1), (170, 180, 200)),
        ("horizontal tail", (bx(tail - 0.6 * c), 0.0, -h), (0.4 * c, 0.17 * b, 0.1), (170, 180, 200)),
        ("fin", (bx(tail - 0.8 * c), 0.0, -h - diameter / 2 - 0.09 * b), (0.6 * c, 0.1, 0.09 * b), (170, 180, 200)),
    ]
    for e in aircraft.engines:
        station = e.station if e.station is not None else g.lemac_station
        height = e.height if e.height is not None else h
        color = _RED if e.name == failed_engine else (90, 95, 110)
        boxes.append((e.name, (bx(station), e.lateral, -height), (0.045 * b, 0.017 * b, 0.017 * b), color))
    y_m = gear.main_track / 2
    main = np.array([[bx(gear.main_station), -y_m], [bx(gear.main_station), y_m]])
    for name, (x, y) in (("left main gear", main[0]), ("right main gear", main[1]),
                         ("nose gear", (bx(gear.nose_station), 0.0))):
        boxes.append((name, (x, y, -0.6), (0.6, 0.3, 0.6), (40, 40, 40)))
    return _Airframe(centers=np.array([box[1] for box in boxes]), half_sizes=np.array([box[2] for box in boxes]),
                     colors=[box[3] for box in boxes], labels=[box[0] for box in boxes], main_gear=main)


def ground_track(h: TimeHistory, arm, z: float = 0.0) -> np.ndarray:
    """Runway coordinates of a body point along a run.

    Parameters
    ----------
    h : TimeHistory
        The run.
    arm : array_like
        (x forward, y right) of the point from the CG [m].
    z : float
        Height coordinate to give every point, down positive [m].

    Returns
    -------
    numpy.ndarray
        ``len(t) x 3``: x along the runway, y right of the centerline, z [m].
    """
    c, s = np.cos(h.psi), np.sin(h.psi)
    return np.column_stack([h.x + arm[0] * c - arm[1] * s, h.y + arm[0] * s + arm[1] * c, np.full(len(h.t), z)])


def _log_world(static: _Batch, prefix: str, result: VmcgResult, shown: EngineFailureRun | None,
               airframe: _Airframe | None) -> None:
    """Runway, ground tracks and airplane body (static); the pose is logged with the shown run.

    The runway surface, its lines and every track are one entity, ``world``: a chunk per entity is
    what logging costs most.
    """
    world = f"{prefix}/world"
    histories = [run.history for run in result.runs if run.history is not None]
    if shown is not None and shown.history is not None:
        histories.append(shown.history)
    x_end = max([float(np.max(h.x)) for h in histories], default=1000.0) + 150.0
    x_start = min([float(np.min(h.x)) for h in histories], default=0.0) - 150.0
    half, limit, z = RUNWAY_WIDTH / 2, result.deviation_limit, -0.02
    static.column(world, "ViewCoordinates:xyz")  # FRD
    static.boxes(world, [[(x_start + x_end) / 2, 0.0, 0.05]], [[(x_end - x_start) / 2, half, 0.05]], [(70, 72, 78)])
    lines = np.array([[[x_start, y, z], [x_end, y, z]] for y in (-half, half, -limit, limit)]).reshape(-1, 3)
    colors, radii = [(240, 240, 240)] * 2 + [_RED] * 2, [0.3, 0.3, 0.2, 0.2]
    labels = ["runway edge"] * 2 + [f"-{limit:g} m limit", f"+{limit:g} m limit"]
    x0 = np.arange(x_start, x_end - 30.0, 50.0)  # centerline dashes, 30 m every 50 m
    dashes = np.column_stack([np.column_stack([x0, x0 + 30.0]).ravel(), np.zeros(2 * len(x0)), np.full(2 * len(x0), z)])
    pieces, lengths = [lines, dashes], [2] * (4 + len(x0))
    colors, radii, labels = colors + [(240, 240, 240)] * len(x0), radii + [0.25] * len(x0), labels + ["centerline"] * len(x0)
    # the search's CG paths at the samples of runs/ (grey); the shown run's tracks at full rate
    others = [run.history for run in result.runs if run is not shown and run.history is not None]
    for h in others:
        i = search_samples(h)
        pieces.append(np.column_stack([h.x[i], h.y[i], np.full(len(i), -0.1)]))
        lengths.append(len(i))
    colors, radii, labels = colors + [_GREY] * len(others), radii + [0.1] * len(others), labels + ["CG, other run"] * len(others)
    if shown is not None and shown.history is not None:
        tracks = [((0.0, 0.0), _BLUE, 0.25, "CG")]
        if airframe is not None:
            tracks += [(airframe.main_gear[0], _TEAL, 0.2, "left main gear"),
                       (airframe.main_gear[1], _TEAL, 0.2, "right main gear")]
        for arm, color, radius, label in tracks:
            pieces.append(ground_track(shown.history, arm, -0.15))
            lengths.append(len(shown.history.t))
            colors, radii, labels = colors + [color], radii + [radius], labels + [label]
    static.line_strips(world, np.concatenate(pieces), lengths, colors, radii, labels)
    if airframe is not None and shown is not None and shown.history is not None:
        static.boxes(f"{world}/airplane/body", airframe.centers, airframe.half_sizes, airframe.colors, airframe.labels)


def _log_pose(batch: _Batch, prefix: str, h: TimeHistory) -> None:
    """Pose of the airplane along a run: CG on the ground, heading psi about the down axis."""
    half_psi = 0.5 * h.psi
    zero = np.zeros_like(h.psi)
    batch.column(f"{prefix}/world/airplane", "Transform3D:translation",
                 _vectors(_instance_type("Transform3D:translation"), np.column_stack([h.x, h.y, zero])))
    batch.column(f"{prefix}/world/airplane", "Transform3D:quaternion",
                 _vectors(_instance_type("Transform3D:quaternion"),
                          np.column_stack([zero, zero, np.sin(half_psi), np.cos(half_psi)])))


def _summary_vmcg(record: dict, result: VmcgResult, shown: EngineFailureRun | None) -> str:
    lines = [f"## {record['point_id']} — V_MCG — {record.get('label', '')}", ""]
    if result.status == "ok":
        lines.append(f"**V_MCG = {result.V_mcg:.2f} m/s CAS ({result.V_mcg / KNOT:.1f} kt)**, d_max "
                     f"{result.d_max:.2f} m (limit {result.deviation_limit:g} m), failed engine "
                     f"`{result.failed_engine}`.")
        if result.window:
            lines.append(f"Controllable engine-failure speeds: {result.window[0]:.2f} to {result.window[1]:.2f} m/s.")
        lines.append("The run that sets V_MCG: deviation, heading, controls and thrust at every step under "
                     "`governing/`; every signal at 10 Hz in `runs/` (its series say *sets V_MCG*).")
    else:
        lines.append(f"**Control not demonstrable**: {result.reason}")
        if shown is not None:
            lines.append(f"Shown in color and in 3D (`closest/`): V_ef {shown.summary.V_ef:.2f} m/s, "
                         f"d_max {shown.summary.d_max:.2f} m, {shown.summary.outcome} "
                         f"(ended by {shown.summary.ended_by}).")
    kept = sum(run.history is not None for run in result.runs)
    lines += ["", f"{len(result.runs)} runs in the search (log in `search`), {kept} with their time history "
              "(in `runs/`, a series per run).", "", "| condition | value |", "|---|---|"]
    lines += [f"| {key} | {value} |" for key, value in sorted(record.get("conditions", {}).items())]
    return "\n".join(lines)


def _closest_attempt(runs: list[tuple[int, EngineFailureRun]]) -> EngineFailureRun | None:
    """When control was not demonstrated: the run that came back parallel with the smallest d_max,
    else (no run came back parallel before liftoff) the last run tried."""
    parallel = [run for _, run in runs if run.summary.ended_by == "parallel"]
    if parallel:
        return min(parallel, key=lambda run: run.summary.d_max)
    return runs[-1][1] if runs else None


def _shown_run(result: VmcgResult) -> EngineFailureRun | None:
    """The run drawn in color and in 3D: the governing one, else (control not demonstrable) the closest attempt."""
    if result.governing is not None and result.governing.history is not None:
        return result.governing
    return _closest_attempt([(k, run) for k, run in enumerate(result.runs) if run.history is not None])


def _governing_index(result: VmcgResult) -> int | None:
    """Place of the governing run in the search (the search may have re-run it with a history)."""
    if result.governing is None:
        return None
    for k, run in enumerate(result.runs):
        if run is result.governing:
            return k
    return next((k for k, run in enumerate(result.runs) if run.summary.V_ef == result.governing.summary.V_ef), None)


def _log_vmcg(sink: _Sink, record: dict, result: VmcgResult, aircraft: Aircraft | None) -> None:
    prefix = point_path(record["point_id"])
    static = _Batch()
    governing_index = _governing_index(result)
    runs = [(k, run) for k, run in enumerate(result.runs) if run.history is not None]
    shown = _shown_run(result)
    if shown is not None and shown is result.governing:
        shown_step, shown_as = governing_index, "governing"
    else:
        shown_step, shown_as = next((k for k, run in runs if run is shown), None), "closest"
    times = [run.history.t[search_samples(run.history)] for _, run in runs]
    if times:
        grid = max(times, key=len)  # the runs share the grid of the longest one
        batch = _Batch(SIM_TIME, duration=grid)
        _log_runs(batch, prefix, runs, grid, shown_step, shown_as)
        batch.send(sink)
    if shown is not None:
        batch = _Batch(SIM_TIME, duration=shown.history.t)
        _log_shown(batch, f"{prefix}/{shown_as}", shown.history, result.deviation_limit)
        _log_pose(batch, prefix, shown.history)
        batch.send(sink)
    if result.runs:
        _log_search(prefix, result, governing_index).send(sink)
    airframe = None
    if aircraft is not None and aircraft.gear is not None:
        cg_percent = record.get("conditions", {}).get("cg_mac_percent")
        cg = cg_percent / 100.0 if cg_percent is not None else aircraft.aerodynamics.reference_cg
        airframe = _airframe(aircraft, cg, result.failed_engine)
    _log_world(static, prefix, result, shown, airframe)
    static.archetype(f"{prefix}/summary", rr.TextDocument, 1, text=[_summary_vmcg(record, result, shown)],
                     media_type=[rr.MediaType.MARKDOWN])
    static.send(sink)


# ---------------------------------------------------------------------------------------------
# V_MCA points
# ---------------------------------------------------------------------------------------------


def _format_value(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _vmca_group(record: dict) -> tuple[str, str]:
    """(entity path, description) of the sweep a V_MCA point belongs to: its conditions but weight."""
    # the weight is the sweep's axis; the temperature follows from altitude and ISA deviation
    conditions = {k: v for k, v in sorted(record.get("conditions", {}).items())
                  if k not in ("weight_kg", "temperature_K") and v is not None}
    description = ", ".join(f"{k}={_format_value(v)}" for k, v in conditions.items()) or "all"
    return f"/vmca/{rr.escape_entity_path_part(description)}", description


def _log_vmca(sink: _Sink, entries: list[tuple[dict, VmcaResult]], describe: bool) -> None:
    """One sweep over weight: speeds, control angles and the branch, on ``weight_kg``; the series
    names carry the sweep's conditions if ``describe`` (when several sweeps share the plots)."""
    group, description = _vmca_group(entries[0][0])
    entries = sorted(entries, key=lambda e: (e[0]["conditions"]["weight_kg"], e[0]["point_id"]))
    batch = _Batch(WEIGHT, sequence=[int(round(record["conditions"]["weight_kg"])) for record, _ in entries])

    def value(x):
        return np.nan if x is None else float(x)

    speeds = [[value(r.V_mca_cas), r.V_stall_cas, 1.13 * r.V_stall_cas] for _, r in entries]
    angles = [[math.degrees(value(r.delta_r)), math.degrees(value(r.delta_a)), math.degrees(value(r.beta))]
              for _, r in entries]
    for name, values, names in (
        ("speeds_mps", speeds, ["V_MCA (CAS)", "V_S (CAS)", "1.13 V_SR (CAS)"]),
        ("angles_deg", angles, ["rudder", "aileron", "sideslip"]),
    ):
        batch.scalars(f"{group}/{name}", values, names=[f"{n} {description}" if describe else n for n in names],
                      colors=list(_PALETTE[:3]), widths=[2.0] * 3)
    text = [f"{record['point_id']} {record.get('label', '')}: "
            + (f"V_MCA {r.V_mca_cas:.2f} m/s CAS, {r.branch}, V_MCA/V_S {r.ratio_to_stall:.3f}"
               if r.status == "ok" else f"no solution: {r.reason}")
            for record, r in entries]
    batch.column(f"{group}/log", "TextLog:text", pa.array(text, pa.utf8()))
    batch.column(f"{group}/log", "TextLog:level", pa.array(["INFO" if r.status == "ok" else "WARN" for _, r in entries],
                                                          pa.utf8()))
    batch.send(sink)


# ---------------------------------------------------------------------------------------------
# Files
# ---------------------------------------------------------------------------------------------


def _framed(file, *messages: pa.Buffer) -> None:
    for message in messages:
        file.write(message.size.to_bytes(8, "little"))
        file.write(message)


def _read_part(path: Path) -> Iterator[pa.RecordBatch]:
    """The tables of a part file (:func:`save_points`), with their schema metadata."""
    with pa.memory_map(str(path)) as source:
        while source.tell() < source.size():
            schema = pa.ipc.read_schema(source.read_buffer(int.from_bytes(source.read(8), "little")))
            yield pa.ipc.read_record_batch(source.read_buffer(int.from_bytes(source.read(8), "little")), schema)


_RUN_ID, _POINT_ID, _RUNS, _ENGINES = b"flighttest:run_id", b"flighttest:point_id", b"flighttest:runs", b"flighttest:engines"
#: TimeHistory fields stored in a part, one column each (``thrust`` as a column per engine).
_STORED = tuple(f.name for f in fields(TimeHistory) if f.name not in ("thrust", "engine_names"))


def save_points(path: str | Path, run_id: str, items: Sequence[tuple[dict, object]]) -> Path:
    """Write what the Rerun log of a batch of V_MCG points needs to one part file, for :func:`merge_parts`.

    A worker writes each of its batches to a part of its own with this: the time histories of every
    run of each search, one Arrow table per point with its runs one after the other (two IPC
    messages, schema and data, behind their lengths; the schema metadata names the point, its runs
    with their lengths, and the run id). The run shown in color
    (:func:`_shown_run`) is kept at every step, the others at the samples ``runs/`` logs (and their
    last one). The Rerun columns are built and encoded in :func:`merge_parts`, which runs beside the
    report: on this workload building them costs about half as much as the physics, and the workers
    are what the run waits for.

    Parameters
    ----------
    path : str or pathlib.Path
        File to write (``OUT/rerun/part-<session>-<batch>.ftpart``); replaced if it exists.
    run_id : str
        Id of the run; the merge checks it.
    items : sequence of (dict, VmcgResult or VmcaResult or None)
        ``(record, result)`` per point, ``record`` the point's record (``point_id`` is what is read).
        V_MCA results and None (a failed point) add nothing: the merge logs them from their records.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as file:
        for record, result in items:
            if isinstance(result, VmcgResult):
                shown = _shown_run(result)
                stored = [(str(k), run) for k, run in enumerate(result.runs) if run.history is not None]
                if result.governing is not None and result.governing.history is not None \
                        and all(run is not result.governing for _, run in stored):
                    stored.append(("governing", result.governing))  # re-run with a history after the search
                if not stored:
                    continue
                # one table per point, its runs one after the other (a table per run costs 10 times more)
                keep = [slice(None) if run is shown else np.union1d(search_samples(run.history), [len(run.history.t) - 1])
                        for _, run in stored]
                engines = stored[0][1].history.engine_names
                columns = [np.concatenate([np.asarray(getattr(run.history, name))[i] for (_, run), i in zip(stored, keep)])
                           for name in _STORED]
                thrust = np.concatenate([np.asarray(run.history.thrust)[i] for (_, run), i in zip(stored, keep)])
                table = pa.RecordBatch.from_arrays([pa.array(c) for c in columns + list(thrust.T)],
                                                   names=list(_STORED) + [f"thrust_{e}" for e in engines])
                runs = ",".join(f"{key}:{len(run.history.t[i])}" for (key, run), i in zip(stored, keep))
                meta = {_RUN_ID: run_id.encode(), _POINT_ID: record["point_id"].encode(), _RUNS: runs.encode(),
                        _ENGINES: "\n".join(engines).encode()}
                _framed(file, table.schema.with_metadata(meta).serialize(), table.serialize())
            elif result is not None and not isinstance(result, VmcaResult):
                raise TypeError(f"point {record['point_id']}: cannot log a {type(result).__name__}")
    return path


def _histories(table: pa.RecordBatch) -> dict[str, TimeHistory]:
    """The TimeHistory of each run in a point's table of a part, by run key (its index, or ``governing``)."""
    meta = table.schema.metadata
    engines = tuple(meta[_ENGINES].decode().split("\n"))
    keys, lengths = zip(*(item.rsplit(":", 1) for item in meta[_RUNS].decode().split(",")))
    bounds = np.cumsum([0, *map(int, lengths)])
    columns = {name: table.column(name).to_numpy() for name in _STORED}
    thrust = np.column_stack([table.column(f"thrust_{e}").to_numpy() for e in engines])
    return {key: TimeHistory(**{name: v[a:b] for name, v in columns.items()}, thrust=thrust[a:b], engine_names=engines)
            for key, a, b in zip(keys, bounds[:-1], bounds[1:])}


def _vmcg_result(stored: dict, histories: Mapping[str, TimeHistory]) -> VmcgResult:
    """A point's VmcgResult from its record (``vmcg``) and the histories of its part."""
    runs = tuple(EngineFailureRun(RunSummary(**summary), histories.get(str(k)))
                 for k, summary in enumerate(stored["runs"]))
    governing = None
    if stored["governing"] is not None:
        summary = RunSummary(**stored["governing"])
        governing = (EngineFailureRun(summary, histories["governing"]) if "governing" in histories else
                     next((run for run in runs if run.summary == summary), EngineFailureRun(summary)))
    best = stored["best_d_max"]
    return VmcgResult(stored["status"], stored["V_mcg"], stored["failed_engine"], stored["deviation_limit"],
                      stored["d_max"], math.inf if best is None else best,
                      tuple(stored["window"]) if stored["window"] else None, runs, governing,
                      reason=stored["reason"], tolerance=stored["tolerance"])


def _log_failed(sink: _Sink, record: dict) -> None:
    text = (f"## {record['point_id']} — {record.get('kind', '')} — {record.get('label', '')}\n\n"
            f"**{record.get('status', 'error')}**: {record.get('error') or 'no result'}")
    static = _Batch()
    static.archetype(f"{point_path(record['point_id'])}/summary", rr.TextDocument, 1, text=[text],
                     media_type=[rr.MediaType.MARKDOWN])
    static.send(sink)


def merge_parts(out_dir: str | Path, run_id: str) -> Path:
    """Write ``OUT/timehistories.rrd``: every point of the run, its V_MCA sweeps and the blueprint.

    The point records ``OUT/points/<point_id>.json`` say what goes in: each V_MCG record names the
    part that holds its runs' histories (``rerun_part``), so a point computed again on
    ``--resume`` is taken from its new part only, and a part no record names is left out. V_MCA
    points are logged from their records, one sweep over weight per set of other conditions, and
    failed points as their summary. The aircraft (``OUT/aircraft.yaml``, if there) draws the
    airplane in the 3D views. The blueprint names each point's tab by its label.

    Parts are read in sorted file-name order, so the same parts always give the same file. The
    file is written next to its final name and moved into place, so a reader never sees a
    half-written file (nor a stale one: a failed merge leaves none).

    Parameters
    ----------
    out_dir : str or pathlib.Path
        The run directory.
    run_id : str
        Recording id of the run; every part must carry it.

    Returns
    -------
    pathlib.Path
        ``OUT/timehistories.rrd``.

    Raises
    ------
    ValueError
        If a part was written for another run than ``run_id``, or lacks a point its record names it for.
    """
    out_dir = Path(out_dir)
    records = [json.loads(f.read_text()) for f in sorted((out_dir / "points").glob("*.json"))]
    members: dict[str, list[dict]] = {}  # part file name -> the records that name it
    for record in records:
        if record.get("rerun_part"):
            members.setdefault(record["rerun_part"], []).append(record)
    groups: dict[str, list] = {}
    for record in records:
        if record.get("vmca"):
            groups.setdefault(_vmca_group(record)[0], []).append((record, VmcaResult(**record["vmca"])))
    aircraft_file = out_dir / "aircraft.yaml"
    aircraft = load_aircraft(aircraft_file) if aircraft_file.is_file() else None
    final = out_dir / "timehistories.rrd"
    tmp = final.with_name(final.name + ".tmp")
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=run_id, send_properties=False)
    rec.save(tmp)
    sink = _Sink(rec, set())
    try:
        for name in sorted(members):
            wanted = {record["point_id"] for record in members[name]}
            histories: dict[str, dict[str, TimeHistory]] = {}
            for table in _read_part(out_dir / "rerun" / name):
                meta = table.schema.metadata
                if meta.get(_RUN_ID) != run_id.encode():
                    raise ValueError(f"{out_dir / 'rerun' / name}: written for run "
                                     f"{meta.get(_RUN_ID, b'').decode()!r}, not {run_id!r}")
                if (point_id := meta[_POINT_ID].decode()) in wanted:
                    histories[point_id] = _histories(table)
            for record in members[name]:
                if record.get("vmcg"):
                    if record["vmcg"]["runs"] and record["point_id"] not in histories:
                        raise ValueError(f"{out_dir / 'rerun' / name}: holds no log of point {record['point_id']}, "
                                         "which its record says it does")
                    result = _vmcg_result(record["vmcg"], histories.get(record["point_id"], {}))
                    _log_vmcg(sink, record, result, aircraft)
                else:
                    _log_failed(sink, record)
        for group in sorted(groups):
            _log_vmca(sink, groups[group], describe=len(groups) > 1)
        if not sink.entities:
            empty = _Batch()
            empty.archetype("/summary", rr.TextDocument, 1, text=["No point of this run was logged."])
            empty.send(sink)
        labels = {point_path(r["point_id"]): r.get("label") or r["point_id"] for r in records}
        rec.send_blueprint(default_blueprint(sink.entities, labels), make_active=False, make_default=True)
    except BaseException:
        rec.disconnect()
        tmp.unlink(missing_ok=True)
        raise
    rec.flush()
    rec.disconnect()
    os.replace(tmp, final)
    return final


# ---------------------------------------------------------------------------------------------
# Blueprint
# ---------------------------------------------------------------------------------------------

_POINT = re.compile(r"^/points/((?:[^/\\]|\\.)+)/")


def _point_tab(prefix: str, name: str, paths: set[str]) -> rrb.Container:
    """3D runway view and search log beside deviation, heading/sideslip, rudder and thrust panels."""
    source = next((f"{prefix}/{name}" for name in ("governing", "closest") if f"{prefix}/{name}/deviation_m" in paths),
                  f"{prefix}/runs")

    def contents(*entities: str) -> list[str]:
        return [f"+ {e}" for e in entities if e in paths]

    # runs/ carries no style: its runs are drawn translucent grey, under the shown run's colors
    grey = [rr.SeriesLines(colors=[(*_GREY, 110)], widths=[1.0])]
    wide = [rr.SeriesLines(widths=[_SHOWN_WIDTH])]
    legend = rrb.PlotLegend(corner=rrb.Corner2D.RightBottom)
    series = rrb.Vertical(
        rrb.TimeSeriesView(name="lateral deviation [m] (grey: every run of the search)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False),
                           contents=contents(f"{prefix}/runs/deviation_m", f"{source}/deviation_m")),
        rrb.TimeSeriesView(name="heading, track and path sideslip [deg]", plot_legend=legend, defaults=wide,
                           contents=contents(f"{source}/heading_deg")),
        rrb.TimeSeriesView(name="rudder and aileron [deg] (grey: rudder of every run)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False),
                           contents=contents(f"{prefix}/runs/rudder_deg", f"{source}/controls_deg")),
        rrb.TimeSeriesView(name="thrust [kN]", plot_legend=legend, defaults=wide, contents=contents(f"{source}/thrust_kN")),
    )
    left = rrb.Vertical(
        rrb.Spatial3DView(name="runway", origin=f"{prefix}/world",
                          eye_controls=rrb.EyeControls3D(position=[-70.0, 0.0, -30.0], look_target=[60.0, 0.0, 0.0],
                                                         eye_up=[0.0, 0.0, -1.0],
                                                         tracking_entity=f"{prefix}/world/airplane"),
                          line_grid=rrb.LineGrid3D(visible=False)),
        rrb.Tabs(
            rrb.TextDocumentView(name="summary", origin=f"{prefix}/summary"),
            rrb.TextLogView(name="search log", origin=f"{prefix}/search"),
            rrb.TimeSeriesView(name="search (timeline search_step)", origin=f"{prefix}/search"),
        ),
        row_shares=[3, 2],
    )
    return rrb.Horizontal(left, series, column_shares=[1, 1], name=name)


def _natural_key(text: str) -> list:
    """Sort key that orders the numbers inside a text by value ("t_pd 2 s" before "t_pd 10 s")."""
    return [(0, float(part), "") if i % 2 else (1, 0.0, part) for i, part in enumerate(re.split(r"(\d+(?:\.\d+)?)", text))]


def default_blueprint(entity_paths: Iterable[str], labels: Mapping[str, str] | None = None) -> rrb.Blueprint:
    """The default layout for a recording holding ``entity_paths``.

    One tab per V_MCG point (at most :data:`MAX_POINT_TABS`, in natural order of their labels):
    the 3D runway view with the summary and search log below it, beside the time series of lateral
    deviation (with the limits and every run of the search), heading and sideslip, rudder and
    aileron, and thrust. A last tab holds the V_MCA sweeps over weight.

    Parameters
    ----------
    entity_paths : iterable of str
        Entity paths of the recording (e.g. from its schema).
    labels : mapping of str to str, optional
        Tab name of each point, by its entity path (:func:`point_path`); default the point id.
    """
    paths = set(entity_paths)
    labels = dict(labels or {})
    prefixes = {f"/points/{m.group(1)}" for p in paths if (m := _POINT.match(p)) and "/world" in p}
    named = {prefix: labels.get(prefix) or prefix.removeprefix("/points/").replace("\\", "") for prefix in prefixes}
    order = sorted(prefixes, key=lambda prefix: (_natural_key(named[prefix]), prefix))
    tabs = [_point_tab(prefix, named[prefix], paths) for prefix in order[:MAX_POINT_TABS]]
    groups = sorted({p.rsplit("/", 1)[0] for p in paths if p.startswith("/vmca/") and p.endswith("/speeds_mps")})
    if groups:
        everything = rrb.TimeAxis(view_range=rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                                                            end=rrb.TimeRangeBoundary.infinite()))
        tabs.append(rrb.Vertical(
            rrb.TimeSeriesView(name="V_MCA, V_S, 1.13 V_SR [m/s CAS] over weight (timeline weight_kg)", axis_x=everything,
                               contents=[f"+ {g}/speeds_mps" for g in groups]),
            rrb.TimeSeriesView(name="rudder, aileron, sideslip [deg] over weight", axis_x=everything,
                               contents=[f"+ {g}/angles_deg" for g in groups]),
            rrb.TextLogView(name="V_MCA points", contents=[f"+ {g}/log" for g in groups]),
            row_shares=[2, 2, 1], name="V_MCA",
        ))
    timeline = SIM_TIME if prefixes else (WEIGHT if groups else SIM_TIME)
    root = rrb.Tabs(*tabs) if tabs else rrb.TextDocumentView(name="empty run", origin="/summary")
    return rrb.Blueprint(root, rrb.TimePanel(timeline=timeline, state=rrb.PanelState.Collapsed),
                         rrb.BlueprintPanel(state=rrb.PanelState.Collapsed),
                         rrb.SelectionPanel(state=rrb.PanelState.Collapsed))
