"""The tables of a point packed into one array: the form the compiled models read.

numba counts references to every array a compiled function hands on (an atomic increment and
decrement each) and copies its descriptor at every inlined call. With the ground model's ten tables
as ten arrays that was about three quarters of the 450 ns one derivative took (issue 24). Packed, a
call hands on one array and integer offsets, and a table added later costs nothing per call: give it
an offset here.

Each table is a run of :attr:`PackedTables.data`: one value per engine, or a two-column table of
``n_*`` rows stored as its first column, then its second. The models keep their tables as named
arrays (:class:`~flighttest.ground.parameters.GroundTables`,
:class:`~flighttest.air.dynamic.parameters.AirTables`) for Python; :func:`pack_tables` makes this
form of them.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

__all__ = ["PackedTables", "pack_tables", "interpolate"]


class PackedTables(NamedTuple):
    """Every table of a point in one float array, with where each starts (SI units)."""

    data: np.ndarray  #: the tables, one after another
    n_engines: int  #: engines: the length of each per-engine table
    engine_lateral: int  #: start of y_Ti, each engine's lateral position, right positive [m]
    engine_thrust_height: int  #: start of l_T, each thrust line's height above the CG [m] (0 in the air model)
    thrust_scale: int  #: start of each engine's factor on the available thrust [-]
    tire: int  #: start of the tire table: ``n_tire`` slip angles [rad] from 0, then K [1/rad]
    n_tire: int
    rudder_schedule: int  #: start of the rudder-limit schedule: dynamic pressures [Pa], then limits [rad]
    n_rudder_schedule: int  #: its rows (0: no schedule, the constant limit)
    thrust_table: int  #: start of one engine's available thrust: true airspeeds [m/s], then thrusts [N]
    n_thrust_table: int  #: its rows (0: the polynomial of ``static_thrust`` and ``speed_lapse*``)
    spool: int  #: start of the spool-down table: times since the cut [s], then remaining fractions [-]
    n_spool: int  #: its rows (0: the time constant)


def pack_tables(tables) -> PackedTables:
    """The :class:`PackedTables` of a model's named tables (a table the model lacks is empty).

    ``tables`` has ``engine_lateral``, ``thrust_scale``, ``thrust_table`` (speeds then thrusts),
    ``spool_time``, ``spool_fraction``, ``rudder_schedule_q``, ``rudder_schedule_limit`` and, for the
    ground, ``engine_thrust_height``, ``tire_slip`` and ``tire_K``.
    """
    def column(name, missing=0):
        value = getattr(tables, name, None)
        return np.zeros(missing) if value is None else np.asarray(value, dtype=float)

    lateral = column("engine_lateral")
    parts = {
        "engine_lateral": lateral,
        "engine_thrust_height": column("engine_thrust_height", lateral.size),
        "thrust_scale": column("thrust_scale", lateral.size),
        "tire": np.concatenate([column("tire_slip"), column("tire_K")]),
        "rudder_schedule": np.concatenate([column("rudder_schedule_q"), column("rudder_schedule_limit")]),
        "thrust_table": column("thrust_table"),
        "spool": np.concatenate([column("spool_time"), column("spool_fraction")]),
    }
    starts = np.cumsum([0] + [p.size for p in parts.values()])[:-1]
    rows = {f"n_{name}": parts[name].size // 2 for name in ("tire", "rudder_schedule", "thrust_table", "spool")}
    return PackedTables(data=np.concatenate(list(parts.values())), n_engines=int(lateral.size),
                        **{name: int(at) for name, at in zip(parts, starts)}, **rows)


@njit(cache=True, inline="always")
def interpolate(x, data, at, n):
    """Linear interpolation at ``x`` in the table of ``n`` rows at ``data[at]`` (abscissae ascending,
    then the values); the end values beyond the abscissae."""
    if x >= data[at + n - 1]:
        return data[at + 2 * n - 1]
    if x <= data[at]:
        return data[at + n]
    j = at
    while data[j + 1] <= x:
        j += 1
    return data[j + n] + (x - data[j]) / (data[j + 1] - data[j]) * (data[j + n + 1] - data[j + n])
