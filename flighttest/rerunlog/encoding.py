"""Rerun columns built with numpy and pyarrow: the one module tied to the component layout of rerun-sdk 0.41.

A :class:`Batch` holds the columns of several entities on one index and sends them as one Arrow
record batch. It knows how Rerun stores each component it writes (Arrow type, chunk-column
metadata, packed colors, float32 vectors); the other modules of :mod:`flighttest.rerunlog` name
only entities and values. The types and metadata are taken from columns the SDK itself builds
(:func:`_templates`), so they are what the pinned SDK sends: after an upgrade of rerun-sdk, this is
the module to check.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pyarrow as pa
import rerun as rr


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


@dataclass
class Sink:
    """The recording being written, and the entity paths logged to it (for the blueprint)."""

    recording: rr.RecordingStream
    entities: set[str]
    #: first and last time [s] of each entity logged on a duration timeline (for the blueprint's time ranges)
    spans: dict[str, tuple[float, float]] = field(default_factory=dict)


class Batch:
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
        self.span: tuple[float, float] | None = None  #: first and last index value of a duration timeline [s]
        if duration is not None:
            duration = np.asarray(duration, dtype=float)
            if len(duration):
                self.span = (float(duration.min()), float(duration.max()))
            ns = np.round(duration * 1e9).astype(np.int64)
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

    def _column(self, entity: str, component: str, values: pa.Array | None = None) -> None:
        """``component`` of ``entity`` from its instances ``values``: all of them in the one row of a
        static batch, else one per row; None gives the template's constant (static batches)."""
        type_, meta, constant = _TEMPLATES[component]
        if values is None:
            self._add(entity, constant, meta)
            return
        offsets = [0, len(values)] if self.timeline is None else np.arange(self.rows + 1, dtype=np.int32)
        self._add(entity, pa.ListArray.from_arrays(pa.array(offsets, pa.int32()), values, type=type_), meta)

    def _vector_column(self, entity: str, component: str, values) -> None:
        """``component`` of ``entity`` from rows of ``values`` (``n x d``), its float32 vectors."""
        self._column(entity, component, _vectors(_instance_type(component), values))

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

    def text_log(self, entity: str, text: Sequence[str], levels: Sequence[str]) -> None:
        """``TextLog`` of ``entity``: one line per row, with its level (``"INFO"``, ``"WARN"``)."""
        self._column(entity, "TextLog:text", pa.array(list(text), pa.utf8()))
        self._column(entity, "TextLog:level", pa.array(list(levels), pa.utf8()))

    def text_document(self, entity: str, text: str, *, markdown: bool = True) -> None:
        """A ``TextDocument`` (static batches), Markdown unless ``markdown`` is False (plain text).

        Built by the SDK: a handful per recording, where its wrappers cost nothing."""
        values = {"text": [text], "media_type": [rr.MediaType.MARKDOWN]} if markdown else {"text": [text]}
        for column in rr.TextDocument.columns(**values).partition([1]):
            d = column.component_descriptor()
            meta = {b"rerun:component": d.component.encode(), b"rerun:kind": b"data"}
            if d.archetype:
                meta[b"rerun:archetype"] = d.archetype.encode()
            if d.component_type:
                meta[b"rerun:component_type"] = d.component_type.encode()
            self._add(entity, column.as_arrow_array(), meta)

    def line_strips(self, entity: str, points: np.ndarray, lengths: Sequence[int], colors, radii: Sequence[float],
                    labels: Sequence[str]) -> None:
        """``LineStrips3D`` in one row (static batches): the strips one after the other in ``points``
        (``n x 3`` [m]), ``lengths[j]`` points each; per strip RGB colors, radii [m] and labels (shown
        on hover only)."""
        offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int32)
        strip = _instance_type("LineStrips3D:strips")
        self._column(entity, "LineStrips3D:strips",
                     pa.ListArray.from_arrays(pa.array(offsets), _vectors(strip.value_type, points), type=strip))
        self._column(entity, "LineStrips3D:colors", _rgba(colors))
        self._column(entity, "LineStrips3D:radii", pa.array(radii, pa.float32()))
        self._column(entity, "LineStrips3D:labels", pa.array(list(labels), pa.utf8()))
        self._column(entity, "LineStrips3D:show_labels")

    def boxes(self, entity: str, centers, half_sizes, colors, labels: Sequence[str] | None = None) -> None:
        """Solid ``Boxes3D`` in one row (static batches): centers and half sizes (``n x 3`` [m]),
        RGB colors, labels (shown on hover only)."""
        self._vector_column(entity, "Boxes3D:centers", centers)
        self._vector_column(entity, "Boxes3D:half_sizes", half_sizes)
        self._column(entity, "Boxes3D:colors", _rgba(colors))
        self._column(entity, "Boxes3D:fill_mode")
        if labels is not None:
            self._column(entity, "Boxes3D:labels", pa.array(list(labels), pa.utf8()))
            self._column(entity, "Boxes3D:show_labels")

    def frd_axes(self, entity: str) -> None:
        """``ViewCoordinates`` FRD of ``entity`` (static batches): x forward, y right, z down."""
        self._column(entity, "ViewCoordinates:xyz")

    def poses(self, entity: str, translations, quaternions) -> None:
        """``Transform3D`` of ``entity``, one per row: translations (``rows x 3`` [m]) and rotations as
        unit quaternions (``rows x 4``, x y z w)."""
        self._vector_column(entity, "Transform3D:translation", translations)
        self._vector_column(entity, "Transform3D:quaternion", quaternions)

    def send(self, sink: Sink) -> None:
        """Log the batch (nothing when it holds no component)."""
        if self.entities:
            sink.entities.update(self.entities)
            if self.span is not None:
                for entity in self.entities:
                    first, last = sink.spans.get(entity, self.span)
                    sink.spans[entity] = (min(first, self.span[0]), max(last, self.span[1]))
            batch = pa.RecordBatch.from_arrays(self.arrays, schema=pa.schema(self.fields))
            sink.recording.send_record_batch(batch, index=[self.timeline] if self.timeline else None)
