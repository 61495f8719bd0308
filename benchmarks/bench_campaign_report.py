"""Benchmark: what the report (HTML + PDF) and the Rerun log of a V_MCG campaign cost against computing it.

The campaign is ``bench_campaign.py``'s (the demo four-engine aircraft, critical engine, 5 CG
positions x 5 pilot delays x 4 runway altitudes) over ``--points / 100`` weights from 40 t in
steps of 2 t (default 1,000 points). It runs through :func:`flighttest.runner.run_campaign` on two
local workers with the Rerun log on (the workers write the log's parts) and the merge in the
background at low priority, as ``flighttest run`` does (its wait is shown). Then each phase of the
after-work is timed on its own in this process, one after the other: the Rerun merge into
``timehistories.rrd`` (again: a low-priority process on a shared machine mostly waits), the report's context (the records read), its figures, its HTML, its PDF
(WeasyPrint). Each phase
prints its wall and CPU time (this process and its reaped workers: the machine may be shared); the
last line::

    points=<N> compute_s=<s> context_s=<s> figures_s=<s> html_s=<s> pdf_s=<s> rerun_merge_s=<s>
    ratio=<(context+figures+html+pdf+merge)/compute>

Target (issue 24): ratio <= 3 at 1,000 points.

    .venv/bin/python benchmarks/bench_campaign_report.py [--points 200] [--keep DIR]
"""

from __future__ import annotations

import argparse
import json
import resource
import tempfile
import time
from pathlib import Path

from bench_campaign import CAMPAIGN, JOBS

from flighttest.campaign import load_campaign
from flighttest.report.context import build_context
from flighttest.report.pdf import write_pdf
from flighttest.report.render import make_figures, render_html
from flighttest.rerunlog import merge_parts
from flighttest.runner import LocalExecutor, run_campaign

WEIGHTS = "    weight: {start: 40 t, stop: 58 t, step: 2 t}\n"


def _cpu() -> float:
    """CPU time [s] of this process and of its children that have ended."""
    return sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
               for f in ("ru_utime", "ru_stime"))


class _Phases:
    """Times phases in order: wall and CPU of each, printed as it ends."""

    def __init__(self):
        self.wall: dict[str, float] = {}

    def __call__(self, name: str, work):
        wall, cpu = time.perf_counter(), _cpu()
        result = work()
        self.wall[name] = time.perf_counter() - wall
        print(f"{name}: wall {self.wall[name]:.1f} s, cpu {_cpu() - cpu:.1f} s", flush=True)
        return result


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=1000, help="a multiple of 100 from 100 to 1000 (default 1000)")
    parser.add_argument("--keep", type=Path, help="write the run directory here (a new folder) instead of a temporary one")
    args = parser.parse_args(argv)
    if args.points % 100 or not 100 <= args.points <= 1000:
        parser.error(f"--points: expected a multiple of 100 from 100 to 1000, found {args.points}")
    weights = f"    weight: {{start: 40 t, stop: {40 + 2 * (args.points // 100 - 1)} t, step: 2 t}}\n"
    phase = _Phases()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.yaml"
        path.write_text(CAMPAIGN.replace(WEIGHTS, weights))
        campaign = load_campaign(path)
        assert len(campaign.points) == args.points
        out = args.keep or Path(tmp) / "run"
        # as `flighttest run` does: the merge in a background process at low priority (shown, waited for)
        outcome = phase("compute", lambda: run_campaign(campaign, out, LocalExecutor(JOBS), rerun=True,
                                                        merge_in_background=True, progress_stream=open("/dev/null", "w")))
        phase("background_merge_wait", outcome.rerun_merge.result)
        # timed again in this process: on a shared machine the low-priority one waits for the others
        run_id = json.loads((out / "manifest.json").read_text())["run_id"]
        merged = phase("rerun_merge", lambda: merge_parts(out, run_id))
        context = phase("context", lambda: build_context(out))
        figures = phase("figures", lambda: make_figures(context))
        html = phase("html", lambda: render_html(context, figures))
        pdf = phase("pdf", lambda: write_pdf(html, out / "report.pdf", out))
        from pypdf import PdfReader

        print(f"pages={len(PdfReader(pdf).pages)} html_MB={len(html) / 1e6:.1f} "
              f"rrd_MB={merged.stat().st_size / 1e6:.0f} detail_figures={len(figures['details'])}")
    w = phase.wall
    after = w["context"] + w["figures"] + w["html"] + w["pdf"] + w["rerun_merge"]
    print(f"points={args.points} compute_s={w['compute']:.1f} context_s={w['context']:.1f} figures_s={w['figures']:.1f} html_s={w['html']:.1f} "
          f"pdf_s={w['pdf']:.1f} rerun_merge_s={w['rerun_merge']:.1f} ratio={after / w['compute']:.2f}")


if __name__ == "__main__":
    main()
