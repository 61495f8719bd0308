"""The report's chapters as a reader gets them: tables that stay on the A4 page, one section per
group of points, condition labels and units rather than column names, no "None" (issue 25)."""

import re

import pytest
import example_runs as ex
import report_fixtures as fx

from flighttest.report import render_report
from flighttest.report.context import build_context
from flighttest.rundir.columns import CONDITIONS

#: Room kept at the right edge of an A4 page [pt]: the page margin is wider.
_EDGE_PT = 20.0


@pytest.fixture(scope="module")
def buildup(tmp_path_factory):
    out = ex.buildup_run(tmp_path_factory.mktemp("run") / "buildup")
    return out, build_context(out)


def _text(html: str) -> str:
    """The words a reader sees: no styles, figures or tags, spaces collapsed."""
    text = re.sub(r"<style>.*?</style>|<svg.*?</svg>|<[^>]+>", " ", html, flags=re.S)
    return re.sub(r"\s+", " ", text)


def test_a_buildup_table1_names_each_points_changes_instead_of_a_column_per_condition(buildup):
    _, ctx = buildup
    table1 = ctx["table1"]
    assert table1["compact"] and table1["columns"] == [] and len(table1["rows"]) == 32
    # in the campaign's order: the build-up as written, baseline first
    assert [r["label"] for r in table1["rows"][:len(ex.BUILDUP_CHANGES)]] == list(ex.BUILDUP_CHANGES)
    rows = {r["label"]: r for r in table1["rows"]}
    assert rows["baseline"]["changes"] == []
    assert [(c["label"], c["value"]) for c in rows["ramp rudder 60 deg/s"]["changes"]] == [
        ("Rudder input", "ramp"), ("Rudder rate", 60.0)]


def test_a_buildup_matrix_has_one_section_per_group_and_the_single_changes_apart(buildup):
    _, ctx = buildup
    m = ctx["matrix"]
    # the flat rating of each flap setting: one pivot table of altitude x OAT each
    assert sorted(len(g["tables"]) for g in m["groups"]) == [1, 1]
    assert sorted([c["value"] for c in g["changes"]] for g in m["groups"]) == [[], ["flaps_15"]]
    for g in m["groups"]:
        (table,) = g["tables"]
        assert [c["key"] for c in table["row_columns"]] == ["altitude_m"] and table["column"]["key"] == "temperature_K"
    singles = {s["label"] for s in m["single"]}
    assert singles == set(ex.BUILDUP_CHANGES) - {"baseline", "flaps 15"}


def test_the_configuration_comparison_names_conditions_by_label_and_unit(buildup):
    _, ctx = buildup
    rows = ctx["configurations"]["rows"]
    texts = {tuple((c["label"], c["unit"]) for c in r["changes"]) for r in rows}
    assert (("Wind", "kt"), ("Wind from", "deg")) in texts
    assert not any(c["label"].endswith(("_m", "_K", "_s", "_mps", "_deg")) for r in rows for c in r["changes"])
    # each flap setting at the V_R of its own schedule (72 and 69 m/s) pairs in one row; a V_R set by hand is named
    assert ctx["configurations"]["configurations"] == ["flaps_5", "flaps_15"]
    by_changes = {tuple((c["label"], c["value"]) for c in r["changes"]): r["values"] for r in rows}
    assert all(by_changes[()])  # the baseline in both
    assert sum(all(v) for v in by_changes.values()) == 1 + 12  # and each cell of the flat rating
    (by_hand,) = [v for k, v in by_changes.items() if [c[0] for c in k] == ["V_R"]]
    assert by_hand[0] and by_hand[1] == ""  # flaps 5 only


@pytest.mark.slow
@pytest.mark.parametrize("make", ["huang", "matrix", "buildup", "uncertainty", "vmca_expansion"])
def test_no_none_and_no_column_names_in_a_rendered_report(tmp_path, make):
    out = {"huang": fx.huang_table1_run, "buildup": ex.buildup_run, "uncertainty": ex.uncertainty_run,
           "vmca_expansion": ex.vmca_expansion_run,
           "matrix": lambda p: fx.matrix_run(p, n_weights=3, n_cg=2, t_pds=(1.0, 2.5), n_altitudes=2)}[make](tmp_path / make)
    html = render_report(out, pdf=False)["html"].read_text(encoding="utf-8")
    text = _text(html)
    assert not re.search(r"\bNone\b", text)
    assert not re.search(r"\bby\s+and\b", text)  # a pivot heading with no row factor
    assert not re.search(r"[a-z]{2}\.[A-Z][a-z]", text)  # sentences run together by a template's trimmed line
    assert not re.search(r"\.\s+\.", text)  # the aircraft's description ended twice ("Table 1. . Each value")
    # a cell that starts with punctuation has lost its first part (25.149(c) of a campaign without V_MCA points)
    assert not re.search(r"<td>\s*[;,.]", html)
    # a list item with a heading and nothing after it (the method's pilot laws of a run without V_MCG points)
    assert not re.search(r"<li><strong>[^<]*</strong>:\s*</li>", html)
    # a campaign key quoted as code (``elevator_law: forward_stick``) names what the user writes
    prose = re.sub(r'<code>.*?</code>|<span class="mono">.*?</span>', " ", html, flags=re.S)
    names = [c.name for c in CONDITIONS if "_" in c.name]
    found = sorted({n for n in names if re.search(rf"\b{n}\b", _text(prose))})
    assert found == [], f"condition column names shown as text: {found}"


@pytest.mark.slow
def test_buildup_pdf_keeps_every_column_on_the_page(buildup):
    """Each table of the build-up fits the A4 width: no text is drawn right of the page edge, and
    Table 1's V_MCG, d_max and status columns are in the PDF text."""
    from pypdf import PdfReader

    out, ctx = buildup
    reader = PdfReader(render_report(out, pdf=True)["pdf"])
    beyond, text = [], []
    for number, page in enumerate(reader.pages, start=1):
        width = float(page.mediabox.width)

        def visit(t, cm, tm, font, size, number=number, width=width):
            x = cm[0] * tm[4] + cm[2] * tm[5] + cm[4]  # the text's start on the page [pt]
            if t.strip() and x > width - _EDGE_PT:
                beyond.append((number, round(x), t.strip()))

        text.append(page.extract_text(visitor_text=visit))
    assert beyond == [], f"text right of the page edge (page, x [pt], text): {beyond[:5]}"
    text = "\n".join(text)
    table1 = text[text.index("aircraft–pilot simulation against the balance equations"):]
    for header in ("Dynamic V", "d", "Status", "demonstrated"):
        assert header in table1
    for row in ctx["table1"]["rows"]:
        assert f"{row['dynamic_kt']:.1f}" in table1 and f"{row['d_max_m']:.2f}" in table1


def test_an_uncertainty_run_counts_its_points_and_shows_inputs_in_their_units(tmp_path):
    """A tornado bound at the base point's value (thrust scale 1.0) is the base point: the report keeps
    it (the cover read 'Test points 0', the conditions chapter was empty and the result box missing)."""
    out = ex.uncertainty_run(tmp_path / "u")
    ctx = build_context(out)
    assert ctx["cover"]["n_points"] == 1 and ctx["conditions"]["vmcg"]["n_points"] == 1
    assert ctx["cover"]["governing"]["vmcg_mps"] == 50.0
    (u,) = ctx["uncertainty"]
    assert u["n_points"] == 20 + 5  # the samples and five bounds: the sixth is the base point
    inputs = {i["key"]: i for i in u["inputs"]}
    assert inputs["crosswind"]["unit"] == "kt"
    assert inputs["crosswind"]["low"] == pytest.approx(-8.0) and inputs["crosswind"]["sd"] == pytest.approx(3.0)
    assert inputs["t_pd"]["unit"] == "s" and inputs["t_pd"]["high"] == 1.4 and inputs["thrust_scale"]["unit"] == ""


@pytest.mark.slow
def test_the_uncertainty_cover_headlines_the_p95(tmp_path):
    out = ex.uncertainty_run(tmp_path / "u")
    p95 = build_context(out)["uncertainty"][0]["bases"][0]["summary"]["vmcg_p95_kt"]
    html = render_report(out, pdf=False)["html"].read_text(encoding="utf-8")
    cover = _text(html[:html.index('id="requirements"')])
    assert "Test points 1 (1 V MCG , 0 V MCA ) — 1 ok; and 25 uncertainty samples and bounds" in cover
    assert f"P95 {p95:.1f} KCAS" in cover and "Governing V MCG 50.0 m/s" in cover
    table = _text(html[html.index("<th>Input</th>"):])
    assert "crosswind kt normal -8 8 mean 0, sd 3" in table


def test_vmca_points_of_one_weight_each_share_one_table(tmp_path):
    """A flight-manual expansion's V_MCA points (one weight per altitude and OAT) gave about 40
    near-empty sweep sections before the flight-manual table; they are one table now."""
    ctx = build_context(ex.vmca_expansion_run(tmp_path / "x"))
    (sweep,) = ctx["vmca"]  # the six weights at sea level
    assert len(sweep["rows"]) == 6
    points = ctx["vmca_points"]
    assert len(points["rows"]) == 20 and not points["compact"]
    assert [c["key"] for c in points["columns"]] == ["altitude_m", "delta_isa_K", "temperature_K"]
    assert all(r["vmca_kcas"] is not None for r in points["rows"])
    assert [r["conditions"][0] for r in points["rows"][:5]] == [pytest.approx(2000.0)] * 5  # ordered by altitude


@pytest.mark.slow
def test_the_vmca_chapter_of_an_expansion_has_one_section_per_group(tmp_path):
    html = render_report(ex.vmca_expansion_run(tmp_path / "x"), pdf=False)["html"].read_text(encoding="utf-8")
    chapter = html[html.index('id="vmca"'):]
    chapter = chapter[:chapter.index("</section>")]
    assert chapter.count("<figure") == 1 and chapter.count("<h3>") == 3  # branches, by weight, one weight each
    assert "20 points" in _text(chapter)


def test_a_pivot_over_t_pd_keeps_one_temperature():
    """OAT and ISA deviation follow from each other and the altitude: with t_pd the column, the
    tables are split by the one with fewer values (OAT here: 2 against 4), not by both."""
    from flighttest.report.matrix_chapter import _pivot_layout

    group = [{"conditions": {"t_pd_s": t_pd, "altitude_m": alt, "temperature_K": oat,
                             "delta_isa_K": oat - (288.15 - 0.0065 * alt)}}
             for t_pd in (1.0, 2.0) for alt in (0.0, 1000.0) for oat in (260.0, 300.0)]
    assert _pivot_layout(group, ["t_pd_s", "altitude_m", "delta_isa_K", "temperature_K"]) == (
        "t_pd_s", ["altitude_m"], ["temperature_K"])


def test_the_cover_headlines_the_higher_of_prediction_and_flight_test():
    """Issue 25: the flight review's cover headlined the predicted 103.9 KCAS while the flight test's
    V_MCG, corrected, was 105.1 KCAS (106.5 as measured, at the as-flown conditions)."""
    from flighttest.report.cover_chapter import governing_result
    from flighttest.units import KNOT

    flights = {"groups": [{"group": "day 1", "corrected": {"vmcg_mps": 105.1 * KNOT},
                           "measured": {"vmcg_mps": 106.5 * KNOT}}]}
    top = governing_result(103.9 * KNOT, "baseline", flights)
    assert (top["kind"], top["where"], top["n_compared"]) == ("corrected", "day 1", 2)
    assert top["vmcg_kt"] == pytest.approx(105.1)
    kinds = {c["kind"]: (c["governs"], c["is_governing"]) for c in top["candidates"]}
    assert kinds == {"predicted": (True, False), "corrected": (True, True), "measured": (False, False)}
    alone = governing_result(103.9 * KNOT, "baseline", None)
    assert (alone["kind"], alone["n_compared"]) == ("predicted", 1)
    assert governing_result(None, None, {"groups": [{"group": "g", "corrected": {}, "measured": {"vmcg_mps": 50.0}}]})[
        "kind"] == "measured_only"


@pytest.mark.slow
def test_the_cover_states_the_governing_vmca_and_the_points_not_demonstrable(tmp_path):
    """The V_MCA example's cover had no result box; Table 1's did not say that t_pd 2.5 s is not demonstrable."""
    html = render_report(fx.huang_table1_run(tmp_path / "huang"), pdf=False)["html"].read_text(encoding="utf-8")
    cover = _text(html[:html.index('id="requirements"')])
    assert re.search(r"Result\. Governing V MCA \d+\.\d m/s = \d+\.\d KCAS : the static balance, point “W = ", cover)
    assert "V 2 may not be lower than 1.10 times this value" in cover
    assert "simulated sudden failure taken whichever" not in cover  # the fixture's V_MCA points have no simulation
    assert "Not demonstrable. The governing values above are no bound for the conditions of 1 point(s)" in cover
    assert "V MCG point “" in cover and "2.5 s”: " in cover


@pytest.mark.slow
def test_an_aircraft_description_ending_in_a_full_stop_is_ended_once(tmp_path):
    """Every example aircraft's description ends with a full stop: the aircraft chapter read 'its Table 1. . Each value'."""
    out = fx.huang_table1_run(tmp_path / "huang")
    stored = out / "aircraft.yaml"
    stored.write_text(re.sub(r"\ndescription: [^\n]*", "\ndescription: Calibrated to Table 1.", stored.read_text(), count=1))
    text = _text(render_report(out, pdf=False)["html"].read_text(encoding="utf-8"))
    assert "— Calibrated to Table 1. Each value as given" in text


@pytest.mark.slow
def test_a_pilot_law_of_one_point_is_counted_in_the_singular(tmp_path):
    """The assumptions chapter of the build-up read 'elevator unload_nose_wheel (37 points), fixed (1 points)'."""
    import json

    out = ex.buildup_run(tmp_path / "buildup")
    path = sorted((out / "points").glob("vmcg-*.json"))[0]
    record = json.loads(path.read_text())
    record["conditions"]["elevator_law"] = "fixed"
    path.write_text(json.dumps(record))
    text = _text(render_report(out, pdf=False)["html"].read_text(encoding="utf-8"))
    assert "fixed (1 point)" in text and not re.search(r"\b1 points\b", text)


def test_a_buildups_conditions_are_the_usual_ones_and_each_points_changes(buildup):
    """The build-up example's conditions chapter was 8 pages of 39 rows x 21 columns in 3 column groups
    (one of a single column); it lists the usual value of each varied condition once, then each point's changes."""
    _, ctx = buildup
    c = ctx["conditions"]["vmcg"]
    assert c["compact"] and len(c["columns"]) > 8 and len(c["rows"]) == 32
    usual = {u["key"]: u["value"] for u in c["usual"]}
    assert usual["rudder_input"] == "step" and usual["configuration"] == "flaps_5"
    rows = {r["label"]: r for r in c["rows"]}
    assert rows["baseline"]["changes"] == []
    assert [(x["label"], x["value"]) for x in rows["ramp rudder 60 deg/s"]["changes"]] == [
        ("Rudder input", "ramp"), ("Rudder rate", 60.0)]


@pytest.mark.slow
def test_the_buildup_conditions_chapter_is_one_table_of_changes(buildup):
    out, _ = buildup
    html = render_report(out, pdf=False)["html"].read_text(encoding="utf-8")
    chapter = html[html.index('id="conditions"'):html.index('id="table1"')]
    assert chapter.count("<table class=\"grid") == 1 and 'class="grid conditions-changes"' in chapter
    assert "Rudder input ramp; Rudder rate 60.0 deg/s" in _text(chapter)


def test_a_matrix_keeps_its_conditions_as_columns():
    """A factorial matrix (the demo's weight x CG x t_pd x altitude x OAT, 5 columns) reads best as columns:
    only a campaign whose varied conditions do not fit one table lists each point's changes."""
    from flighttest.report.conditions_chapter import condition_columns, conditions_section

    keys = ["weight_kg", "cg_mac_percent", "t_pd_s", "altitude_m", "temperature_K"]
    records = [{"point_id": f"vmcg-{i}", "label": f"p{i}", "conditions": {k: float(i + j) for j, k in enumerate(keys)}}
               for i in range(3)]
    columns, constant = condition_columns(records)
    c = conditions_section(records, columns, constant)
    assert not c["compact"] and c["usual"] == [] and sorted(x["key"] for x in c["columns"]) == sorted(keys)
    assert all(len(r["values"]) == 5 for r in c["rows"])
