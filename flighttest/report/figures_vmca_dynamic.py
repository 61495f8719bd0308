"""The simulated V_MCA's figure for the report: heading change against speed, from every run of each search.

:func:`plot_heading_speed` draws one panel of :func:`flighttest.report.vmca_dynamic_chapter.vmca_dynamic` on
``ax`` (a new Agg-backed figure when ``ax`` is None); :func:`figure_vmca_dynamic` composes the panels.
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure

from .figures import LIMIT_STYLE, STYLE, figure_style

__all__ = ["plot_heading_speed", "figure_vmca_dynamic"]

_COLORS = STYLE["axes.prop_cycle"].by_key()["color"]
_STATIC_STYLE = {"color": "#5d6d7e", "linestyle": "--", "linewidth": 1.0}


def _wrap_at_commas(text: str, width: int) -> str:
    """``text`` in lines of at most ``width`` characters, broken after its commas only (a condition
    such as "ISA deviation -25 K" stays on one line)."""
    lines: list[str] = []
    for part in text.split(", "):
        if lines and len(lines[-1]) + 2 + len(part) <= width:
            lines[-1] += ", " + part
        else:
            lines.append(part)
    return ",\n".join(lines)


def plot_heading_speed(panel: dict, ax=None, title_width: int = 45):
    """Largest heading change of each run against its speed, a curve per t_pd, with the limit (25.149(d)).

    Parameters
    ----------
    panel : dict
        ``curves`` (per t_pd: ``speed_kcas``, ``heading_change_deg``, ``recovered``, ``vmca_kcas``, ``t_pd_s``),
        ``static_kcas`` (the static V_MCA [KCAS] of the panel's points), ``heading_limit_deg``, ``title``.
    ax : matplotlib.axes.Axes, optional
    title_width : int
        Characters of a line of the panel's title (its conditions), wrapped at the commas.

    Returns
    -------
    matplotlib.axes.Axes
        Recovered runs filled, the others open; the simulated V_MCA of each t_pd a dotted line in its color,
        the static V_MCA dashed grey, the heading limit dashed red.
    """
    if ax is None:
        ax = Figure(figsize=(3.3, 2.6), layout="constrained").subplots()
    for j, curve in enumerate(panel["curves"]):
        color = _COLORS[j % len(_COLORS)]
        x, y, ok = curve["speed_kcas"], curve["heading_change_deg"], curve["recovered"]
        ax.plot(x, y, color=color, linewidth=0.9, label=f"t_pd {curve['t_pd_s']:g} s")
        ax.plot([a for a, o in zip(x, ok) if o], [b for b, o in zip(y, ok) if o], linestyle="none", marker="o",
                markersize=2.5, color=color)
        ax.plot([a for a, o in zip(x, ok) if not o], [b for b, o in zip(y, ok) if not o], linestyle="none",
                marker="o", markersize=3, markerfacecolor="white", color=color)
        if curve["vmca_kcas"] is not None:
            ax.axvline(curve["vmca_kcas"], color=color, linestyle=":", linewidth=1.0)
    for k, v in enumerate(panel["static_kcas"]):
        ax.axvline(v, **_STATIC_STYLE, label="static V_MCA" if k == 0 else None)
    ax.axhline(panel["heading_limit_deg"], **LIMIT_STYLE, label=f"{panel['heading_limit_deg']:g} deg, 25.149(d)")
    top = max([panel["heading_limit_deg"]] + [max(c["heading_change_deg"], default=0.0) for c in panel["curves"]])
    ax.set_ylim(0.0, min(1.15 * top, 1.6 * panel["heading_limit_deg"]) if math.isfinite(top) else None)
    ax.set_xlabel("Speed at the failure [KCAS]")
    ax.set_ylabel("Largest heading change [deg]")
    if panel["title"]:
        ax.set_title(_wrap_at_commas(panel["title"], title_width))
    return ax


def figure_vmca_dynamic(chapter: dict) -> Figure:
    """The chapter's panels, three to a row, one legend."""
    panels = chapter["panels"]
    columns = min(3, len(panels))
    rows = math.ceil(len(panels) / columns)
    with figure_style("vmca-dynamic"):
        fig = Figure(figsize=(7.0, 2.5 * rows + 0.4), layout="constrained")
        axes = fig.subplots(rows, columns, squeeze=False, sharey=True)
        for k, (ax, panel) in enumerate(zip(axes.flat, panels)):
            plot_heading_speed(panel, ax, title_width=30 if columns == 3 else 45)
            if k % columns:
                ax.set_ylabel("")  # the row shares the first panel's axis
        for ax in list(axes.flat)[len(panels):]:
            ax.set_visible(False)
        handles, labels = axes.flat[0].get_legend_handles_labels()
        fig.legend(handles, labels, loc="outside lower center", ncols=min(len(labels), 5))
    return fig
