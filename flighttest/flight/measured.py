"""The measured-run file: one flown engine cut's time history, read and converted to SI.

The contract (``docs/flights.md``)
----------------------------------
- CSV (comma separated, one header row, one row per sample) or Parquet with the same columns.
- Each header cell is ``name [unit]`` with a unit pint reads (``time [s]``, ``lateral_deviation [ft]``,
  ``cas [kt]``); a dimensionless column has no bracket. Names are matched case-insensitively;
  columns the contract does not name are kept out of the run and listed in ``MeasuredRun.ignored``.
- Required: ``time``; ``lateral_deviation`` (CG from the runway centerline, right positive) or GNSS
  fixes ``latitude`` and ``longitude`` (WGS-84, with the campaign's ``runway:``; optional
  ``altitude``, :mod:`.gnss`); ``cas`` or ``ground_speed``; ``heading`` (from the runway heading, nose
  right positive) or ``true_heading`` (from true north, with ``runway:``).
- Optional: ``along_track``, ``yaw_rate``, ``roll``, ``rudder`` (trailing edge left positive, as
  in the model), ``aileron`` (rolling right positive), ``pedal_force``, ``throttle`` (the live
  engines' lever, a ratio: 100 % takeoff), ``thrust_<engine name>``, ``n1_<engine name>`` (a ratio),
  ``engine_cut`` (0 before the cut, 1 from the first sample at or after it).
- Time strictly increasing; the required channels have a value in every row; an optional channel
  may leave cells empty (missing samples, NaN).

Every mistake is an :class:`~flighttest.errors.InputError` naming the file, the line (CSV: the
file's line, the header being line 1; Parquet: the data row) and the column.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..errors import InputError, Problem
from ..units import UnitError, to_si
from .table_file import SampleLines, open_table

__all__ = ["MeasuredRun", "CHANNELS", "read_measured"]

#: Channel name -> dimension of :data:`flighttest.units.DIMENSIONS` ("" for a 0/1 flag).
CHANNELS: dict[str, str] = {
    "time": "time",
    "lateral_deviation": "length",
    "cas": "speed",
    "ground_speed": "speed",
    "heading": "angle",
    "along_track": "length",
    "yaw_rate": "angular_rate",
    "roll": "angle",
    "rudder": "angle",
    "aileron": "angle",
    "pedal_force": "force",
    "throttle": "ratio",
    "engine_cut": "",
    "latitude": "angle",
    "longitude": "angle",
    "altitude": "length",
    "true_heading": "angle",
}
#: Required channels: each entry one of its alternatives (the first is what the reduction reads; a
#: GNSS fix or a true heading is turned into it with the campaign's ``runway:``, :mod:`.gnss`).
_REQUIRED = (("time",), ("lateral_deviation", "latitude"), ("heading", "true_heading"), ("cas", "ground_speed"))
#: Per-engine channels: prefix -> dimension (``thrust_left``, ``n1_right``).
_ENGINE = {"thrust": "force", "n1": "ratio"}
_ENGINE_CHANNEL = re.compile(r"^(thrust|n1)_([a-z][a-z0-9_]*)$")
_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[([^\]]*)\])?\s*$")


@dataclass(frozen=True)
class MeasuredRun:
    """One measured engine cut, SI (s, m, m/s, rad, rad/s, N); missing samples are NaN."""

    file: str  #: the file as the user named it
    time: np.ndarray  #: [s], in the file's time base
    channels: dict[str, np.ndarray]  #: every contract channel present except time, SI
    thrust: dict[str, np.ndarray] = field(default_factory=dict)  #: engine name -> thrust [N]
    n1: dict[str, np.ndarray] = field(default_factory=dict)  #: engine name -> fan speed N1 [fraction]
    ignored: tuple[str, ...] = ()  #: header cells the contract does not name
    headers: dict[str, str] = field(default_factory=dict)  #: channel -> its header cell, as written
    #: the line (CSV) or row (Parquet) of a sample, by its index (:class:`SampleLines`); None: the index + 2
    lines: Callable[[int], int] | None = field(default=None, compare=False, repr=False)

    def line(self, i: int) -> int:
        """The line of sample ``i`` in the file (CSV: the header is line 1; Parquet: the data row)."""
        return self.lines(int(i)) if self.lines is not None else int(i) + 2

    def header(self, name: str) -> str:
        """The header cell of channel ``name`` (its name when not read from a file)."""
        return self.headers.get(name, name)

    def has(self, name: str) -> bool:
        return name in self.channels

    def cut_sample(self) -> int | None:
        """Index of the first sample flagged ``engine_cut`` (after a sample that is not), or None
        without the column or a flagged sample."""
        flag = self.channels.get("engine_cut")
        if flag is None:
            return None
        on = np.flatnonzero(flag >= 0.5)
        return int(on[0]) if on.size else None

    def cut_time(self) -> float | None:
        """Time of the first sample flagged ``engine_cut`` [s] (the cut is at or before it: see
        :func:`flighttest.flight.cut_time.estimate_cut_time`), or None without the column."""
        i = self.cut_sample()
        return None if i is None else float(self.time[i])


def read_measured(path: str | Path, file: str | None = None, earlier: int = 0) -> MeasuredRun:
    """Read a measured-run file (CSV or Parquet by its extension) into SI.

    The caps of :mod:`.table_file` (its size, rows, columns, and samples in all with the ``earlier``
    files) are checked before the file is read whole: a Parquet file's row count from its metadata, a
    CSV file's size, then its rows as they are read (in chunks, so that a file of short rows stops at
    the cap).

    Parameters
    ----------
    path : str or Path
        The file.
    file : str, optional
        How to name the file in messages (default: ``path`` as given).
    earlier : int
        Samples of the campaign's files read before this one (:data:`.table_file.MAX_SAMPLES_IN_ALL`).

    Raises
    ------
    flighttest.errors.InputError
        The file cannot be read or breaks the contract (file, line, column, what was expected).
    """
    path = Path(path)
    file = file or str(path)
    headers, chunks, lines = open_table(path, file, earlier)
    columns, ignored, problems = _columns(headers, file)
    present = {name for name, _ in columns.values()}
    missing = [" or ".join(names) for names in _REQUIRED if not present.intersection(names)]
    if "latitude" in present and "longitude" not in present or "longitude" in present and "latitude" not in present:
        missing.append("longitude" if "latitude" in present else "latitude")
    if missing:
        found = ", ".join(map(str, headers)) or "none"
        problems.append(Problem(file, 1, "", f"missing required column(s) {', '.join(missing)}; found: {found}"))
    if problems:
        raise InputError(problems)
    values, rows = _values(chunks(list(columns)), columns, file, lines, lines.parquet)
    if rows < 2:
        raise InputError.single(file, "expected at least two samples below the header", line=1)
    time = values.pop("time")
    steps = np.flatnonzero(np.diff(time) <= 0.0)
    if steps.size:
        i = int(steps[0]) + 1
        raise InputError.single(file, f"time must increase from sample to sample, found {time[i]:g} s after "
                                      f"{time[i - 1]:g} s", field=_header_of(columns, "time"), line=lines(i))
    engine = {prefix: {} for prefix in _ENGINE}
    for name in [n for n in values if _ENGINE_CHANNEL.match(n)]:
        prefix, engine_name = _ENGINE_CHANNEL.match(name).groups()
        engine[prefix][engine_name] = values.pop(name)
    return MeasuredRun(file=file, time=time, channels=values, thrust=engine["thrust"], n1=engine["n1"],
                       ignored=tuple(ignored), headers={n: str(h) for h, (n, _) in columns.items()}, lines=lines)


def _shown(cell) -> str:
    """A cell as a message quotes it: its repr, its first 40 characters of a longer text."""
    text = repr(cell)
    return text if len(text) <= 60 else f"{text[:40]}... ({len(str(cell)):,} characters)"


def _values(chunks, columns: dict, file: str, lines: SampleLines, parquet: bool) -> tuple[dict[str, np.ndarray], int]:
    """Each contract channel's numbers in SI (every problem of the cells listed), and the row count."""
    import pandas as pd

    where = "row" if parquet else "line"
    parts: dict[str, list[np.ndarray]] = {header: [] for header in columns}
    problems: dict[str, Problem] = {}
    rows = 0
    for chunk in chunks:
        for header, (name, factor) in columns.items():
            if header in problems:
                continue
            column = chunk[header]
            if parquet and (column.dtype == np.float64 or column.dtype.kind in "iu"):
                numbers = column.to_numpy(dtype=float)  # what its text reads back as, exactly
                text_empty = np.isnan(numbers)
            else:
                if parquet:
                    column = column.astype(str).where(column.notna(), "")
                text = column.str.strip()
                numbers = pd.to_numeric(text, errors="coerce").to_numpy(dtype=float)
                text_empty = (text == "").to_numpy()
            bad = np.flatnonzero(np.isnan(numbers) & ~text_empty | np.isinf(numbers))
            if bad.size:
                i = int(bad[0])
                line = lines(rows + i)
                problems[header] = Problem(file, line, header, f"expected a number, found {_shown(column.iloc[i])}"
                                           + (f" ({where} {line})" if parquet else ""))
                continue
            empty = np.flatnonzero(np.isnan(numbers))
            if empty.size and any(name in names for names in _REQUIRED):
                problems[header] = Problem(file, lines(rows + int(empty[0])), header,
                                           "a required channel needs a value in every row")
                continue
            parts[header].append(numbers * factor)
        rows += len(chunk)
    if problems:
        raise InputError(list(problems.values()))
    return {name: np.concatenate(parts[header]) if parts[header] else np.array([])
            for header, (name, _) in columns.items()}, rows


def _columns(headers: list, file: str) -> tuple[dict[str, tuple[str, float]], list[str], list[Problem]]:
    """Header cell -> (channel name, factor to SI); the cells ignored; the problems."""
    columns: dict[str, tuple[str, float]] = {}
    ignored, problems, seen = [], [], {}
    for header in headers:
        match = _HEADER.match(str(header))
        name = match.group(1).lower() if match else None
        per_engine = _ENGINE_CHANNEL.match(name) if name else None
        if name is None or (name not in CHANNELS and not per_engine):
            ignored.append(str(header))
            continue
        if name in seen:
            problems.append(Problem(file, 1, str(header), f"the channel {name!r} appears twice (also {seen[name]!r})"))
            continue
        seen[name] = str(header)
        dimension = _ENGINE[per_engine.group(1)] if per_engine else CHANNELS[name]
        unit = (match.group(2) or "").strip()
        if not dimension:
            if unit:
                problems.append(Problem(file, 1, str(header), f"{name} is a 0/1 flag: give it without a unit"))
            columns[header] = (name, 1.0)
            continue
        if not unit:
            problems.append(Problem(file, 1, str(header), f"expected a unit in brackets, e.g. '{name} "
                                                          f"[{_EXAMPLE_UNIT[dimension]}]'"))
            continue
        try:
            columns[header] = (name, to_si(f"1 {unit}", dimension))
        except UnitError as exc:
            problems.append(Problem(file, 1, str(header), f"the unit [{unit}] does not fit {name}: {exc}"))
    return columns, ignored, problems


_EXAMPLE_UNIT = {"time": "s", "length": "m", "speed": "kt", "angle": "deg", "angular_rate": "deg/s", "force": "N",
                 "ratio": "%"}


def _header_of(columns: dict, name: str) -> str:
    return next(h for h, (n, _) in columns.items() if n == name)
