"""What names a point: its readable label, its ``point_id`` and its ``input_hash``.

The id depends on the kind and the resolved SI conditions only (not on the label, the file or the
order), so the same conditions give the same id in every campaign and every run. The input hash
adds the aircraft data, the flighttest version and a digest of the physics source
(:func:`flighttest.core.sources.physics_digest`): ``--resume`` reuses a stored result only when it
matches, so a result computed by different code (an edited physics file) is computed again. Floats are rounded to 12 significant digits first, so that neither depends on the last bit.
Changing anything here changes every id: stored runs could no longer be resumed.
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path
from typing import Any, Iterable

from .. import __version__
from ..core import sources
from ..core.condition_keys import ALWAYS, legacy_of
from ..rundir.columns import column

__all__ = ["label", "point_id", "input_hash", "digest", "file_sha256"]


def label(prefix: str, items: Iterable[tuple[str, Any]]) -> str:
    """``prefix`` and each ``key value`` as written: ``label("demo", [("t_pd", "1 s")])`` -> ``"demo t_pd 1 s"``."""
    return " ".join([prefix] + [f"{k} {v}" for k, v in items])


def digest(obj: Any) -> str:
    """sha256 of ``obj`` as canonical JSON (sorted keys, no spaces)."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _canonical(value: Any) -> Any:
    """Floats rounded to 12 significant digits (ids must not depend on the last bit)."""
    if isinstance(value, float):
        return 0.0 if abs(value) < 1e-9 else float(f"{value:.12g}")
    return value


def _canonical_record(record: dict[str, Any]) -> dict[str, Any]:
    return {k: _canonical(v) for k, v in record.items()}


def point_id(kind: str, record: dict[str, Any]) -> str:
    """``<kind>-<10 hex digits>`` from the kind and the conditions record (``columns.conditions_record``).

    A condition at its column's ``id_default`` (a condition added later, at the value that reproduces
    the points written before it) is left out, so that those points keep their ids.
    """
    kept = {k: v for k, v in record.items() if not _at_id_default(kind, k, v)}
    return f"{kind}-" + digest({"kind": kind, **_canonical_record(kept)})[:10]


def _at_id_default(kind: str, name: str, value: Any) -> bool:
    default = _id_default(kind, name)
    return default is not ALWAYS and value == default


@functools.cache  # a constant of the registry, asked for every condition of every point (0.1 ms a point)
def _id_default(kind: str, name: str) -> Any:
    """The id default of the column ``name`` for points of ``kind``; :data:`ALWAYS` for an unknown column."""
    col = column(name)
    if col is None:
        return ALWAYS
    return legacy_of(kind, name) if col.of_conditions is not None else col.id_default


def input_hash(point_id: str, record: dict[str, Any], aircraft_digest: str) -> str:
    """sha256 of the point's id and conditions, the aircraft data (its :func:`digest`), the version and
    the physics source (:func:`flighttest.core.sources.physics_digest`)."""
    return digest({"point_id": point_id, "conditions": _canonical_record(record), "aircraft": aircraft_digest,
                   "flighttest": __version__, "physics": sources.physics_digest()})


def file_sha256(path: Path) -> str:
    """sha256 of a file's bytes."""
    return hashlib.sha256(path.read_bytes()).hexdigest()
