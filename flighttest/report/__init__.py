"""Compliance-style reports of a run directory: HTML (self-contained) and PDF (WeasyPrint, A4).

    from flighttest.report import render_report
    paths = render_report("out/huang2011")   # {"html": ..., "pdf": ..., "figures": [...]}

``context`` turns the run directory into plain data (from ``conditions``, ``vmcg``, ``vmca`` and
``provenance``), ``figures`` and ``figures_vmca`` draw it (matplotlib), ``render`` fills the jinja2
templates (``templates/`` at the top of the source tree, the package ``flighttest.templates`` once
installed) and prints the PDF from the same HTML.
"""

from .render import render_report

__all__ = ["render_report"]
