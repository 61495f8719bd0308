"""The report templates (jinja2) and their stylesheet, shipped as the package ``flighttest.templates``.

This folder is ``templates/`` at the top of the source tree; ``pyproject.toml`` maps it into the
wheel as ``flighttest/templates/``, and :mod:`flighttest.report.render` loads the files with
:class:`jinja2.PackageLoader` (from a source checkout that is not installed, from this folder).
``report.html.j2`` extends ``base.html.j2``, which inlines ``report.css``, and includes one
``partials/*.html.j2`` per chapter. An organisation's copy of any of these files takes the place
of the shipped one with ``flighttest report OUT --templates DIR`` (or ``flighttest run ...
--templates DIR``); the files DIR lacks come from here.
"""
