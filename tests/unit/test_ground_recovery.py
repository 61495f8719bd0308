"""Completed recovery (CS/FAR 25.149(e)): a reported V_MCG holds when the run is continued to V_R."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg, simulate_engine_failure

AIRCRAFT_DIR = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(AIRCRAFT_DIR / "huang2011-4eng.yaml")


@pytest.fixture
def cond():
    return GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.0, failed_engine="right_outboard")


def toward_failed_until_off_heading(history, side=1.0):
    """Largest deviation toward the failed engine [m] while the path stays within 90 deg of the runway."""
    off = np.nonzero(np.abs(history.chi) >= 0.5 * math.pi)[0]
    end = off[0] if off.size else len(history.t)
    return float(np.max(side * history.y[:end]))


@pytest.mark.parametrize("t_pd", [0.0, 0.1, 0.2, 0.5])
def test_continued_to_rotation_the_reported_vmcg_stays_within_the_limit(aircraft, cond, t_pd):
    point = replace(cond, t_pd=t_pd)
    result = find_vmcg(aircraft, point)
    assert result.status == "ok"
    continued = simulate_engine_failure(aircraft, point, result.V_mcg, end="rotation")
    s, h = continued.summary, continued.history
    assert s.ended_by in ("liftoff", "time_limit") and h.t[-1] > result.governing.summary.t_end
    assert toward_failed_until_off_heading(h) <= point.deviation_limit
    assert s.toward_failed_max == pytest.approx(toward_failed_until_off_heading(h), abs=1e-3)
    # Same outcome and d_max whichever end is asked for.
    assert s.outcome == "recovered"
    assert s.d_max == pytest.approx(result.governing.summary.d_max, abs=1e-12)


def test_a_transient_return_to_parallel_is_not_a_recovery(aircraft, cond):
    # Instant reaction at 24.67 m/s: the path is parallel again within a second, while the failed
    # engine still gives about half its thrust; with the same inputs it turns back and the airplane
    # ends far off the centerline (the V_MCG reported before completed recovery was defined).
    point = replace(cond, t_pd=0.0)
    run = simulate_engine_failure(aircraft, point, 24.67)
    s = run.summary
    assert s.t_parallel is not None and s.t_parallel < 1.0
    assert s.outcome == "exceeded"
    continued = simulate_engine_failure(aircraft, point, 24.67, end="rotation", keep_history=False).summary
    assert continued.toward_failed_max > 100.0
    assert find_vmcg(aircraft, point).V_mcg > 28.0


def test_recovery_waits_for_the_failed_engine_to_settle(aircraft, cond):
    # Completed recovery is at or after 3 spool-down time constants (5 % of the transient thrust left).
    T_p = aircraft.propulsion.spool_down_time_constant
    for t_pd in (0.0, 1.0):
        result = find_vmcg(aircraft, replace(cond, t_pd=t_pd))
        g = result.governing.summary
        assert g.t_recovered >= 3.0 * T_p - 1e-9
        assert g.t_recovered >= g.t_parallel
        assert result.governing.history.t[-1] == pytest.approx(g.t_recovered)


def test_end_must_be_parallel_or_rotation(aircraft, cond):
    with pytest.raises(ValueError, match="end must be"):
        simulate_engine_failure(aircraft, cond, 40.0, end="liftoff")


def test_recovered_airplane_swinging_past_the_centerline_is_not_a_deviation(aircraft, cond):
    # At a high failure speed full rudder swings the airplane past the centerline before the
    # recovery is complete: d_max counts toward the failed engine only.
    run = simulate_engine_failure(aircraft, cond, 50.0)
    assert run.summary.outcome == "recovered"
    assert np.min(run.history.y) < -9.0
    assert run.summary.d_max < 2.0
