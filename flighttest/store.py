"""The run directory: per-point records written atomically, the results table and the manifest.

Layout (``docs/contracts.md``)::

    OUT/
      points/<point_id>.json        one record per finished point, written atomically
      histories/<point_id>.parquet  governing engine-failure run of each vmcg point
      rerun/part-<session>-<batch>.ftpart  time histories of each batch, logged into timehistories.rrd
      results.csv, results.parquet  one row per point, sorted by point_id, deterministic
      manifest.json                 command line, hashes, versions, timings
      campaign.yaml, aircraft.yaml  copies of the inputs as run

Every file is written to a temporary name in its folder and moved into place with
:func:`os.replace`, so a reader (or a run killed at any moment) sees either the whole file or none.
A point's history is written before its record: a record on disk means the point is complete.
This protects against a killed process, not against a power cut (no fsync).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import pandas as pd

from .errors import InputError
from .units import from_si

__all__ = ["RunDirectory", "RESULT_COLUMNS", "atomic_write", "results_frame", "jsonable"]

MANIFEST = "manifest.json"

#: Columns of results.csv / results.parquet, in order (DESIGN.md "results columns").
#: SI with the unit in the name; angles in degrees, CG in % MAC, airspeeds also in knots.
RESULT_COLUMNS: tuple[str, ...] = (
    "point_id", "label", "kind", "status",
    # conditions
    "weight_kg", "cg_mac_percent", "altitude_m", "delta_isa_K", "temperature_K", "failed_engine_requested",
    "t_pd_s", "wind_speed_mps", "wind_from_deg", "rolling_friction", "nose_wheel", "rotation_speed_mps",
    "deviation_limit_m", "deviation_at", "bank_deg", "thrust_N",
    # vmcg (CAS)
    "vmcg_mps", "vmcg_kt", "vmcg_balance_mps", "vmcg_balance_kt", "beta_k_balance_deg", "d_max_m",
    "d_max_main_gear_m", "window_low_mps", "window_high_mps", "failed_engine",
    # vmca (TAS unless named cas)
    "vmca_mps", "vmca_kt", "vmca_cas_mps", "vmca_cas_kt", "branch", "beta_deg", "rudder_deg", "aileron_deg",
    "vstall_mps", "vstall_kt", "vmca_to_vstall", "meets_113_vsr", "asymmetric_thrust_N",
    # why a point is not ok
    "message",
)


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


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


#: Permissions of the files written (mkstemp would make them private to the user).
_FILE_MODE = 0o666 & ~_umask()


def _temporary(path: Path) -> tuple[int, str]:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.fchmod(fd, _FILE_MODE)
    return fd, tmp


def atomic_write(path: Path, data: bytes | str) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder and :func:`os.replace`."""
    path = Path(path)
    fd, tmp = _temporary(path)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _atomic_parquet(frame: pd.DataFrame, path: Path) -> None:
    fd, tmp = _temporary(path)
    os.close(fd)
    try:
        frame.to_parquet(tmp, index=False)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class RunDirectory:
    """One run directory on disk (see the module docstring for its layout)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        self.points = self.path / "points"
        self.histories = self.path / "histories"
        self.rerun = self.path / "rerun"

    @classmethod
    def prepare(cls, path: str | Path, *, force: bool = False, resume: bool = False) -> "RunDirectory":
        """Create the run directory, refusing to overwrite one without ``force`` or ``resume``.

        ``force`` deletes an existing run directory (one with a manifest) or an empty folder; it
        never deletes a folder that is not a run directory. ``resume`` keeps what is there.

        Raises
        ------
        flighttest.errors.InputError
            If the folder exists and neither flag allows using it.
        """
        run = cls(path)
        p = run.path
        if p.exists() and not p.is_dir():
            raise InputError.single(str(p), "the output path exists and is not a folder")
        if p.is_dir() and any(p.iterdir()):
            if resume:
                pass
            elif force:
                if not (p / MANIFEST).is_file():
                    raise InputError.single(
                        str(p), "--force deletes run directories only, and this folder has no manifest.json; "
                        "choose another output folder")
                shutil.rmtree(p)
            else:
                raise InputError.single(
                    str(p), "the output folder exists; use --resume to continue that run, --force to replace it, "
                    "or choose another folder")
        for folder in (run.points, run.histories, run.rerun):
            folder.mkdir(parents=True, exist_ok=True)
        run.remove_partial_files()
        return run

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
        """Store one finished point: its history (if any) first, then its record."""
        if history is not None:
            _atomic_parquet(history, self.history_path(record["point_id"]))
        text = json.dumps(jsonable(record), indent=1, allow_nan=False) + "\n"
        atomic_write(self.point_path(record["point_id"]), text)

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
        atomic_write(self.path / "results.csv", frame.to_csv(index=False, lineterminator="\n"))
        _atomic_parquet(frame, self.path / "results.parquet")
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


def _kt(x: float | None) -> float | None:
    return None if x is None else from_si(x, "kt")


def _deg(x: float | None) -> float | None:
    return None if x is None else math.degrees(x)


def result_row(record: dict) -> dict:
    """One results-table row from a point record (``docs/contracts.md``)."""
    row = {"point_id": record["point_id"], "label": record.get("label"), "kind": record["kind"],
           "status": record["status"]}
    row.update(record.get("conditions") or {})
    vmcg, balance, vmca = record.get("vmcg"), record.get("balance"), record.get("vmca")
    message = record.get("error")
    if vmcg:
        governing = vmcg.get("governing") or {}
        window = vmcg.get("window") or (None, None)
        row.update(
            vmcg_mps=vmcg.get("V_mcg"), vmcg_kt=_kt(vmcg.get("V_mcg")), d_max_m=vmcg.get("d_max"),
            d_max_main_gear_m=governing.get("d_max_main_gear"), window_low_mps=window[0],
            window_high_mps=window[1], failed_engine=vmcg.get("failed_engine"),
        )
        message = message or vmcg.get("reason") or None
    if balance:
        row.update(vmcg_balance_mps=balance.get("V_mcg"), vmcg_balance_kt=_kt(balance.get("V_mcg")),
                   beta_k_balance_deg=_deg(balance.get("beta_k")))
    if vmca:
        row.update(
            vmca_mps=vmca.get("V_mca_tas"), vmca_kt=_kt(vmca.get("V_mca_tas")), vmca_cas_mps=vmca.get("V_mca_cas"),
            vmca_cas_kt=_kt(vmca.get("V_mca_cas")), branch=vmca.get("branch"), beta_deg=_deg(vmca.get("beta")),
            rudder_deg=_deg(vmca.get("delta_r")), aileron_deg=_deg(vmca.get("delta_a")),
            vstall_mps=vmca.get("V_stall_tas"), vstall_kt=_kt(vmca.get("V_stall_tas")),
            vmca_to_vstall=vmca.get("ratio_to_stall"), meets_113_vsr=vmca.get("meets_113_vsr"),
            asymmetric_thrust_N=vmca.get("thrust"), failed_engine=vmca.get("failed_engine"),
        )
        message = message or vmca.get("reason") or None
    row["message"] = message
    return row


_TEXT_COLUMNS = {"point_id", "label", "kind", "status", "failed_engine_requested", "nose_wheel", "deviation_at",
                 "failed_engine", "branch", "message"}


def results_frame(records: Iterable[dict]) -> pd.DataFrame:
    """The results table: one row per record, :data:`RESULT_COLUMNS`, sorted by point_id.

    Numeric columns are float64 (NaN where a column does not apply to a point's kind), text
    columns are strings or None, ``meets_113_vsr`` is a nullable boolean: the same records always
    give the same bytes.
    """
    rows = sorted((result_row(r) for r in records), key=lambda row: row["point_id"])
    frame = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    for column in RESULT_COLUMNS:
        if column == "meets_113_vsr":
            frame[column] = frame[column].astype("boolean")
        elif column in _TEXT_COLUMNS:
            frame[column] = frame[column].astype(object).where(frame[column].notna(), None)
        else:
            frame[column] = pd.to_numeric(frame[column], errors="coerce").astype("float64")
    return frame
