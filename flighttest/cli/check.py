"""``flighttest check CAMPAIGN``: validate a campaign and print its expanded test matrix.

Nothing is computed. Every problem in the campaign or aircraft file is listed with its file,
line and field, and the exit status is 2; a valid campaign prints one row per test point (point
id, kind, label, conditions) and exits 0.
"""

from __future__ import annotations

import argparse
import math
import sys

from ..campaign import Campaign, load_campaign
from ..units import from_si
from . import help_text

__all__ = ["add_parser", "run", "matrix_rows"]


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "check", help="validate a campaign and print its test matrix without running it",
        description=help_text(__doc__), formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("campaign", metavar="CAMPAIGN", help="campaign file (YAML, format flighttest-campaign/1)")
    parser.set_defaults(handler=run)


#: Table columns: header, record key, format of the value.
_COLUMNS = (
    ("weight", "weight_kg", lambda x: f"{x / 1000:.3f} t"),
    ("CG", "cg_mac_percent", lambda x: f"{x:.1f} % MAC"),
    ("altitude", "altitude_m", lambda x: f"{from_si(x, 'ft'):.0f} ft"),
    ("ISA dev", "delta_isa_K", lambda x: f"{x:+.1f} K"),
    ("failed engine", "failed_engine_requested", str),
    ("t_pd", "t_pd_s", lambda x: f"{x:g} s"),
    ("wind", "wind_speed_mps", lambda x: f"{from_si(x, 'kt'):.1f} kt"),
    ("from", "wind_from_deg", lambda x: f"{x:.0f} deg"),
    ("friction", "rolling_friction", lambda x: f"{x:g}"),
    ("nose wheel", "nose_wheel", str),
    ("V_R", "rotation_speed_mps", lambda x: f"{from_si(x, 'kt'):.1f} kt"),
    ("limit", "deviation_limit_m", lambda x: f"{x:g} m"),
    ("at", "deviation_at", str),
    ("bank", "bank_deg", lambda x: f"{x:g} deg"),
    ("thrust", "thrust_N", lambda x: f"{x / 1000:.1f} kN"),
)


def matrix_rows(campaign: Campaign) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the matrix table (only the columns some point uses), as plain text."""
    records = [p.conditions_record() for p in campaign.points]
    used = [c for c in _COLUMNS if any(r.get(c[1]) is not None for r in records)]
    header = ["#", "point id", "kind", "label"] + [c[0] for c in used]
    rows = []
    for i, (point, record) in enumerate(zip(campaign.points, records), 1):
        cells = [str(i), point.point_id, point.kind, point.label]
        for _, key, fmt in used:
            value = record.get(key)
            cells.append("" if value is None or (isinstance(value, float) and math.isnan(value)) else fmt(value))
        rows.append(cells)
    return header, rows


def run(args) -> int:
    from rich.console import Console
    from rich.table import Table

    campaign = load_campaign(args.campaign)
    header, rows = matrix_rows(campaign)
    console = Console(width=None if sys.stdout.isatty() else 240)
    kinds = {k: sum(p.kind == k for p in campaign.points) for k in ("vmcg", "vmca")}
    table = Table(title=f"{campaign.title} — {campaign.aircraft.name}", title_justify="left")
    for name in header:
        table.add_column(name, no_wrap=name in ("point id", "#"))
    for row in rows:
        table.add_row(*row)
    console.print(table)
    summary = ", ".join(f"{n} {k}" for k, n in kinds.items() if n)
    console.print(f"{len(rows)} points ({summary}); aircraft {campaign.aircraft_path}; campaign is valid.")
    return 0
