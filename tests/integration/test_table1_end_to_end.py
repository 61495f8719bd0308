"""The main job end to end on the paper's Table 1: `flighttest run` with the report (HTML and PDF,
with an organisation's own cover page) and the Rerun log, then what a user reads from each output
(HUANG 2011, Table 1)."""

import re
from pathlib import Path

import pandas as pd
import pytest
from pypdf import PdfReader
from rerun.chunk import RrdReader

from flighttest.cli import main

ROOT = Path(__file__).resolve().parents[2]
CAMPAIGN = ROOT / "campaigns" / "huang2011-table1.yaml"
PAPER = {1.0: 34.0, 1.5: 39.8, 2.0: 50.1}  # Table 1, dynamic V_MCG [m/s]
ORG_LINE = "Test plan TP-0420, ACME Flight Test"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    base = tmp_path_factory.mktemp("e2e")
    (base / "org" / "partials").mkdir(parents=True)  # an organisation's cover; every other template shipped
    cover = (ROOT / "templates" / "partials" / "cover.html.j2").read_text(encoding="utf-8")
    assert '<p class="notice">' in cover
    (base / "org" / "partials" / "cover.html.j2").write_text(
        cover.replace('<p class="notice">', f'<p class="org">{ORG_LINE}</p>\n  <p class="notice">'), encoding="utf-8")
    out = base / "table1"
    assert main(["run", str(CAMPAIGN), "-o", str(out), "--jobs", "2", "--templates", str(base / "org")]) == 0
    return out


def test_results_reproduce_table1(run):
    results = pd.read_csv(run / "results.csv").set_index("t_pd_s")
    for t_pd, paper in PAPER.items():
        assert results.loc[t_pd, "status"] == "ok"
        assert results.loc[t_pd, "vmcg_mps"] == pytest.approx(paper, abs=0.5 if t_pd < 2 else 1.0)
    assert results.loc[2.5, "status"] == "not_demonstrable"
    assert (results["vmcg_balance_mps"] - 42.2).abs().max() < 0.5
    assert (results["beta_k_balance_deg"].abs() - 4.3).abs().max() < 0.3


def test_pdf_report_carries_the_comparison(run):
    reader = PdfReader(run / "report.pdf")
    text = "\n".join(page.extract_text() for page in reader.pages)
    assert len(reader.pages) >= 5
    for value in ("34.0", "39.9", "50.1", "42.2", "4.3", "not demonstrable", "25.149", "Against the published values", "section 7",
                  "HUANG 2011,", ORG_LINE):
        assert value in text, value
    assert re.search(r"page 1 of \d+", text)


def test_html_report_is_one_self_contained_file(run):
    html = (run / "report.html").read_text(encoding="utf-8")
    assert "HUANG 2011 Table 1" in html and f'<p class="org">{ORG_LINE}</p>' in html
    assert html.count("<svg") >= 4  # a search curve and a Fig. 6 set per point
    assert not re.search(r'(src|href)\s*=\s*"(https?:)?//', html)


def test_rerun_log_has_every_point_and_its_search(run):
    results = pd.read_csv(run / "results.csv")
    reader = RrdReader(str(run / "timehistories.rrd"))
    assert len(reader.recordings()) == 1
    entities = {chunk.entity_path for chunk in reader.store().stream().to_chunks()}
    for point_id in results["point_id"]:
        mine = [e for e in entities if e.startswith(f"/points/{point_id}/")]
        assert any("/runs/" in e and "deviation" in e for e in mine), point_id
        assert any(("/governing/" in e or "/closest/" in e) and "deviation" in e for e in mine), point_id
