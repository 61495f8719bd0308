"""``flighttest report OUT``: render the report of a run directory from its stored results.

Reads OUT/points/, OUT/histories/, OUT/manifest.json and the stored campaign and aircraft files;
nothing is recomputed. Writes OUT/report.html (self-contained: open it offline or mail it as one
file), OUT/report.pdf (A4) and the figures as SVG in OUT/figures/.

Exit status: 0 the report was written, 2 OUT is missing or not a readable run directory.
"""

from __future__ import annotations

import argparse
from . import help_text

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser("report", help="render report.html and report.pdf of a run directory",
                                   description=help_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output", metavar="OUT", help="run directory written by `flighttest run`")
    parser.add_argument("--no-pdf", action="store_true", help="write report.html only")
    parser.set_defaults(handler=run)


def run(args) -> int:
    from ..report import render_report

    paths = render_report(args.output, pdf=not args.no_pdf)
    print(f"report: {paths['html']}")
    if paths["pdf"]:
        print(f"report: {paths['pdf']}")
    return 0
