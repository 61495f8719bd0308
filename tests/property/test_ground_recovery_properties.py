"""Hypothesis properties of the run after the return to parallel (issue 20).

Over random settings, short reaction delays included (t_pd 0-0.3 s), rudder lags of 1-10 ms, crosswinds
of up to 25 kt from either side and a runway friction factor down to 0.3 (wet), on the example
four-engine turboprop and the twin jets: the run at the reported V_MCG + 1 kt, continued with the same
pilot to V_R (``end="rotation"``), stays within the deviation limit on both sides of the centerline for
the whole run, reaches V_R on the runway, and never raises.
"""

import math
from pathlib import Path

import pytest
from hypothesis import event, example, given, settings
from hypothesis import strategies as st

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg, simulate_engine_failure
from flighttest.units import KNOT

AIRCRAFT_DIR = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"
AIRCRAFT = {
    "example": (load_aircraft(AIRCRAFT_DIR / "huang2011-4eng.yaml"), 54_000.0, "right_outboard"),
    "twinjet": (load_aircraft(AIRCRAFT_DIR / "twinjet.yaml"), 70_000.0, "right"),
    "twinjet-example": (load_aircraft(AIRCRAFT_DIR / "twinjet-example.yaml"), 70_000.0, "right"),
}


@pytest.mark.slow
# derandomized: the same examples on every run (CI is not a random search). The last two examples are the
# counterexamples a random search found before completed recovery needed control to spare and the loops were
# slowed (the twin jet on a wet runway: a failing run at V_MCG + 1 kt at t_pd 0, a 9.17 m drift at t_pd 1 s)
@settings(max_examples=40, deadline=None, derandomize=True)
@given(which=st.sampled_from(sorted(AIRCRAFT)), t_pd=st.one_of(st.floats(0.0, 0.3), st.floats(0.3, 2.0)),
       lag=st.one_of(st.none(), st.floats(0.001, 0.01)), crosswind_kt=st.floats(-25.0, 25.0),
       runway=st.sampled_from([1.0, 0.3]))
@example(which="example", t_pd=0.0, lag=None, crosswind_kt=0.0, runway=1.0)
@example(which="twinjet-example", t_pd=0.0, lag=0.001, crosswind_kt=25.0, runway=0.3)
@example(which="twinjet", t_pd=0.3, lag=0.01, crosswind_kt=-25.0, runway=0.3)
@example(which="twinjet", t_pd=0.0, lag=None, crosswind_kt=0.0, runway=0.3)
@example(which="twinjet", t_pd=1.0, lag=None, crosswind_kt=0.0, runway=0.3)
def test_continued_runs_just_above_vmcg_stay_within_the_limit_on_both_sides(which, t_pd, lag, crosswind_kt, runway):
    aircraft, mass, engine = AIRCRAFT[which]
    point = GroundConditions(mass=mass, cg=0.25, t_pd=t_pd, failed_engine=engine, rudder_time_constant=lag,
                             wind_speed=abs(crosswind_kt) * KNOT, wind_from=math.copysign(0.5 * math.pi, crosswind_kt),
                             runway_friction_factor=runway)
    result = find_vmcg(aircraft, point, peaks=False)
    event(result.status)
    if result.status != "ok":
        return
    s = simulate_engine_failure(aircraft, point, result.V_mcg + KNOT, end="rotation", keep_history=False).summary
    # recovered, or lifted off before the path was parallel again (the ground run ended within the limit: a
    # random search found the JSBSim A320 at t_pd 1.65 s, 11.5 kt, so at V_MCG + 1 kt, 7.44 m off at liftoff)
    assert s.outcome in ("recovered", "not_parallel") and s.departure == ""
    assert s.ended_by == "liftoff"
    assert s.toward_failed_max <= point.deviation_limit + 1e-9
    assert s.toward_live_max <= point.deviation_limit + 1e-9
