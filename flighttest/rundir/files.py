"""Files as flighttest writes them: atomically (a temporary file in the same folder moved into place with
:func:`os.replace`, so a reader, or a run killed at any moment, sees the whole file or none), JSON as plain
data, CSV without float noise. No fsync: this protects against a killed process, not a power cut."""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable

import numpy as np

if TYPE_CHECKING:  # pandas is imported by the callers that have tables (a worker storing records needs none)
    import pandas as pd

__all__ = ["jsonable", "json_line", "atomic_write", "atomic_parquet", "csv_text", "CSV_DIGITS"]


def jsonable(value: Any) -> Any:
    """Plain JSON data: numpy scalars to Python, non-finite floats to None, tuples to lists."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _plain_scalar(value: Any) -> Any:
    """A numpy scalar as Python (the C encoder's hook for what it does not know)."""
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"Object of type {type(value).__name__} is not JSON serializable")


def json_line(value: Any) -> str:
    """``value`` as one line of plain JSON (:func:`jsonable`) and a newline: the same text as
    ``json.dumps(jsonable(value), allow_nan=False)``, for data with text keys. Data that is plain
    already (finite floats; numpy scalars are converted on the way) goes straight to the C encoder,
    in half the time of converting it first (a point record: 0.14 ms instead of 0.25 ms); data that
    is not (a NaN, a tuple key) is converted first."""
    try:
        text = json.dumps(value, allow_nan=False, default=_plain_scalar)
    except (ValueError, TypeError):
        text = json.dumps(jsonable(value), allow_nan=False)
    return text + "\n"


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: Permissions of the files written (mkstemp would make them private to the user).
_FILE_MODE = 0o666 & ~_umask()


def _atomic(path: Path, write: Callable[[int, str], None]) -> None:
    """``write(fd, tmp)`` to a temporary file in ``path``'s folder (open as ``fd``, named ``tmp``), then
    :func:`os.replace` it to ``path``."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        try:
            os.fchmod(fd, _FILE_MODE)
            write(fd, tmp)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write(path: Path, data: bytes | str) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and :func:`os.replace`."""
    payload = data.encode() if isinstance(data, str) else data

    def write(fd: int, tmp: str) -> None:  # through the open file: opening it again by name costs as much
        view = memoryview(payload)
        while view:
            view = view[os.write(fd, view):]

    _atomic(Path(path), write)


#: Significant digits of a number in a CSV table flighttest writes (:func:`csv_text`).
CSV_DIGITS = 12


def _csv_number(value: float) -> str:
    """``value`` rounded to :data:`CSV_DIGITS` significant digits, written as the shortest text that reads
    back as that rounded float (``9.143999999999998`` -> ``9.144``, ``60000.0`` stays ``60000.0``)."""
    return repr(float(f"{value:.{CSV_DIGITS}g}"))


def csv_text(frame: pd.DataFrame) -> str:
    """A table as the CSV text flighttest writes: numbers without float noise (:data:`CSV_DIGITS`
    significant digits, far finer than any result's accuracy; the Parquet tables and point records keep
    every digit), ``\\n`` line ends, no index."""
    return frame.to_csv(index=False, lineterminator="\n", float_format=_csv_number)


def atomic_parquet(frame: pd.DataFrame, path: Path) -> None:
    """Write ``frame`` to ``path`` as Parquet, atomically (:func:`atomic_write`)."""
    _atomic(path, lambda fd, tmp: frame.to_parquet(tmp, index=False))
