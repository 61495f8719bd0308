"""The report end to end: HTML and PDF from a run directory, and `flighttest report` through the CLI."""

import re
import subprocess
import sys

import pytest

import report_fixtures as fx

from flighttest.cli import main
from flighttest.report import render_report
from flighttest.units import POUND

HOSTILE = 'Campaign <script>alert("x")</script> & co'


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    out = fx.huang_table1_run(tmp_path_factory.mktemp("run") / "huang", title=HOSTILE)
    return out, render_report(out, pdf=True)


def test_html_carries_the_table1_comparison(rendered):
    _, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    table = html[html.index('class="grid numeric table1"'):]
    table = table[:table.index("</table>")]
    for value in ("34.0", "39.8", "50.1", "42.2", "4.3", "66.1", "77.4", "97.4", "82.0", "-8.2", "+7.9",
                  "not demonstrable"):
        assert value in table


def test_html_shows_the_stored_vmca_crossover(rendered):
    _, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    m = fx.crossover_mass_747()
    assert f"exactly {m / POUND:,.0f} lb ({m:,.0f} kg) by the closed-form solution stored with the results" in html


def test_the_report_reads_stored_data_and_imports_no_physics(tmp_path):
    out = fx.huang_table1_run(tmp_path / "run")
    code = ("import sys; from flighttest.report import render_report; render_report(sys.argv[1], pdf=False); "
            "print(sorted(m for m in sys.modules if m.split('.')[:2] in (['flighttest', 'air'], ['flighttest', 'ground'])))")
    done = subprocess.run([sys.executable, "-c", code, str(out)], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


def test_html_is_self_contained(rendered):
    _, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    assert "<style>" in html and html.count("<svg") >= 5
    assert not re.search(r'(src|href)\s*=\s*"(https?:)?//', html)
    assert "<link" not in html and "@import" not in html


def test_a_script_in_the_title_is_shown_as_text(rendered):
    _, paths = rendered
    html = paths["html"].read_text(encoding="utf-8")
    assert "<script>" not in html
    assert "Campaign &lt;script&gt;alert(&#34;x&#34;)&lt;/script&gt; &amp; co" in html


def test_pdf_pages_text_and_vmcg_values(rendered):
    from pypdf import PdfReader

    _, paths = rendered
    reader = PdfReader(paths["pdf"])
    assert 8 <= len(reader.pages) <= 20
    text = "\n".join(page.extract_text() for page in reader.pages)
    for value in ("34.0", "39.8", "50.1", "42.2"):
        assert value in text
    assert f"page 2 of {len(reader.pages)}" in text
    assert '<script>alert("x")</script>' in reader.pages[1].extract_text()  # running header, as text
    assert reader.pages[0].mediabox.width == pytest.approx(595.3, abs=0.5)  # A4


def test_figures_are_written_and_stable(rendered):
    out, paths = rendered
    assert {p.name for p in paths["figures"]} >= {"vmca-0.svg"}
    first = {p.name: p.read_bytes() for p in paths["figures"]}
    again = render_report(out, pdf=False)
    assert {p.name: p.read_bytes() for p in again["figures"]} == first


def test_cli_rerenders_without_pdf(tmp_path, capsys):
    out = fx.huang_table1_run(tmp_path / "run")
    assert main(["report", str(out), "--no-pdf"]) == 0
    assert (out / "report.html").is_file() and not (out / "report.pdf").exists()
    assert "report.html" in capsys.readouterr().out


@pytest.mark.parametrize("make", ["missing", "empty", "bad_json"])
def test_cli_bad_run_directory_exits_2(tmp_path, capsys, make):
    target = tmp_path / "out"
    if make != "missing":
        (target / "points").mkdir(parents=True)
    if make == "bad_json":
        (target / "points" / "p.json").write_text("[1, 2")
    assert main(["report", str(target)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and str(target) in err and "Traceback" not in err
