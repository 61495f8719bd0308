"""The tables packed for the compiled models: each where its offset says, the air model's missing ones empty."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from numba import typeof, types

from flighttest import GroundConditions, load_aircraft
from flighttest.ground.integrate import integrate
from flighttest.ground.model import derivatives
from flighttest.ground.packed import interpolate, pack_tables
from flighttest.ground.parameters import build_model
from flighttest.ground.simulate import run_model

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"


@pytest.fixture(scope="module")
def tables():
    """The HUANG example's tables (four engines, the tire) with a rudder schedule, a spool-down and a thrust table."""
    model = build_model(load_aircraft(AIRCRAFT / "huang2011-4eng.yaml"), GroundConditions(mass=54e3, cg=0.25),
                        "right_outboard")
    return model.tables._replace(rudder_schedule_q=np.array([0.0, 2e3, 8e3]),
                                 rudder_schedule_limit=np.array([0.5, 0.4, 0.2]),
                                 spool_time=np.array([0.0, 1.0, 2.0, 3.0]), spool_fraction=np.array([1.0, 0.5, 0.1, 0.0]),
                                 thrust_table=np.array([0.0, 50.0, 100.0, 9e4, 8e4, 7e4]))


def test_each_table_is_where_its_offset_says(tables):
    t, p = tables, pack_tables(tables)
    n = p.n_engines
    assert n == t.engine_lateral.size == 4
    for name in ("engine_lateral", "engine_thrust_height", "thrust_scale"):
        at = getattr(p, name)
        assert np.array_equal(p.data[at:at + n], getattr(t, name)), name
    for start, rows, first, second in [(p.tire, p.n_tire, t.tire_slip, t.tire_K),
                                       (p.rudder_schedule, p.n_rudder_schedule, t.rudder_schedule_q,
                                        t.rudder_schedule_limit),
                                       (p.spool, p.n_spool, t.spool_time, t.spool_fraction)]:
        assert rows == first.size
        assert np.array_equal(p.data[start:start + rows], first) and np.array_equal(
            p.data[start + rows:start + 2 * rows], second)
    assert p.n_thrust_table * 2 == t.thrust_table.size
    assert np.array_equal(p.data[p.thrust_table:p.thrust_table + 2 * p.n_thrust_table], t.thrust_table)
    assert p.data.size == sum(np.asarray(v).size for v in t)
    assert all(isinstance(v, int) for v in p[1:])  # ints, not numpy scalars: one compiled type for every point


def test_a_model_without_a_table_packs_it_empty():
    class AirLike:  # the air model's tables: no tire, no thrust heights
        engine_lateral = np.array([-5.0, 5.0])
        thrust_table = np.array([])
        thrust_scale = np.array([1.0, 1.0])
        spool_time = spool_fraction = np.array([])
        rudder_schedule_q = rudder_schedule_limit = np.array([])

    p = pack_tables(AirLike)
    assert (p.n_engines, p.n_tire, p.n_spool, p.n_thrust_table, p.n_rudder_schedule) == (2, 0, 0, 0, 0)
    assert np.array_equal(p.data[p.engine_thrust_height:p.engine_thrust_height + 2], [0.0, 0.0])
    assert np.array_equal(p.data[p.thrust_scale:p.thrust_scale + 2], [1.0, 1.0])


def test_interpolation_holds_the_end_values():
    data = np.array([99.0, 0.0, 1.0, 3.0, 10.0, 20.0, 60.0])  # a stray value, then 3 abscissae and 3 values
    assert interpolate(0.5, data, 1, 3) == pytest.approx(15.0)
    assert interpolate(2.0, data, 1, 3) == pytest.approx(40.0)
    assert interpolate(-1.0, data, 1, 3) == 10.0 and interpolate(5.0, data, 1, 3) == 60.0
    assert interpolate(1.0, data, 1, 3) == 20.0


def test_compiled_calls_hand_on_at_most_one_table_array():
    """A table added later must not add an array to every compiled call (each costs time at every call, issue 24):
    the tables reach the compiled models packed, and no tuple argument carries more than one array."""
    model = build_model(load_aircraft(AIRCRAFT / "huang2011-4eng.yaml"), GroundConditions(mass=54e3, cg=0.25, t_pd=1.0),
                        "right_outboard")
    run_model(model, 40.0)
    state = np.zeros(9)
    state[2] = 40.0
    derivatives(0.0, state, np.int64(0), model.params, model.packed, np.zeros(9), np.zeros(16))

    def arrays(arg):
        return sum(isinstance(t, types.Array) for t in arg)

    assert arrays(typeof(model.tables)) == 10  # the named tables, as they were handed on before issue 24
    for function in (integrate, derivatives):
        assert function.signatures
        for signature in function.signatures:
            tuples = [arg for arg in signature if isinstance(arg, types.BaseTuple)]
            assert tuples, function
            for arg in tuples:
                assert arrays(arg) <= 1, (function, arg)
