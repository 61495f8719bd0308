"""The PDF of a rendered HTML document (the report, the cards), printed by WeasyPrint.

WeasyPrint fetches only ``data:`` URLs and files of the run directory and the templates folder:
nothing from the network, so that a template of ``--templates`` cannot make the run fetch (or send)
anything. A resource that cannot be fetched stops the PDF with an input error naming the template
line that asks for it.

The HTML inlines its figures as ``<svg>`` elements; the PDF gets each as an SVG image of itself,
``<img class="svg" src="data:image/svg+xml;...">`` (still vector: WeasyPrint draws it with the same
SVG code). Inline, each of a figure's hundreds of SVG nodes went through the document's CSS
cascade: 13.1 -> 9.5 s for the report of 1,000 points. A template styles them as ``img.svg`` in the
PDF (``report.css``: ``figure.figure img.svg``, as ``figure.figure svg``).
"""

from __future__ import annotations

import base64
import re
from pathlib import Path
from urllib.parse import unquote, urlsplit

from ..errors import InputError

__all__ = ["write_pdf"]


def write_pdf(html: str, path: str | Path, base_dir: str | Path, templates: str | Path | None = None) -> Path:
    """Print ``html`` to an A4 PDF with WeasyPrint.

    Only ``data:`` URLs and files of ``base_dir`` and ``templates`` may be fetched (nothing
    from the network), and a resource that fails stops the rendering instead of leaving a hole in
    the PDF.

    Parameters
    ----------
    html : str
        The document from :func:`render_html`.
    path : str or Path
        The PDF to write.
    base_dir : str or Path
        Directory relative URLs resolve against (the run directory).
    templates : str or Path, optional
        An organisation's templates folder (its files may be fetched too).

    Raises
    ------
    flighttest.errors.InputError
        If a resource cannot be fetched or is not allowed, naming the template line that asks for
        it when a template of ``templates`` does.
    """
    import weasyprint
    from weasyprint.urls import FatalURLFetchingError

    roots = [Path(base_dir).resolve()] + ([Path(templates).resolve()] if templates is not None else [])

    class LocalOnly(weasyprint.URLFetcher):
        def fetch(self, url, headers=None):
            parts = urlsplit(url)
            if parts.scheme == "file":
                local = Path(unquote(parts.path)).resolve()
                if not any(local == r or r in local.parents for r in roots):
                    raise ValueError(f"{local} is outside the run directory and the templates folder")
            elif parts.scheme != "data":
                raise ValueError("flighttest fetches nothing from the network: inline the resource "
                                 "(a <style> element, a data: URL)")
            return super().fetch(url, headers)

    fetcher = LocalOnly(allowed_protocols={"file", "data"}, fail_on_errors=True)
    document = weasyprint.HTML(string=_svg_as_images(html), base_url=Path(base_dir).resolve().as_uri() + "/",
                               url_fetcher=fetcher)
    try:
        document.write_pdf(str(path))
    except FatalURLFetchingError as exc:
        url = str(exc).partition('"')[2].rpartition('"')[0]
        file, line = _asking_for(url, templates) or (str(path), None)
        raise InputError.single(file, f"cannot fetch {url!r} for the PDF: {exc.__cause__ or exc}", line=line) from None
    return Path(path)


def _asking_for(url: str, templates: str | Path | None) -> tuple[str, int] | None:
    """The first template file and line of ``templates`` that names ``url`` (or its file name)."""
    if templates is None or not url:
        return None
    needles = [url, url.rstrip("/").rpartition("/")[2]]
    for path in sorted(Path(templates).rglob("*")):
        if not path.is_file():
            continue
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
        for needle in needles:
            for i, text in enumerate(lines, 1):
                if needle and needle in text:
                    return str(path), i
    return None


_SVG = re.compile(r"<svg\b.*?</svg>", re.S)


def _svg_as_images(html: str) -> str:
    """``html`` with each inline ``<svg>`` element as an ``<img class="svg">`` of it (a data: URL)."""
    def image(match: re.Match) -> str:
        data = base64.b64encode(match.group(0).encode()).decode()
        return f'<img class="svg" alt="" src="data:image/svg+xml;base64,{data}">'

    return _SVG.sub(image, html)
