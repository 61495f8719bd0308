"""Hypothesis property: a reported V_MCG holds when the run is continued to V_R (completed recovery).

Over reaction delays of 0-3 s and spool-down time constants of 0.2-3 s, on the example four-engine
turboprop and on the twin jet: at the V_MCG the search reports, the same pilot inputs kept until
V_R (``end="rotation"``) never take the airplane beyond the limit toward the failed engine.
"""

from pathlib import Path

from hypothesis import example, given, settings
from hypothesis import strategies as st

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg, simulate_engine_failure

AIRCRAFT_DIR = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"
AIRCRAFT = {
    "example": (load_aircraft(AIRCRAFT_DIR / "huang2011-4eng.yaml"), 54_000.0, "right_outboard"),
    "twinjet": (load_aircraft(AIRCRAFT_DIR / "twinjet.yaml"), 70_000.0, "right"),
}


@settings(max_examples=30, deadline=None)
@given(which=st.sampled_from(sorted(AIRCRAFT)), t_pd=st.floats(0.0, 3.0), T_p=st.floats(0.2, 3.0))
@example(which="example", t_pd=0.0, T_p=1.401)  # a transient return to parallel counted as recovery before
@example(which="example", t_pd=0.1, T_p=1.401)
@example(which="twinjet", t_pd=0.0, T_p=3.0)
def test_the_reported_vmcg_holds_to_rotation(which, t_pd, T_p):
    base, mass, engine = AIRCRAFT[which]
    aircraft = base.model_copy(update={"propulsion": base.propulsion.model_copy(
        update={"spool_down_time_constant": T_p})})
    point = GroundConditions(mass=mass, cg=0.25, t_pd=t_pd, failed_engine=engine)
    result = find_vmcg(aircraft, point)
    if result.status != "ok":
        return
    continued = simulate_engine_failure(aircraft, point, result.V_mcg, end="rotation", keep_history=False).summary
    assert continued.outcome == "recovered"
    assert continued.toward_failed_max <= point.deviation_limit + 1e-9
