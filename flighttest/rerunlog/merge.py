"""The merge: a run's point records and part files logged into ``OUT/timehistories.rrd`` with its blueprint."""

from __future__ import annotations

import json
import math
import os
from collections.abc import Mapping
from pathlib import Path

import pandas as pd
import rerun as rr

from ..aircraft import load_aircraft
from ..core.results import (
    AirEngineFailureRun,
    AirRunSummary,
    AirTimeHistory,
    EngineFailureRun,
    RunSummary,
    TimeHistory,
    VmcaDynamicResult,
    VmcaResult,
    VmcgResult,
)
from .blueprint import default_blueprint
from .encoding import Batch, Sink
from .flights_log import log_flights
from .parts import read_part
from .signals import point_path
from .vmca_dynamic_log import log_vmca_dynamic
from .vmca_log import log_vmca, vmca_group
from .vmcg_log import log_vmcg
from .vmcl_log import log_vmcl

#: Rerun application id of every flighttest recording.
APPLICATION_ID = "flighttest"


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


def _vmca_dynamic_result(stored: dict, histories: Mapping[str, AirTimeHistory]) -> VmcaDynamicResult:
    """A point's VmcaDynamicResult from its record (``vmca_dynamic``) and the histories of its part."""
    runs = tuple(AirEngineFailureRun(AirRunSummary(**summary), histories.get(str(k)))
                 for k, summary in enumerate(stored["runs"]))
    governing = None
    if stored["governing"] is not None:
        summary = AirRunSummary(**stored["governing"])
        governing = (AirEngineFailureRun(summary, histories["governing"]) if "governing" in histories else
                     next((run for run in runs if run.summary == summary), AirEngineFailureRun(summary)))
    values = {k: v for k, v in stored.items() if k not in ("runs", "governing", "below_stall")}
    return VmcaDynamicResult(**values, runs=runs, governing=governing)


def _log_failed(sink: Sink, record: dict) -> None:
    text = (f"## {record['point_id']} — {record.get('kind', '')} — {record.get('label', '')}\n\n"
            f"**{record.get('status', 'error')}**: {record.get('error') or 'no result'}")
    static = Batch()
    static.text_document(f"{point_path(record['point_id'])}/summary", text)
    static.send(sink)


def merge_parts(out_dir: str | Path, run_id: str) -> Path:
    """Write ``OUT/timehistories.rrd``: every point of the run, its V_MCA sweeps and the blueprint, active
    and default (also written alone, ``OUT/timehistories.rbl``, to load again after changing the layout).

    The point records ``OUT/points/<point_id>.json`` say what goes in: each V_MCG record names the
    part that holds its runs' histories (``rerun_part``), so a point computed again on
    ``--resume`` is taken from its new part only, and a part no record names is left out; so does each
    V_MCA record with a simulated V_MCA (its search's runs, as a V_MCG point's). Every V_MCA point is
    also logged from its record in a sweep over weight per set of other conditions, each V_MCL point
    from its record and its roll run (``OUT/histories/<point_id>.parquet``), and failed points
    as their summary. The aircraft (``OUT/aircraft.yaml``, if there) draws the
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
            groups.setdefault(vmca_group(record)[0], []).append((record, VmcaResult(**record["vmca"])))
    aircraft_file = out_dir / "aircraft.yaml"
    aircraft = load_aircraft(aircraft_file) if aircraft_file.is_file() else None
    final = out_dir / "timehistories.rrd"
    tmp = final.with_name(final.name + ".tmp")
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=run_id, send_properties=False)
    rec.save(tmp)
    sink = Sink(rec, set())
    try:
        for name in sorted(members):
            part = out_dir / "rerun" / name
            histories = read_part(part, run_id, {record["point_id"] for record in members[name]})
            for record in members[name]:
                searched = record.get("vmcg") or record.get("vmca_dynamic")
                if searched:
                    if searched["runs"] and record["point_id"] not in histories:
                        raise ValueError(f"{part}: holds no log of point {record['point_id']}, "
                                         "which its record says it does")
                    if record.get("vmcg"):
                        log_vmcg(sink, record, _vmcg_result(searched, histories.get(record["point_id"], {})), aircraft)
                    else:
                        result = _vmca_dynamic_result(searched, histories.get(record["point_id"], {}))
                        log_vmca_dynamic(sink, record, result, aircraft)
                else:
                    _log_failed(sink, record)
        for record in records:  # V_MCL: the roll run its record's history file keeps
            if record.get("vmcl"):
                roll = out_dir / "histories" / f"{record['point_id']}.parquet"
                log_vmcl(sink, record, AirTimeHistory.from_frame(pd.read_parquet(roll)) if roll.is_file() else None,
                         aircraft)
        for group in sorted(groups):
            log_vmca(sink, groups[group], describe=len(groups) > 1)
        manifest = json.loads((out_dir / "manifest.json").read_text()) if (out_dir / "manifest.json").is_file() else {}
        flight_labels = log_flights(sink, out_dir, list(manifest.get("flight_hashes") or {}))
        if not sink.entities:
            empty = Batch()
            empty.text_document("/summary", "No point of this run was logged.", markdown=False)
            empty.send(sink)
        labels = {point_path(r["point_id"]): r.get("label") or r["point_id"] for r in records} | flight_labels
        blueprint = default_blueprint(sink.entities, labels, sink.spans)
        # active as well as default: the web viewer streams the file and has made a layout of its own from
        # the data by the time the blueprint (last in the file) arrives, and keeps that one unless told to
        # activate this; the native viewer (rerun 0.41) loads the file through its Viewer catalog, which
        # keeps the last default blueprint of a recording
        rec.send_blueprint(blueprint, make_active=True, make_default=True)
        # and as a file of its own, the layout to load again in a viewer after changing it
        layout = out_dir / "timehistories.rbl"
        layout_tmp = layout.with_name(layout.name + ".tmp")
        blueprint.save(APPLICATION_ID, str(layout_tmp))
    except BaseException:
        rec.disconnect()
        tmp.unlink(missing_ok=True)
        (out_dir / "timehistories.rbl.tmp").unlink(missing_ok=True)
        raise
    rec.flush()
    rec.disconnect()
    os.replace(tmp, final)
    os.replace(layout_tmp, layout)
    return final
