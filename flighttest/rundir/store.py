"""The run directory: per-point records written atomically, the results table and the manifest.

Layout (``docs/contracts.md``)::

    OUT/
      points/<point_id>.json        one record per finished point, written atomically
      histories/<point_id>.parquet  governing engine-failure run of each vmcg point
      rerun/part-<session>-<batch>.ftpart  time histories of each batch, logged into timehistories.rrd
      results.csv, results.parquet  one row per point, in campaign order, deterministic
      manifest.json                 command line, hashes, versions, timings
      campaign.yaml, aircraft.yaml  copies of the inputs as run

Every file is written atomically (:mod:`flighttest.rundir.files`): a reader, or a run killed at any
moment, sees either the whole file or none. A point's history is written before its record: a
record on disk means the point is complete.

``--force`` deletes only what flighttest writes (:data:`OWNED`), never the folder itself nor a file
of yours kept in it, and refuses outright when an input of the campaign lies in the folder.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Iterable

from ..errors import InputError, Problem
from .columns import COLUMNS, RESULT_COLUMNS, result_row
from .files import atomic_parquet, atomic_write, csv_text, json_line, jsonable

if TYPE_CHECKING:  # imported where a table is made: a worker storing records needs none
    import pandas as pd

__all__ = ["RunDirectory", "OWNED", "RESULT_COLUMNS", "read_run", "read_record", "results_frame"]

MANIFEST = "manifest.json"
#: The ``format`` of a flighttest manifest: what makes a folder recognisably a run directory.
MANIFEST_FORMAT = "flighttest-manifest/1"
#: What a run directory holds before its manifest is written (a run killed that early).
_SKELETON = ("points", "histories", "rerun")
#: The names of a point's files (``<kind>-<10 hex digits>``, :func:`flighttest.campaign.identity.point_id`)
#: and of a flown cut's (``flight-<10 hex digits>``), as glob patterns.
_HEX = "[0-9a-f]" * 10
_POINT, _FLIGHT = f"vmc[gal]-{_HEX}", f"flight-{_HEX}"
#: Everything flighttest writes in a run directory (``docs/contracts.md``), and so everything
#: ``--force`` deletes: folder ("" the top) -> the names and patterns of its files (and of their
#: temporary files, ``NAME.tmp`` and ``.NAME.*.tmp``). Outside ``points/`` the patterns are flighttest's
#: own names, not every ``*.parquet`` or ``*.svg``: a file they do not name (your notes, a measured cut
#: kept beside the run, ``flights/cut-07.parquet``) is never deleted.
OWNED: dict[str, tuple[str, ...]] = {
    "": ("manifest.json", "results.csv", "results.parquet", "campaign.yaml", "aircraft.yaml", "afm.csv",
         "uncertainty.json", "uncertainty.csv", "uncertainty_tornado.csv", "flights.csv", "flight_vmcg.csv",
         "flight_groups.json", "report.html", "report.pdf", "cards.pdf", "timehistories.rrd", "timehistories.rbl"),
    "points": ("*.json",),  # each is read as a point record (read_run), so each is flighttest's
    "histories": (f"{_POINT}.parquet",),
    "rerun": ("part-[0-9]*-[0-9]*.ftpart",),
    "figures": (f"point-{_POINT}.svg", "matrix.svg", "vmca-[0-9]*.svg", "vmca-dynamic.svg", f"{_FLIGHT}.svg",
                "buildup-[0-9]*.svg", f"uncertainty-histogram-{_POINT}.svg", f"uncertainty-tornado-{_POINT}.svg",
                "afm-[0-9]*.svg"),
    "cards": (f"{_POINT}.html", "cards.json"),
    "flights": (f"{_FLIGHT}.json", f"{_FLIGHT}.measured.parquet", f"{_FLIGHT}.predicted.parquet"),
}


class RunDirectory:
    """One run directory on disk (see the module docstring for its layout)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.points = self.path / "points"
        self.histories = self.path / "histories"
        self.rerun = self.path / "rerun"

    @classmethod
    def prepare(cls, path: str | Path, *, force: bool = False, resume: bool = False,
                inputs: dict[str, Path] | None = None) -> "RunDirectory":
        """Create the run directory, refusing to overwrite one without ``force`` or ``resume``.

        ``force`` deletes what flighttest wrote in an existing run directory (a folder whose
        ``manifest.json`` has the flighttest manifest format; :data:`OWNED`); ``resume`` keeps what
        is there. Neither touches a folder that is not a run directory.

        Parameters
        ----------
        inputs : dict, optional
            What the run reads (what it is, e.g. ``the campaign file`` -> its path): none of them
            may lie inside the folder that ``force`` would clear.

        Raises
        ------
        flighttest.errors.InputError
            If the folder exists and neither flag allows using it, or ``force`` would delete an input.
        """
        run = cls.check(path, force=force, resume=resume, inputs=inputs)
        if force and not resume and run.path.is_dir():
            run.clear()
        for folder in (run.points, run.histories, run.rerun):
            folder.mkdir(parents=True, exist_ok=True)
        run.remove_partial_files()
        return run

    @classmethod
    def check(cls, path: str | Path, *, force: bool = False, resume: bool = False,
              inputs: dict[str, Path] | None = None) -> "RunDirectory":
        """The run directory at ``path`` if :meth:`prepare` may use it, without changing anything on disk.

        Raises
        ------
        flighttest.errors.InputError
            As :meth:`prepare`.
        """
        run = cls(path)
        p = run.path
        if p.exists() and not p.is_dir():
            raise InputError.single(str(p), "the output path exists and is not a folder")
        if not p.is_dir() or run._is_empty():
            return run
        if not run.is_run_directory():
            what = "resume" if resume else "replace (--force)" if force else "use"
            raise InputError.single(
                str(p), f"not a flighttest run directory (no flighttest manifest.json): nothing to {what}; "
                "flighttest writes only into its own run directories, choose another output folder")
        if not force and not resume:
            raise InputError.single(
                str(p), "the output folder exists; use --resume to continue that run, --force to replace it, "
                "or choose another folder")
        if force:
            inside = [(what, Path(f)) for what, f in (inputs or {}).items() if _within(Path(f), p)]
            if inside:
                raise InputError([Problem(str(f), None, "", f"{what} is inside the run directory {p}, which --force "
                                          "would replace: copy it out of the folder, or run into another folder")
                                  for what, f in inside])
        return run

    def clear(self) -> None:
        """Delete what flighttest wrote here (:data:`OWNED`), and each of its folders left empty."""
        for folder, patterns in OWNED.items():
            where = self.path / folder
            if not where.is_dir():
                continue
            for pattern in patterns:
                for glob in (pattern, f"{pattern}.tmp", f".{pattern}.*.tmp"):
                    for path in where.glob(glob):
                        if path.is_file() or path.is_symlink():
                            path.unlink()
            if folder and not any(where.iterdir()):
                where.rmdir()

    def is_run_directory(self) -> bool:
        """Whether the folder holds a flighttest manifest (:data:`MANIFEST_FORMAT`)."""
        manifest = self.read_manifest()
        return isinstance(manifest, dict) and manifest.get("format") == MANIFEST_FORMAT

    def _is_empty(self) -> bool:
        """Empty, or only the empty skeleton of a run killed before it wrote its manifest."""
        return all(e.name in _SKELETON and e.is_dir() and not any(e.iterdir()) for e in self.path.iterdir())

    def remove_partial_files(self) -> None:
        """Delete temporary files left by a killed run."""
        for folder in (self.path, self.points, self.histories, self.rerun):
            for pattern in (".*.tmp", ".*.tmp.rrd"):
                for tmp in folder.glob(pattern):
                    tmp.unlink(missing_ok=True)

    # --- points ---------------------------------------------------------------------------------

    def point_path(self, point_id: str) -> Path:
        return self.points / f"{point_id}.json"

    def history_path(self, point_id: str) -> Path:
        return self.histories / f"{point_id}.parquet"

    def write_point(self, record: dict, history: pd.DataFrame | None = None) -> None:
        """Store one finished point: its history (if any) first, then its record (on one line,
        :func:`json_line`: the indented form takes Python's slow encoder, a tenth of an uncertainty
        sample's time)."""
        if history is not None:
            atomic_parquet(history, self.history_path(record["point_id"]))
        atomic_write(self.point_path(record["point_id"]), json_line(record))

    def read_point(self, point_id: str) -> dict | None:
        """The stored record of ``point_id``, or None if there is none (or it cannot be read)."""
        try:
            return json.loads(self.point_path(point_id).read_text())
        except (OSError, ValueError):
            return None

    def reusable(self, point_id: str, input_hash: str) -> dict | None:
        """The stored record if it was computed from the same inputs and did not fail; else None.

        Failed points (``status: error``) are computed again: the cause may have been transient.
        """
        record = self.read_point(point_id)
        if record and record.get("input_hash") == input_hash and record.get("status") != "error":
            return record
        return None

    # --- tables and manifest --------------------------------------------------------------------

    def write_results(self, records: Iterable[dict]) -> pd.DataFrame:
        """Write results.csv and results.parquet from the point records; return the table."""
        frame = results_frame(records)
        atomic_write(self.path / "results.csv", csv_text(frame))
        atomic_parquet(frame, self.path / "results.parquet")
        return frame

    def read_manifest(self) -> dict | None:
        try:
            return json.loads((self.path / MANIFEST).read_text())
        except (OSError, ValueError):
            return None

    def write_manifest(self, manifest: dict) -> None:
        atomic_write(self.path / MANIFEST, json.dumps(jsonable(manifest), indent=1, allow_nan=False) + "\n")

    def copy_inputs(self, campaign_path: Path, aircraft_path: Path) -> None:
        """Copies of the campaign and aircraft files as run."""
        atomic_write(self.path / "campaign.yaml", Path(campaign_path).read_bytes())
        atomic_write(self.path / "aircraft.yaml", Path(aircraft_path).read_bytes())

    def remove(self, names: Iterable[str], keep: Iterable[Path] = ()) -> None:
        """Delete the named files of the top of the run directory (names of :data:`OWNED`), if they
        exist and are not one of ``keep`` (the inputs of the run): the outputs of a section the
        campaign no longer has."""
        kept = {Path(k).resolve() for k in keep}
        for name in names:
            if name not in OWNED[""]:
                raise ValueError(f"{name!r} is not a file flighttest writes")
            path = self.path / name
            if path.resolve() not in kept:
                path.unlink(missing_ok=True)


def _within(path: Path, folder: Path) -> bool:
    """Whether ``path`` is ``folder`` or lies inside it (links resolved)."""
    path, folder = path.resolve(), folder.resolve()
    return path == folder or folder in path.parents


def results_frame(records: Iterable[dict]) -> pd.DataFrame:
    """The results table: one row per record, in the order given (the campaign's), :data:`RESULT_COLUMNS`.

    Numeric columns are float64 (NaN where a column does not apply to a point's kind), text
    columns are strings or None, ``meets_113_vsr`` is a nullable boolean: the same records always
    give the same bytes.
    """
    import pandas as pd

    rows = [result_row(r) for r in records]
    frame = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    for column in COLUMNS:
        name = column.name
        if column.dtype == "bool":
            frame[name] = frame[name].astype("boolean")
        elif column.dtype == "text":
            frame[name] = frame[name].astype(object).where(frame[name].notna(), None)
        else:
            frame[name] = pd.to_numeric(frame[name], errors="coerce").astype("float64")
    return frame


def _read_json(path: Path) -> dict:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single(path, f"cannot read the file: {exc}") from None
    except json.JSONDecodeError as exc:
        raise InputError.single(path, f"not valid JSON: {exc.msg}", line=exc.lineno) from None
    if not isinstance(data, dict):
        raise InputError.single(path, "expected a JSON object")
    return data


_NUMBER = (int, float)
#: The shape of a point record (docs/contracts.md): key -> (allowed JSON types, in words). ``None``
#: in the types allows null; a key not listed is left alone, a listed key may be missing.
_RECORD_SHAPE: dict[str, tuple[tuple, str]] = {
    "input_hash": ((str, type(None)), "a string"),
    "label": ((str, type(None)), "a string"),
    "conditions": ((dict, type(None)), "an object"),
    "vmcg": ((dict, type(None)), "an object or null"),
    "balance": ((dict, type(None)), "an object or null"),
    "vmca": ((dict, type(None)), "an object or null"),
    "vmca_dynamic": ((dict, type(None)), "an object or null"),
    "vmcl": ((dict, type(None)), "an object or null"),
    "crossover_mass": ((*_NUMBER, type(None)), "a number or null"),
    "reference": ((dict, type(None)), "an object or null"),
    "error": ((str, type(None)), "a string or null"),
    "rerun_part": ((str, type(None)), "a string"),
}
_STATUSES = ("ok", "not_demonstrable", "not_applicable", "error")
_REMEDY = " (edited by hand? delete the file and run the campaign again with --resume to recompute the point)"


def read_record(path: Path) -> dict:
    """The point record in ``path``, its shape checked (``conditions`` defaults to ``{}``).

    Raises
    ------
    flighttest.errors.InputError
        Naming the file and the field, if the record is not valid JSON or not shaped as
        flighttest writes it (docs/contracts.md), or if its ``point_id`` is not its file name.
    """
    record = _read_json(path)

    def wrong(field: str, message: str) -> InputError:
        return InputError.single(path, message + _REMEDY, field=field)

    missing = [k for k in ("point_id", "kind", "status") if k not in record]
    if missing:
        raise wrong("", f"point record lacks {', '.join(missing)}")
    if not isinstance(record["point_id"], str) or not record["point_id"]:
        raise wrong("point_id", f"expected the point id, found {record['point_id']!r:.60}")
    if record["point_id"] != path.stem:  # points/<point_id>.json: another id would drop the point unnamed
        raise wrong("point_id", f"the record of point {path.stem!r} names the point {record['point_id']!r:.60}")
    if record["kind"] not in ("vmcg", "vmca", "vmcl"):
        raise wrong("kind", f"unknown point kind {record['kind']!r:.60}")
    if record["status"] not in _STATUSES:
        raise wrong("status", f"expected one of {', '.join(_STATUSES)}, found {record['status']!r:.60}")
    for key, (types, words) in _RECORD_SHAPE.items():
        value = record.get(key)
        if not isinstance(value, types) or isinstance(value, bool) and bool not in types:
            raise wrong(key, f"expected {words}, found {type(value).__name__} {value!r:.60}")
    record["conditions"] = record.get("conditions") or {}
    for key, value in record["conditions"].items():
        if isinstance(value, (dict, list)):
            raise wrong(f"conditions.{key}", f"expected a number or a word, found {type(value).__name__}")
    return record


def read_run(out_dir: str | Path) -> tuple[list[dict], dict]:
    """Read the point records and the manifest of a run directory, for the report and other readers.

    Parameters
    ----------
    out_dir : str or Path
        The run directory written by ``flighttest run``.

    Returns
    -------
    records, manifest
        The point records of the campaign, in its order (the manifest's ``input_hashes``: records
        it does not name are left out; without a manifest, all records by ``point_id``) and the
        manifest (empty if there is none).

    Raises
    ------
    flighttest.errors.InputError
        If ``out_dir`` is not a directory, holds neither point records nor flown cuts (the manifest's
        ``flight_hashes``), or a point record (:func:`read_record`) or a flight record of the manifest
        (:func:`~flighttest.rundir.flight_records.read_flight_record`) is damaged.
    """
    out = Path(out_dir)
    if not out.is_dir():
        raise InputError.single(out, "no such run directory (run `flighttest run CAMPAIGN -o OUT` first)")
    files = sorted((out / "points").glob("*.json"))
    manifest = _read_json(out / MANIFEST) if (out / MANIFEST).is_file() else {}
    if not files and not manifest.get("flight_hashes"):  # a review of flown cuts alone has no points
        raise InputError.single(out, "not a flighttest run directory: no point records in points/*.json "
                                "and no flown cuts in its manifest")
    records = [read_record(path) for path in files]
    from .flight_records import check_flight_records

    check_flight_records(out, manifest)
    order = {point_id: i for i, point_id in enumerate(manifest.get("input_hashes") or {})}
    if order:  # exactly the campaign's points: a point removed before a --resume is not shown
        records = [r for r in records if r["point_id"] in order]
    records.sort(key=lambda r: (order.get(r["point_id"], len(order)), r["point_id"]))
    return records, manifest
