"""The report chapter "V_MCA: simulated against the balance": its data from the point records, its figure, its page."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from flighttest.campaign import load_campaign
from flighttest.report import vmca_dynamic_chapter
from flighttest.report.context import records_context
from flighttest.report.figures import to_svg
from flighttest.report.figures_vmca_dynamic import figure_vmca_dynamic
from flighttest.report.render import make_figures, render_html
from flighttest.runner.batches import point_record
from flighttest.runner.evaluate import evaluate_point
from flighttest.units import KNOT

ROOT = Path(__file__).resolve().parents[2]
TWIN = ROOT / "campaigns" / "aircraft" / "twinjet-example.yaml"


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    path = tmp_path_factory.mktemp("c") / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {TWIN}\n"
                    "defaults: {failed_engine: critical, configuration: flaps_5}\n"
                    "matrices:\n  - {kind: vmca, label: twin, weight: [50 t, 65 t], t_pd: [1 s, 3 s]}\n")
    c = load_campaign(path)
    return [point_record(p, evaluate_point(c.aircraft, p)) for p in c.points]


def test_a_row_per_point_with_both_readings_and_their_difference(records):
    chapter = vmca_dynamic_chapter.vmca_dynamic(records)
    assert [row["point_id"] for row in chapter["rows"]] == [r["point_id"] for r in records]
    for row, record in zip(chapter["rows"], records):
        static, dynamic = record["vmca"]["V_mca_cas"], record["vmca_dynamic"]["V_mca_dynamic"]
        assert row["static_kcas"] == pytest.approx(static / KNOT)
        assert row["bank_deg"] == pytest.approx(5.0)
        if dynamic is None:
            assert row["dynamic_status"] == "not_demonstrable" and row["difference_kt"] is None
            assert row["message"].startswith("simulated V_MCA:")
        else:
            assert row["difference_kt"] == pytest.approx((dynamic - static) / KNOT)
            assert row["heading_change_deg"] == pytest.approx(math.degrees(record["vmca_dynamic"]["heading_change"]))
    assert chapter["n_ok"] == sum(r["vmca_dynamic"]["status"] == "ok" for r in records) == 4


def test_a_point_not_demonstrable_has_its_row_without_a_difference(tmp_path):
    path = tmp_path / "c.yaml"  # a heading limit of 2 deg: not recovered at any speed searched
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {TWIN}\n"
                    "defaults: {failed_engine: critical, configuration: flaps_5, heading_limit: 2 deg}\n"
                    "points:\n  - {kind: vmca, weight: 65 t, t_pd: 3 s}\n")
    c = load_campaign(path)
    records = [point_record(p, evaluate_point(c.aircraft, p)) for p in c.points]
    (row,) = vmca_dynamic_chapter.vmca_dynamic(records)["rows"]
    assert row["dynamic_status"] == "not_demonstrable" and row["difference_kt"] is None
    assert row["message"].startswith("simulated V_MCA: the failure is not recovered at the highest speed searched")


def test_a_panel_per_weight_a_curve_per_delay_from_every_run(records):
    chapter = vmca_dynamic_chapter.vmca_dynamic(records)
    assert [p["title"] for p in chapter["panels"]] == ["Weight 50000 kg", "Weight 65000 kg"]
    curve = chapter["panels"][1]["curves"][0]
    runs = records[2]["vmca_dynamic"]["runs"]  # 65 t, t_pd 1 s
    assert curve["t_pd_s"] == 1.0 and len(curve["speed_kcas"]) == len(runs)
    assert curve["speed_kcas"] == sorted(curve["speed_kcas"])
    lowest = min((s for s in runs if s["outcome"] == "recovered"), key=lambda s: s["V_cas"])
    assert curve["vmca_kcas"] == pytest.approx(lowest["V_cas"] / KNOT)
    assert chapter["panels"][1]["heading_limit_deg"] == pytest.approx(20.0)
    svg = to_svg(figure_vmca_dynamic(chapter), "t")
    assert svg.startswith("<svg") and "t_pd 3 s" in svg and "20 deg, 25.149(d)" in svg


def test_none_without_a_simulated_vmca(records):
    static_only = [{**r, "vmca_dynamic": None} for r in records]
    assert vmca_dynamic_chapter.vmca_dynamic(static_only) is None
    assert vmca_dynamic_chapter.criteria(static_only) is None


def test_the_page_has_the_chapter_and_the_heading_criterion(records, tmp_path):
    context = {**records_context(records, {}, tmp_path), "uncertainty": None}
    html = render_html(context, make_figures(context))
    assert 'id="vmca-dynamic"' in html and "simulated against the balance" in html
    assert "CS/FAR 25.149(d)<br>heading" in html and "heading change ≤ 20 deg" in html
    assert "Simulated V<sub>MCA</sub>: a sudden failure with the pilot in the loop" in html
    static = {**records_context([{**r, "vmca_dynamic": None} for r in records], {}, tmp_path), "uncertainty": None}
    html = render_html(static, make_figures(static))
    assert 'id="vmca-dynamic"' not in html and "Not checked: no V<sub>MCA</sub> point" in html


def test_each_panel_title_stays_over_its_own_panel():
    """The AFM example's nine panels were titled 'Pressure altitude 0 ft, ISA deviation -25 K, OAT -10 °C' on one
    line each, wider than the panel: the titles ran into each other. They wrap at the commas."""
    curve = {"t_pd_s": 1.0, "label": "p", "speed_kcas": [90.0, 100.0, 120.0], "heading_change_deg": [20.0, 8.0, 6.0],
             "recovered": [False, True, True], "vmca_kcas": 95.0}
    panels = [{"title": f"Pressure altitude {alt:,} ft, ISA deviation {dt:d} K, OAT {oat:d} °C", "curves": [curve],
               "static_kcas": [88.0], "heading_limit_deg": 20.0}
              for alt, dt, oat in [(0, -25, -10), (0, -35, -20), (4000, -5, 2), (8000, 15, 14)] * 2 + [(0, 25, 40)]]
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = figure_vmca_dynamic({"panels": panels})
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    for ax in [a for a in fig.axes if a.get_visible() and a.get_title()]:
        title, box = ax.title.get_window_extent(renderer), ax.get_window_extent(renderer)
        assert title.x0 >= box.x0 - 2 and title.x1 <= box.x1 + 2, ax.get_title()
    assert fig.axes[0].get_title() == "Pressure altitude 0 ft,\nISA deviation -25 K,\nOAT -10 °C"
