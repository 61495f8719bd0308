"""Benchmark: render the report (HTML and PDF) of a synthetic 1,000-point V_MCG run directory.

Target (issue 6): under 30 s on the 2-core machines. Prints ``report_1000_s=...`` (wall time) and
the CPU time of this process, which does not depend on what else the machine runs.

    python benchmarks/bench_report.py
"""

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from report_fixtures import matrix_run  # noqa: E402

from flighttest.report import render_report  # noqa: E402


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        out = matrix_run(Path(tmp) / "run")  # 5 weights x 5 CG x 4 t_pd x 10 altitudes
        n = len(list((out / "points").glob("*.json")))
        wall, cpu = time.perf_counter(), time.process_time()
        paths = render_report(out, pdf=True)
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        from pypdf import PdfReader

        pages = len(PdfReader(paths["pdf"]).pages)
    print(f"points={n} pages={pages} figures={len(paths['figures'])}")
    print(f"report_1000_s={wall:.1f}")
    print(f"report_1000_cpu_s={cpu:.1f}")


if __name__ == "__main__":
    main()
