"""Figures of the uncertainty chapter: the V_MCG histogram of a base point's samples with its
percentiles, and the tornado chart of the one-at-a-time sensitivity."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure

from .figures import LIMIT_STYLE

__all__ = ["figure_histogram", "figure_tornado"]


def figure_histogram(base: dict) -> Figure:
    """Histogram of the demonstrable samples' V_MCG (KCAS) with P50 and P95 marked; the share not
    demonstrable in the title (they are beyond every bin)."""
    fig = Figure(figsize=(6.3, 2.8), layout="constrained")
    ax = fig.subplots()
    speeds = np.asarray(base["vmcg_kt"], dtype=float)
    if speeds.size:
        ax.hist(speeds, bins=min(40, max(5, int(math.sqrt(speeds.size)))), color="#9fb8d4", edgecolor="#1f4e79")
    s = base["summary"]
    for key, style, name in (("vmcg_p50_kt", {"color": "#1f4e79", "linestyle": ":"}, "P50"),
                             ("vmcg_p95_kt", LIMIT_STYLE, "P95")):
        value = s.get(key)
        if value is not None and math.isfinite(value):
            ax.axvline(value, **{**style, "linewidth": 1.4}, label=f"{name} {value:.1f} kt")
    total = len(base["vmcg_kt"]) + base["n_not_demonstrable"]
    share = base["n_not_demonstrable"] / total if total else 0.0
    ax.set_title(f"{total} samples; not demonstrable: {base['n_not_demonstrable']} ({100 * share:.1f} %)", fontsize=8)
    ax.set_xlabel("V_MCG [KCAS]")
    ax.set_ylabel("samples")
    ax.grid(True, alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7)
    return fig


def figure_tornado(base: dict) -> Figure:
    """V_MCG with each input at its lower and upper bound (the others nominal), widest swing on top."""
    rows = [r for r in base["tornado"]]
    fig = Figure(figsize=(6.3, 0.5 + 0.35 * max(len(rows), 1)), layout="constrained")
    ax = fig.subplots()
    nominal = next((r["vmcg_nominal_kt"] for r in rows if r.get("vmcg_nominal_kt") is not None), None)
    for i, r in enumerate(reversed(rows)):
        for end, color in (("low", "#2e8b57"), ("high", "#c0392b")):
            v = r.get(f"vmcg_{end}_kt")
            if v is None or nominal is None:
                ax.text(nominal or 0.0, i, f" {end}: {r.get('status_' + end, '')}", va="center", fontsize=6.5)
                continue
            ax.barh(i, v - nominal, left=nominal, color=color, alpha=0.75, height=0.6,
                    label=f"input at its {end} bound" if i == 0 else None)
    ax.set_yticks(range(len(rows)), [r["input"] for r in reversed(rows)], fontsize=7)
    if nominal is not None:
        ax.axvline(nominal, color="#333333", linewidth=0.8)
    ax.set_xlabel("V_MCG [KCAS]")
    ax.grid(True, axis="x", alpha=0.3)
    if rows:
        ax.legend(fontsize=6.5, loc="lower right")
    return fig
