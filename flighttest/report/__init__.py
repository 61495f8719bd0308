"""Compliance-style reports of a run directory: HTML (self-contained) and PDF (WeasyPrint, A4).

    from flighttest.report import render_report
    paths = render_report("out/huang2011")   # {"html": ..., "pdf": ..., "figures": [...]}

``context`` turns the run directory into plain data, ``figures`` draws it (matplotlib), ``render``
fills the jinja2 templates in ``templates/`` and prints the PDF from the same HTML.
"""

from .render import render_report

__all__ = ["render_report"]
