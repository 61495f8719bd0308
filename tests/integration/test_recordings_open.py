"""Every kind of run's recording opens in the viewer on its own tabs (issue 25): the ``.rrd`` and its ``.rbl``
read back with rerun's own tools as the viewer reads them, and the ``.rrd`` opened in a headless viewer.

What the viewer of rerun-sdk 0.41 needs of a file (its docs, and what was seen in it): the recording's store
info first; one blueprint of the same application id, made active and default (the native viewer loads an
``.rrd`` through its Viewer catalog, which keeps the last default blueprint; the web viewer streams the file
and keeps the layout it made from the data unless the blueprint says to activate it); and the recording
alone on the command line (a ``.rbl`` beside it becomes an empty dataset of the catalog, and its page is
what the viewer showed for the 8 MB demo recording).
"""

from __future__ import annotations

import functools
import json
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest
import rerun_fixtures as fx
from rerun.chunk import RrdReader

from flighttest.campaign import load_campaign
from flighttest.cli import main, view
from flighttest.rerunlog import APPLICATION_ID, point_path
from flighttest.rerunlog.blueprint import MAX_POINT_TABS
from flighttest.runner.batches import point_record
from flighttest.runner.evaluate import evaluate_point
from flighttest.rundir.store import RunDirectory

ROOT = Path(__file__).resolve().parents[2]
TWIN = ROOT / "campaigns" / "aircraft" / "twinjet-example.yaml"
RERUN = str(Path(sys.executable).parent / "rerun")

_STORE = re.compile(r'StoreInfo \{\s*store_id: StoreId\(\s*(Recording|Blueprint),\s*"([^"]*)",\s*"([^"]*)"')
_ACTIVATION = re.compile(r'BlueprintActivationCommand\(StoreId\(Blueprint, "([^"]*)", "([^"]*)"\), '
                         r'make_active: (true|false), make_default: (true|false)\)')


@functools.cache
def _air_point(kind: str, out: Path):
    """(record, result, history frame) of one point of the example twin: a simulated V_MCA (``vmca``) or a
    V_MCL (``vmcl``), evaluated once for every recording that holds it."""
    out.mkdir(parents=True, exist_ok=True)
    point = {"vmca": "{kind: vmca, label: air 65 t, weight: 65 t, t_pd: 1 s, configuration: flaps_5}",
             "vmcl": "{kind: vmcl, label: landing 65 t, weight: 65 t, configuration: landing}"}[kind]
    path = out / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {TWIN}\n"
                    f"defaults: {{failed_engine: critical}}\npoints:\n  - {point}\n")
    campaign = load_campaign(path)
    evaluation = evaluate_point(campaign.aircraft, campaign.points[0], keep_histories=True)
    return point_record(campaign.points[0], evaluation), evaluation


def _air_run(out: Path, kind: str, tmp: Path) -> Path:
    """A run of one point of the example twin: a simulated V_MCA (``vmca``) or a V_MCL (``vmcl``)."""
    record, evaluation = _air_point(kind, tmp)
    run = out / "run"
    if kind == "vmcl":  # a V_MCL point is logged from its record and its history file, not from a part
        for folder in ("points", "histories"):
            (run / folder).mkdir(parents=True)
        RunDirectory(run).write_point(record, evaluation.history_frame())
        return fx.write_run(run, [], aircraft=TWIN)
    return fx.write_run(run, [(record, evaluation.result)], aircraft=TWIN)


@pytest.fixture(scope="module", params=["ground", "air", "landing", "afm", "uncertainty",
                                        pytest.param("flights", marks=pytest.mark.slow)])
def recording(request, tmp_path_factory):
    """(.rrd, run id) of a run of each kind: V_MCG searches with V_MCA sweeps and a point not demonstrable
    (as Table 1 and the demo matrix), a simulated V_MCA, a V_MCL, a flight-manual expansion (V_MCG points,
    V_MCA sweeps and simulated V_MCA in one run, as twinjet-afm.yaml), an uncertainty run (more V_MCG points
    than the viewer has tabs for, as twinjet-uncertainty.yaml's 411), and the flown cuts with their build-up
    (``flighttest run`` on campaigns/flight-review-example.yaml, about 2 min)."""
    tmp = tmp_path_factory.mktemp(request.param)
    points = tmp_path_factory.getbasetemp() / "air-points"
    if request.param == "ground":
        return fx.write_run(tmp, fx.campaign_items()), "run-1"
    if request.param == "afm":
        record, evaluation = _air_point("vmca", points)
        return fx.write_run(tmp, fx.campaign_items() + [(record, evaluation.result)], aircraft=TWIN), "run-1"
    if request.param == "uncertainty":
        samples = [(fx.vmcg_record(f"s{i:03d}", t_pd=1.0 + 0.01 * i), fx.vmcg_result()) for i in range(MAX_POINT_TABS + 6)]
        return fx.write_run(tmp, samples), "run-1"
    if request.param == "flights":
        out = tmp / "run"
        assert main(["run", str(ROOT / "campaigns" / "flight-review-example.yaml"), "-o", str(out), "--jobs", "1",
                     "--no-pdf"]) == 0
        rrd = out / "timehistories.rrd"
        return rrd, json.loads((out / "manifest.json").read_text())["run_id"]
    return _air_run(tmp, {"air": "vmca", "landing": "vmcl"}[request.param], points), "run-1"


def _messages(path: Path) -> tuple[list[tuple[str, str, str]], list[tuple[str, str, bool, bool]]]:
    """The store infos (kind, application id, store id) of a file in the order ``rerun rrd print`` reads
    them, and its blueprint activations (application id, store id, make_active, make_default)."""
    proc = subprocess.run([RERUN, "rrd", "print", str(path)], capture_output=True, text=True, check=True)
    stores = _STORE.findall(proc.stdout)
    activations = [(a, s, active == "true", default == "true") for a, s, active, default in
                   _ACTIVATION.findall(proc.stdout)]
    return stores, activations


def _first_message(path: Path) -> str:
    """The first message of a file, as ``rerun rrd print`` shows it."""
    proc = subprocess.run([RERUN, "rrd", "print", str(path)], capture_output=True, text=True, check=True)
    return next(line for line in proc.stdout.splitlines() if line and not line.startswith(("Showing", " ")))


def _views(path: Path) -> dict[str, str]:
    """Space origin of each view of the blueprint in ``path``, by the view's entity path."""
    reader = RrdReader(path)
    (blueprint,) = reader.blueprints()
    origins = {}
    for chunk in RrdReader(path).stream(store=blueprint).to_chunks():
        batch = chunk.to_record_batch()
        for name in batch.schema.names:
            if name.endswith("ViewBlueprint:space_origin"):
                origins[chunk.entity_path] = batch.column(name).to_pylist()[-1][0]
    return origins


def test_the_recording_is_read_as_the_viewer_reads_it(recording):
    rrd, run_id = recording
    assert subprocess.run([RERUN, "rrd", "verify", str(rrd)], capture_output=True).returncode == 0
    assert _first_message(rrd) == "StoreInfo {", "the recording's store info comes before any data"
    stores, activations = _messages(rrd)
    assert stores[0] == ("Recording", APPLICATION_ID, run_id), "the first store is the recording"
    assert {s for s in stores if s[0] == "Recording"} == {("Recording", APPLICATION_ID, run_id)}
    blueprints = {s for s in stores if s[0] == "Blueprint"}
    assert len(blueprints) == 1 and next(iter(blueprints))[1] == APPLICATION_ID
    (store,) = blueprints
    assert activations == [(APPLICATION_ID, store[2], True, True)], "the blueprint is made active and default"
    reader = RrdReader(rrd)
    assert [(r.kind, r.application_id, r.recording_id) for r in reader.recordings()] == \
        [("recording", APPLICATION_ID, run_id)]
    entities = set(reader.store().schema().entity_paths())
    origins = _views(rrd)
    assert origins and set(origins.values()) <= entities | {"/"}, "every view shows entities of the recording"
    tabs = {o.split("/")[2] for o in origins.values() if o.startswith("/points/")}
    assert 0 < len(tabs) <= MAX_POINT_TABS or not any(e.startswith("/points/") for e in entities)
    if rrd.parent.name.startswith("uncertainty"):  # 30 V_MCG points: the first MAX_POINT_TABS have a tab
        assert len(tabs) == MAX_POINT_TABS, tabs


def test_the_layout_file_holds_the_same_blueprint_and_no_recording(recording):
    rrd, _ = recording
    rbl = rrd.with_suffix(".rbl")
    stores, activations = _messages(rbl)
    assert stores and all(kind == "Blueprint" and app == APPLICATION_ID for kind, app, _ in stores)
    assert RrdReader(rbl).recordings() == []
    assert [(a, active, default) for a, _, active, default in activations] == [(APPLICATION_ID, True, True)]
    assert sorted(_views(rbl).values()) == sorted(_views(rrd).values())


def _time_ranges(path: Path) -> dict[str, tuple[list[str], tuple[int, int], tuple[int, int], list | None]]:
    """Of each view of the blueprint in ``path`` with a time range: its contents queries, its time axis's view
    range and its visible time range on ``sim_time`` [ns], and its scalar axis's range (None: fitted to the
    data), by view id."""
    reader = RrdReader(path)
    (blueprint,) = reader.blueprints()
    views: dict[str, dict] = {}
    for chunk in RrdReader(path).stream(store=blueprint).to_chunks():
        view, _, archetype = chunk.entity_path.rpartition("/")
        batch = chunk.to_record_batch()
        for name, key in (("ViewContents:query", "query"), ("TimeAxis:view_range", "axis"),
                          ("VisibleTimeRanges:ranges", "ranges"), ("ScalarAxis:range", "y")):
            if name in batch.schema.names:
                views.setdefault(view, {})[key] = batch.column(name).to_pylist()[-1]
    return {view: (v.get("query", []), (v["axis"][0]["start"], v["axis"][0]["end"]),
                   next((r["range"]["start"], r["range"]["end"]) for r in v["ranges"] if r["timeline"] == "sim_time"),
                   v.get("y"))
            for view, v in views.items() if "ranges" in v}


def test_each_air_tab_shows_the_time_of_its_own_runs(tmp_path_factory):
    """A V_MCL roll run of 10 s beside a simulated V_MCA's minute: each tab's time series span its own runs
    (the whole timeline squeezed the roll run into its first sixth), their scalar axes left to fit the data."""
    points = tmp_path_factory.getbasetemp() / "air-points"
    air, air_evaluation = _air_point("vmca", points)
    landing, landing_evaluation = _air_point("vmcl", points)
    run = tmp_path_factory.mktemp("mixed") / "run"
    for folder in ("points", "histories"):
        (run / folder).mkdir(parents=True)
    RunDirectory(run).write_point(landing, landing_evaluation.history_frame())
    rrd = fx.write_run(run, [(air, air_evaluation.result)], aircraft=TWIN)
    ranges = _time_ranges(rrd)
    roll = landing_evaluation.vmcl.roll_history.t
    runs = [r.history.t for r in air_evaluation.vmca_dynamic.runs if r.history is not None]
    expected = {point_path(landing["point_id"]): (roll[0], roll[-1]),
                point_path(air["point_id"]): (min(t[0] for t in runs), max(t[-1] for t in runs))}
    assert expected[point_path(air["point_id"])][1] > 4 * roll[-1], "the V_MCA search runs longer than the roll run"
    for prefix, (first, last) in expected.items():
        shown = [(axis, visible, y) for query, axis, visible, y in ranges.values()
                 if any(q.startswith(f"+ {prefix}/") for q in query)]
        assert len(shown) >= 5, (prefix, shown)  # heading, attitude, rates, controls, thrust (and pedal force)
        span = (round(first * 1e9), round(last * 1e9))
        assert all(axis == visible == span and y is None for axis, visible, y in shown), (prefix, span, shown)


def test_flighttest_view_opens_the_recording_alone(recording):
    rrd, _ = recording
    for web in (False, True):
        command = view.viewer_command(rrd, web=web)
        assert command[-1] == str(rrd) and not any(part.endswith(".rbl") for part in command)


def _spawn_headless():
    """A headless viewer of this environment, or a skip where none can start (no GPU nor lavapipe)."""
    import rerun.experimental as rre

    try:
        return rre.ViewerClient.spawn(headless=True, port=9000 + int(time.time()) % 800, hide_welcome_screen=True,
                                      executable_path=RERUN)
    except Exception as error:  # the viewer panics without a graphics adapter
        pytest.skip(f"no headless Rerun viewer here: {error}")


@pytest.mark.slow
def test_a_headless_viewer_opens_the_recording_on_its_tabs(recording):
    """The viewer itself: it opens the recording (not a catalog page) with the blueprint's views."""
    rrd, run_id = recording
    client = _spawn_headless()
    try:
        client.open(str(rrd))
        state = client.get_state()
        for _ in range(60):
            if state.active_recording is not None and len(state.views) >= len(_views(rrd)):
                break
            time.sleep(0.5)
            state = client.get_state()
        assert state.active_recording is not None and state.active_recording.endswith(run_id)
        assert state.location.startswith("about:recording"), state.location
        assert len(state.views) == len(_views(rrd)), "the views of the recording's blueprint, not a heuristic layout"
    finally:
        client.quit()
