"""The report context as data: values, units and statuses from a synthetic run directory."""

import json
import math

import pytest
import report_fixtures as fx

from flighttest.errors import InputError
from flighttest.report.conditions_chapter import condition_columns
from flighttest.report.context import build_context
from flighttest.report.vmcg_chapter import DETAIL_MAX, governing_points
from flighttest.rundir.columns import COLUMNS
from flighttest.rundir.store import read_run
from flighttest.units import FOOT, KNOT, POUND


@pytest.fixture(scope="module")
def context(tmp_path_factory):
    return build_context(fx.huang_table1_run(tmp_path_factory.mktemp("run") / "huang"))


def test_table1_rows_follow_t_pd_with_dynamic_balance_and_difference(context):
    rows = context["table1"]["rows"]
    assert [r["t_pd_s"] for r in rows] == [1.0, 1.5, 2.0, 2.5]
    for row, (t_pd, v) in zip(rows, fx.TABLE1.items()):
        assert row["dynamic_mps"] == v
        assert row["balance_mps"] == pytest.approx(fx.BALANCE_VMCG)
        assert row["beta_k_deg"] == pytest.approx(fx.BALANCE_BETA_K_DEG)
        if v is None:
            assert row["status"] == "not_demonstrable" and row["diff_mps"] is None and row["dynamic_kt"] is None
            assert "no controllable window" in row["status_text"]
        else:
            assert row["status"] == "ok"
            assert row["diff_mps"] == pytest.approx(v - fx.BALANCE_VMCG)
            # knots are exact conversions of the CAS in m/s (1 kt = 1852/3600 m/s)
            assert row["dynamic_kt"] == pytest.approx(v / KNOT, rel=1e-12)
            assert row["diff_kt"] == pytest.approx((v - fx.BALANCE_VMCG) / KNOT, rel=1e-9)


def test_criteria_give_limits_and_the_governing_vef(context):
    c = context["criteria"]
    assert c["deviation_limits_m"] == [9.0]
    assert c["deviation_limits_ft"][0] == pytest.approx(9.0 / FOOT)
    assert c["pedal_force_N"] == 667.0 and c["pedal_force_lbf"] == pytest.approx(149.95, abs=0.01)
    assert c["banks_deg"] == [5.0] and c["vsr_factor"] == 1.13
    assert c["vef_min_mps"] == 50.1  # 25.107(a)(1): V_EF >= the highest V_MCG


def test_cover_carries_title_aircraft_version_and_input_hashes(context):
    assert context["title"] == "HUANG 2011 Table 1 (synthetic)"
    cover = context["cover"]
    assert cover["aircraft_name"].startswith("HUANG 2011 example")
    assert cover["run_date"] == "2026-01-15"
    assert {h["name"] for h in cover["hashes"]} == {"campaign sha256", "aircraft sha256"}
    assert cover["n_vmcg"] == 4 and cover["n_vmca"] == 6
    assert cover["status_counts"] == {"not_demonstrable": 1, "ok": 9}


def test_details_for_every_point_of_a_small_campaign(context):
    details = context["details"]
    assert [d["t_pd_s"] for d in details] == [1.0, 1.5, 2.0, 2.5]
    ok = details[1]
    assert ok["vmcg_mps"] == 39.8 and ok["history_path"] and ok["window_mps"] == [39.8, 55.0]
    assert {r["outcome"] for r in ok["runs"]} == {"recovered", "exceeded", "not_parallel"}
    nd = details[3]
    assert nd["status"] == "not_demonstrable" and nd["vmcg_mps"] is None and nd["history_path"] is None


def test_vmca_branches_crossover_and_stall_check(context):
    (group,) = context["vmca"]
    assert [b["branch"] for b in group["branches"]] == ["rudder_limited", "aileron_limited"]
    x = group["crossover"]
    assert x["below_lb"] == pytest.approx(560e3) and x["above_lb"] == pytest.approx(600e3)
    # exactly the number stored in the records (flighttest.air.crossover_mass, computed by the runner)
    assert x["exact_kg"] == fx.crossover_mass_747() and x["exact_lb"] == fx.crossover_mass_747() / POUND
    rows = group["rows"]
    assert rows[0]["weight_lb"] == pytest.approx(440e3)
    assert rows[0]["vmca_ktas"] == pytest.approx(163.0)
    assert rows[0]["ratio_to_stall"] == pytest.approx(163.0 / 118.0)
    assert rows[0]["meets_113_vsr"] is False and rows[-1]["meets_113_vsr"] is True
    assert group["n_fail_113"] == sum(r["meets_113_vsr"] is False for r in rows)
    assert set(group["sweep"][0]) >= {"weight_kg", "weight_lb", "branch", "vmca_kt", "vstall_kt", "status"}


@pytest.mark.parametrize("stored", [266_000.0, None, "absent"])
def test_vmca_crossover_mass_is_read_from_the_records(tmp_path, stored):
    out = fx.huang_table1_run(tmp_path / "run")
    for path in (out / "points").glob("*.json"):
        record = json.loads(path.read_text())
        if record["kind"] == "vmca":
            if stored == "absent":
                del record["crossover_mass"]  # a run stored before the runner wrote the key
            else:
                record["crossover_mass"] = stored  # None: the branches do not cross
            path.write_text(json.dumps(record))
    (group,) = build_context(out)["vmca"]
    x = group["crossover"]
    assert x["below_lb"] == pytest.approx(560e3) and x["above_lb"] == pytest.approx(600e3)  # always shown
    expected = stored if isinstance(stored, float) else None  # what is stored, not a recomputation
    assert x["exact_kg"] == expected
    assert x["exact_lb"] == (None if expected is None else expected / POUND)


def test_aircraft_data_as_given_and_in_si(context):
    rows = {(r["section"], r["name"]): r for r in context["aircraft"]["rows"]}
    assert rows[("mass", "reference_mass")]["given"] == "54 t"
    assert rows[("mass", "reference_mass")]["si"] == 54000.0 and rows[("mass", "reference_mass")]["unit"] == "kg"
    cn = rows[("aerodynamics", "ground_run.C_n_dr")]
    assert cn["si"] == pytest.approx(-0.0022 * 180 / math.pi) and cn["unit"] == "1/rad"


def test_matrix_summaries_and_governing_points(tmp_path):
    ctx = build_context(fx.matrix_run(tmp_path / "m", n_weights=3, n_cg=2, t_pds=(1.0, 2.5), n_altitudes=2))
    m = ctx["matrix"]
    assert [f["key"] for f in m["factors"]] == ["weight_kg", "cg_mac_percent", "t_pd_s", "altitude_m"]
    (group,) = m["groups"]  # every point shares the conditions but the matrix factors
    assert not m["single"] and group["n_points"] == 24 and not group["changes"]
    assert len(group["tables"]) == 2  # one per altitude
    for table, altitude_ft in zip(group["tables"], (0.0, 300.0 / FOOT)):
        assert [(s["key"], s["value"]) for s in table["sub"]] == [("altitude_m", pytest.approx(altitude_ft))]
        assert table["column"]["key"] == "t_pd_s" and table["column"]["values"] == [1.0, 2.5]
        assert [c["key"] for c in table["row_columns"]] == ["weight_kg", "cg_mac_percent"]
        assert len(table["rows"]) == 6  # weight x CG
    # the lightest weight at t_pd 2.5 s is not demonstrable: its configuration has no V_MCG
    governing = {(g["conditions"][3], g["conditions"][2]): g for g in m["governing"]}
    assert len(governing) == 4
    assert governing[(2.5, 0.0)]["status"] == "not_demonstrable"
    g = governing[(1.0, 0.0)]
    assert g["status"] == "ok" and g["n_points"] == 6
    assert g["vmcg_mps"] == pytest.approx(round(30.0 + 0.1 * (20.0 - 25.0) - 2e-4 * (45e3 - 54e3), 1))  # lightest, aftmost CG
    assert len(ctx["details"]) <= DETAIL_MAX


def test_conditions_take_label_unit_digits_and_order_from_the_registry():
    def rec(t_pd):
        # in no registry order, with a key the registry does not know
        return {"conditions": {"my_factor": 1.25, "t_pd_s": t_pd, "altitude_m": 3048.0, "temperature_K": 268.338,
                               "weight_kg": 5e4}}

    varying, constant = condition_columns([rec(1.0), rec(2.0)])
    assert varying == [{"key": "t_pd_s", "label": "t_pd", "unit": "s", "digits": 2}]
    assert [c["key"] for c in constant] == ["weight_kg", "altitude_m", "temperature_K", "my_factor"]
    registry = {c.name: c for c in COLUMNS}
    for c in constant[:3]:
        col = registry[c["key"]]
        assert (c["label"], c["unit"], c["digits"]) == (col.label, col.display_unit, col.digits)
    assert constant[1]["value"] == pytest.approx(10_000.0) and constant[2]["value"] == pytest.approx(-4.812)
    # an unknown key: its own name, unconverted
    assert constant[3] == {"key": "my_factor", "label": "my_factor", "unit": "", "digits": 3, "value": 1.25}


def test_governing_point_is_highest_vmcg_per_configuration():
    def rec(pid, w, v, status="ok"):
        return {"point_id": pid, "status": status, "conditions": {"weight_kg": w, "t_pd_s": 1.0},
                "vmcg": {"V_mcg": v}}

    g = governing_points([rec("a", 40e3, 40.0), rec("b", 50e3, 38.0)])
    assert [v["point_id"] for v in g.values()] == ["a"]
    g = governing_points([rec("a", 40e3, 40.0), rec("b", 50e3, None, "not_demonstrable")])
    assert [v["status"] for v in g.values()] == ["not_demonstrable"]


def test_missing_or_invalid_run_directory_is_an_input_error(tmp_path):
    with pytest.raises(InputError, match="no such run directory"):
        read_run(tmp_path / "nothing")
    with pytest.raises(InputError, match="no point records"):
        read_run(tmp_path)
    (tmp_path / "points").mkdir()
    (tmp_path / "points" / "x.json").write_text("{not json")
    with pytest.raises(InputError, match="not valid JSON"):
        read_run(tmp_path)
    (tmp_path / "points" / "x.json").write_text(json.dumps({"point_id": "x"}))
    with pytest.raises(InputError, match="lacks kind, status"):
        read_run(tmp_path)


def test_a_record_whose_point_id_is_not_its_file_name_is_an_input_error(tmp_path):
    """points/<point_id>.json: a hand-edited id is not in the manifest, and the point would be left out
    of the report without a word."""
    (tmp_path / "points").mkdir()
    (tmp_path / "points" / "vmcg-41abdeb475.json").write_text(
        json.dumps({"point_id": "hand-edited", "kind": "vmcg", "status": "ok"}))
    with pytest.raises(InputError, match="the record of point 'vmcg-41abdeb475' names the point 'hand-edited'"):
        read_run(tmp_path)


def test_a_vmcg_controllable_down_to_the_floor_reads_at_or_below():
    from flighttest.report.vmcg_chapter import status_text
    from flighttest.rundir.columns import result_row

    record = fx._vmcg_record(1.0, 30.0)  # every run of the search at or above 30 m/s recovered
    record["vmcg"]["runs"] = [r for r in record["vmcg"]["runs"] if r["V_ef"] >= 30.0]
    record["vmcg"]["below_floor"] = True  # as VmcgResult.to_dict() gives for these runs
    assert status_text(record).startswith("V_MCG at or below 30.00 m/s")
    assert result_row(record)["vmcg_below_floor"] is True
    bracketed = fx._vmcg_record(1.0, 34.0)  # runs below 34 m/s exceeded the limit
    assert status_text(bracketed).startswith("demonstrated") and result_row(bracketed)["vmcg_below_floor"] is False


def test_a_not_applicable_point_is_no_failure_and_governs_nothing():
    from flighttest.report.vmcg_chapter import status_text

    ok = fx._vmcg_record(1.0, 34.0)
    na = fx._vmcg_record(1.0, None, weight_kg=40e3)
    na["status"] = na["vmcg"]["status"] = "not_applicable"
    na["vmcg"]["reason"] = "the failed engine 'centre' is on the plane of symmetry"
    na["vmcg"]["runs"], na["balance"] = [], None
    assert status_text(na).startswith("not applicable: the failed engine 'centre'")
    (top,) = governing_points([ok, na]).values()
    assert top["point_id"] == ok["point_id"] and top["n_failed"] == 0
    (alone,) = governing_points([na]).values()
    assert alone["status"] == "not_applicable"


def test_the_manifest_shows_its_timings_without_float_noise():
    """The reproducibility table printed 'runs.0.wall_s 343.55912456700025' and per-point timings to 17 digits."""
    from flighttest.report.provenance import manifest_rows

    rows = manifest_rows({"runs": [{"wall_s": 343.55912456700025, "timings_s": {"vmcg-1": 0.02907335000054445},
                                    "workers": 1}]})
    assert {r["key"]: r["value"] for r in rows} == {"runs.0.wall_s": "343.6", "runs.0.timings_s.vmcg-1": "0.02907",
                                                     "runs.0.workers": 1}


def test_the_cover_names_the_governing_vmca_and_the_points_not_demonstrable(context):
    """A V_MCA or V_MCL campaign's cover stated no result at all (twinjet-vmca.yaml), and no cover named the
    points that are not demonstrable, for which the governing value is no bound (Table 1's t_pd 2.5 s)."""
    (vmca,) = context["cover"]["governing_air"]
    statics = [fx._vmca_record(w)["vmca"]["V_mca_cas"] for w in (440e3, 500e3, 560e3, 600e3, 620e3, 640e3)]
    assert vmca["kind"] == "vmca" and vmca["v_mps"] == max(statics) and vmca["how"] == "static balance"
    assert vmca["v_kt"] == pytest.approx(max(statics) / KNOT) and vmca["n_points"] == 6 and not vmca["simulated"]
    (missing,) = context["cover"]["not_demonstrated"]
    assert missing["kind"] == "vmcg" and "2.5" in missing["where"] and missing["reason"]


def test_the_governing_vmca_is_the_higher_of_the_balance_and_the_simulated_failure():
    from flighttest.report.cover_chapter import governing_air

    def vmca(label, static, dynamic, status="ok"):
        return {"kind": "vmca", "point_id": label, "label": label, "status": status,
                "vmca": {"status": "ok", "V_mca_cas": static},
                "vmca_dynamic": {"status": status, "V_mca_dynamic": dynamic, "t_pd": 2.0}}

    records = [vmca("a", 45.0, 52.0), vmca("b", 47.0, 50.0), vmca("c", 46.0, None, "not_demonstrable"),
               {"kind": "vmcl", "point_id": "l", "label": "landing", "status": "ok", "vmcl": {"status": "ok", "V_mcl": 60.0}},
               {"kind": "vmcl", "point_id": "m", "label": "m", "status": "error", "vmcl": None}]
    a, l = governing_air(records)
    assert (a["kind"], a["v_mps"], a["where"], a["how"], a["n_points"], a["simulated"]) == \
        ("vmca", 52.0, "a", "simulated sudden failure, t_pd 2 s", 3, True)
    assert (l["kind"], l["v_mps"], l["where"], l["n_points"]) == ("vmcl", 60.0, "landing", 2)
    assert governing_air([vmca("c", None, None, "not_demonstrable")]) == []
