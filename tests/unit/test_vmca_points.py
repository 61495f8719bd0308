"""A V_MCA point through the runner: both readings (static balance, simulated V_MCA), their statuses, the
results columns and the batching; points of an aircraft without the simulated V_MCA's data as before."""

from __future__ import annotations

import dataclasses
import io
import json
import math
from pathlib import Path

import pytest

from flighttest import load_aircraft
from flighttest.air import find_vmca_dynamic, vmca
from flighttest.campaign import load_campaign
from flighttest.report import vmcl_chapter
from flighttest.rundir.columns import RESULT_COLUMNS, result_row
from flighttest.rundir.files import jsonable
from flighttest.rundir.store import read_record
from flighttest.runner import compiled, make_batches
from flighttest.runner.batches import point_record
from flighttest.runner.evaluate import evaluate_point
from flighttest.units import KNOT

ROOT = Path(__file__).resolve().parents[2]
TWIN = ROOT / "campaigns" / "aircraft" / "twinjet-example.yaml"
B747 = ROOT / "campaigns" / "aircraft" / "b747-100.yaml"


def points(tmp_path: Path, aircraft: Path, weights: str, t_pd: str = "[1 s]", extra: str = ""):
    path = tmp_path / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {aircraft}\n"
                    f"defaults: {{failed_engine: critical{extra}}}\n"
                    f"matrices:\n  - {{kind: vmca, weight: {weights}, t_pd: {t_pd}}}\n")
    return load_campaign(path)


@pytest.fixture(scope="module")
def twin_points(tmp_path_factory):
    c = points(tmp_path_factory.mktemp("twin"), TWIN, "[65 t]", "[1 s, 3 s]", ", configuration: flaps_5")
    return c.aircraft, c.points


@pytest.fixture(scope="module")
def evaluated(twin_points):
    aircraft, pts = twin_points
    return [(p, evaluate_point(aircraft, p)) for p in pts]


def test_a_vmca_point_gives_the_balance_and_the_simulated_vmca(evaluated):
    point, ev = evaluated[0]  # 65 t, t_pd 1 s
    assert ev.status == "ok" and ev.vmca.status == "ok" and ev.vmca_dynamic.status == "ok"
    assert ev.vmca_dynamic.t_pd == 1.0 == point.conditions.t_pd
    # the same as the physics called directly at the point's conditions
    twin = load_aircraft(TWIN)
    static = vmca(twin, point.conditions)
    direct = find_vmca_dynamic(twin, point.conditions, static=static)
    assert ev.vmca_dynamic.V_mca_dynamic == direct.V_mca_dynamic
    assert ev.vmca_dynamic.V_mca_static == static.V_mca_cas and ev.vmca_dynamic.static_bank == static.bank
    assert ev.vmca_dynamic.V_mca_dynamic > static.V_mca_cas  # a sudden failure needs more speed than the balance


def test_the_record_and_the_columns_carry_both(evaluated):
    point, ev = evaluated[0]
    record = point_record(point, ev)
    d = record["vmca_dynamic"]
    assert d["V_mca_dynamic"] == ev.vmca_dynamic.V_mca_dynamic and d["runs"] and d["governing"]["outcome"] == "recovered"
    row = result_row(record)
    assert row["vmca_dynamic_cas_mps"] == d["V_mca_dynamic"]
    assert row["vmca_dynamic_kt"] == pytest.approx(d["V_mca_dynamic"] / KNOT, abs=1e-9)
    assert row["vmca_dynamic_status"] == "ok"
    assert row["vmca_dynamic_heading_change_deg"] == pytest.approx(math.degrees(d["heading_change"]))
    assert row["vmca_dynamic_peak_bank_deg"] == pytest.approx(math.degrees(d["peak_bank"]))
    assert row["vmca_dynamic_peak_pedal_force_N"] == d["peak_pedal_force"] > 0.0  # the twin has pedal-force data
    assert row["vmca_bank_deg"] == pytest.approx(5.0)  # the campaign's bank (5 deg by default) is the static one's
    assert row["vmca_dynamic_below_stall"] == (d["V_mca_dynamic"] < d["V_stall_cas"])
    assert list(RESULT_COLUMNS).index("vmca_bank_deg") > list(RESULT_COLUMNS).index("asymmetric_thrust_N")
    assert RESULT_COLUMNS[-1] == "message"


def test_a_simulated_vmca_above_the_first_top_is_found(evaluated):
    # 50 t, t_pd 3 s: the failure is not recovered at the first top (25 m/s above the stall speed, 81.7 m/s CAS),
    # and is from 82.5 m/s: the top is raised instead of calling the point not demonstrable
    point, _ = evaluated[1]
    light = dataclasses.replace(point, conditions=dataclasses.replace(point.conditions, mass=50e3))
    d = evaluate_point(load_aircraft(TWIN), light).vmca_dynamic
    first_top = max(d.V_mca_static, d.V_stall_cas) + 25.0
    assert d.status == "ok" and d.runs[0].summary.V_cas == pytest.approx(first_top)
    assert d.runs[0].summary.outcome != "recovered"
    assert first_top < d.V_mca_dynamic == pytest.approx(82.49, abs=0.1)


def test_a_simulated_vmca_not_demonstrable_makes_the_point_not_demonstrable(evaluated):
    point, ev = evaluated[1]  # 65 t, t_pd 3 s: demonstrable; with a 2 deg heading limit not at any speed searched
    assert ev.status == "ok"
    strict = dataclasses.replace(point, conditions=dataclasses.replace(point.conditions, heading_limit=math.radians(2.0)))
    ev = evaluate_point(load_aircraft(TWIN), strict)
    assert ev.vmca.status == "ok" and ev.vmca_dynamic.status == "not_demonstrable"
    assert ev.status == "not_demonstrable"
    row = result_row(point_record(strict, ev))
    assert row["vmca_dynamic_kt"] is None and row["vmca_cas_kt"] is not None
    assert row["message"].startswith("simulated V_MCA: the failure is not recovered at the highest speed searched")


def test_a_balance_beyond_the_data_is_not_a_quiet_ok(twin_points):
    aircraft, pts = twin_points
    air = aircraft.aerodynamics.air.model_copy(update={"sideslip_limit": math.radians(2.0)})
    narrow = aircraft.model_copy(update={"aerodynamics": aircraft.aerodynamics.model_copy(update={"air": air})})
    assert narrow.configured("flaps_5").aerodynamics.air.sideslip_limit == math.radians(2.0)
    # the free bank takes a bank whose balance is within the data where one exists ...
    free = evaluate_point(narrow, pts[0]).vmca
    assert free.status == "ok" and abs(free.beta) <= math.radians(2.0) + 1e-9 and free.bank < math.radians(5.0)
    # ... at 5 deg the balance needs more sideslip than the data covers
    at_5 = dataclasses.replace(pts[0], conditions=dataclasses.replace(pts[0].conditions, bank=math.radians(5.0)))
    ev = evaluate_point(narrow, at_5)
    assert ev.vmca.status == "beyond_data" and ev.status == "not_demonstrable"
    row = result_row(point_record(at_5, ev))
    assert row["message"].startswith("static balance: the balance needs") and "beyond" in row["message"]


def test_a_balance_beyond_the_data_alone_is_not_ok(tmp_path):
    c = points(tmp_path, B747, "[500000 lb]", extra=", bank: 5 deg")
    air = c.aircraft.aerodynamics.air.model_copy(update={"sideslip_limit": math.radians(1.0)})
    narrow = c.aircraft.model_copy(update={"aerodynamics": c.aircraft.aerodynamics.model_copy(update={"air": air})})
    ev = evaluate_point(narrow, c.points[0])
    assert ev.vmca.status == "beyond_data" and ev.vmca_dynamic is None and ev.status == "not_demonstrable"
    row = result_row(point_record(c.points[0], ev))
    assert row["vmca_cas_kt"] is not None and "beyond" in row["message"]  # the values, and why they are not vouched for


def test_without_the_dynamic_data_a_point_is_the_balance_alone(tmp_path):
    c = points(tmp_path, B747, "[500000 lb]", extra=", bank: 5 deg")
    assert c.aircraft.missing_for("vmca_dynamic")
    ev = evaluate_point(c.aircraft, c.points[0])
    assert ev.vmca_dynamic is None and ev.result is ev.vmca
    row = result_row(point_record(c.points[0], ev))
    assert all(row[name] is None for name in RESULT_COLUMNS if name.startswith("vmca_dynamic"))
    assert row["message"] is None and row["vmca_bank_deg"] == pytest.approx(5.0)


def test_simulated_vmca_points_batch_as_vmcg_points(twin_points, tmp_path):
    aircraft, _ = twin_points
    many = points(tmp_path, TWIN, "{start: 50 t, stop: 79 t, step: 1 t}", extra=", configuration: flaps_5").points
    assert max(map(len, make_batches(many, workers=1))) == 30 // 8 + 1  # static: ceil(30 / 8 batches)
    assert max(map(len, make_batches(many * 10, workers=1, aircraft=aircraft))) == 8  # MAX_BATCH vmca_dynamic
    static = points(tmp_path, B747, "{start: 400000 lb, stop: 598000 lb, step: 2000 lb}", extra=", bank: 5 deg")
    assert make_batches(static.points, 2) == make_batches(static.points, 2, aircraft=static.aircraft)


def test_the_air_model_is_warmed_once_per_process(twin_points, monkeypatch):
    aircraft, pts = twin_points
    monkeypatch.setitem(compiled._WARM, "air", False)
    assert compiled.warm_air_model(aircraft, pts) > 0.0 and compiled._WARM["air"]
    assert compiled.warm_air_model(aircraft, pts) == 0.0  # the second batch of the process does nothing


def test_a_cold_cache_is_compiled_before_the_workers_and_said_so(twin_points, tmp_path, monkeypatch):
    """Each model a campaign needs is compiled in the parent when its cache is cold, with a line before and
    after; a warm cache prints nothing; a model no point needs is not compiled."""
    aircraft, pts = twin_points
    import flighttest.air.dynamic as dynamic
    import flighttest.ground as ground

    vmcg = load_campaign(_write(tmp_path / "g.yaml", TWIN, "vmcg")).points
    assert compiled._warm_ground_model(aircraft, vmcg) > 0.0 and compiled._warm_ground_model(aircraft, pts) == 0.0
    warmed = []
    monkeypatch.setattr(compiled, "_warm_ground_model", lambda a, p: warmed.append("ground") or 1.0)
    monkeypatch.setitem(compiled._WARM, "air", False)
    for cold in (dynamic, ground):
        monkeypatch.setattr(cold, "is_compiled", lambda: False)
    stream = io.StringIO()
    compiled.compile_models(aircraft, pts, stream)  # V_MCA points: the air model only
    assert "compiling the simulated V_MCA's air model" in stream.getvalue() and "compiled in" in stream.getvalue()
    assert "ground model" not in stream.getvalue() and warmed == []
    stream = io.StringIO()
    compiled.compile_models(aircraft, vmcg, stream)  # V_MCG points: the ground model only
    assert "compiling the V_MCG ground model" in stream.getvalue() and "air model" not in stream.getvalue()
    assert warmed == ["ground"]
    for warm in (dynamic, ground):
        monkeypatch.setattr(warm, "is_compiled", lambda: True)
    stream = io.StringIO()
    compiled.compile_models(aircraft, [*pts, *vmcg], stream)
    assert stream.getvalue() == "" and warmed == ["ground"]


def _write(path: Path, aircraft: Path, kind: str) -> Path:
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {aircraft}\n"
                    f"points:\n  - {{kind: {kind}, weight: 65 t, t_pd: 1 s}}\n")
    return path


def test_the_compiled_cache_is_found():
    import flighttest.air.dynamic as dynamic

    import flighttest.ground as ground

    assert dynamic.is_compiled()  # filled by the tests above (the model compiled in this checkout)
    assert ground.is_compiled()


def test_a_vmcl_point_runs_the_balance_in_its_configuration_and_the_roll_check(tmp_path):
    path = tmp_path / "l.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {TWIN}\nrules: cs25\n"
                    "points:\n  - {kind: vmcl, weight: 65 t, configuration: landing, failed_engine: right}\n")
    c = load_campaign(path)
    point = c.points[0]
    assert point.kind == "vmcl" and point.point_id.startswith("vmcl-") and point.conditions.configuration == "landing"
    assert "t_pd_s" not in point.conditions_record() and "heading_limit_deg" not in point.conditions_record()
    ev = evaluate_point(c.aircraft, point)
    from flighttest.air import vmcl

    direct = vmcl(load_aircraft(TWIN), point.conditions)
    assert ev.status == "ok" and ev.vmcl.V_mcl == direct.V_mcl and ev.vmca is None and ev.vmca_dynamic is None
    record = point_record(point, ev)
    row = result_row(record)
    assert row["vmcl_cas_mps"] == direct.V_mcl and row["vmcl_kt"] == pytest.approx(direct.V_mcl / KNOT)
    assert row["vmcl_static_kt"] == pytest.approx(direct.static.V_mca_cas / KNOT)
    assert row["vmcl_time_to_roll_20_s"] == direct.time_to_roll_20 <= 5.0
    assert row["vmcl_roll_limited"] is direct.roll_limited and row["failed_engine"] == "right"
    assert row["vmca_cas_kt"] is None and ev.history_frame() is not None  # the roll run at V_MCL
    assert ev.result is ev.vmcl  # not logged to Rerun (batches leave V_MCL out of the parts)
    stored = tmp_path / f"{record['point_id']}.json"  # points/<point_id>.json
    stored.write_text(json.dumps(jsonable(record)))
    assert read_record(stored)["vmcl"]["V_mcl"] == direct.V_mcl
    chapter = vmcl_chapter.vmcl([record])
    assert chapter["rows"][0]["vmcl_kcas"] == pytest.approx(direct.V_mcl / KNOT)
    assert chapter["rows"][0]["configuration"] == "landing"
    t_pd = tmp_path / "bad.yaml"
    t_pd.write_text(path.read_text().replace("failed_engine: right}", "failed_engine: right, t_pd: 1 s}"))
    with pytest.raises(Exception, match="t_pd"):
        load_campaign(t_pd)
