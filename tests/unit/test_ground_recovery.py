"""The run after the return to parallel (issue 20): the pilot's recovery law, completed recovery, both sides
of the centerline, departures, the pedal-force limit, V1(MCG) and the run continued to V_R."""

import math
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.aircraft.pilot import Pilot
from flighttest.core.atmosphere import tas_to_cas
from flighttest.errors import InputNotice
from flighttest.ground import find_vmcg, simulate_engine_failure
from flighttest.ground.parameters import build_model
from flighttest.ground.peaks import run_peaks
from flighttest.units import KNOT

AIRCRAFT_DIR = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(AIRCRAFT_DIR / "huang2011-4eng.yaml")


@pytest.fixture
def cond():
    return GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.0, failed_engine="right_outboard")


def test_the_pilot_flies_back_to_the_centerline_and_issue_12s_law_loops(aircraft, cond):
    run = simulate_engine_failure(aircraft, cond, 45.0, end="rotation")
    s, h = run.summary, run.history
    assert s.ended_by == "liftoff" and s.departure == ""
    after = h.t > s.t_takeover + 1.0
    assert np.max(np.abs(h.delta_r[after])) < 0.8 * math.radians(25.0)  # the rudder eased from full
    assert abs(h.y[-1]) < 1.5 and abs(math.degrees(h.psi[-1])) < 2.0  # back near the centerline at V_R
    held = simulate_engine_failure(aircraft, replace(cond, recovery_law="hold_full_rudder"), 45.0, end="rotation")
    assert held.summary.ended_by == "departed" and "runway" in held.summary.departure
    assert np.all(np.abs(held.history.delta_r[held.history.t > cond.t_pd + 1.5]) > math.radians(24.0))
    # the same recovery criterion either way: the pilot takes over once it is met
    assert held.summary.outcome == s.outcome == "recovered"


def test_completed_recovery_is_the_first_return_to_parallel_after_settling(aircraft, cond):
    # t_pd 2 s: the path is parallel again at 4.7 s, after the 3 T_p = 4.2 s the failed engine needs to
    # settle: recovery is completed there (issue 12 waited for the yaw acceleration, to 8.0 s, while the
    # full rudder swung the airplane 22 m across the runway).
    T_p = aircraft.propulsion.spool_down_time_constant
    result = find_vmcg(aircraft, replace(cond, t_pd=2.0))
    g = result.governing.summary
    assert g.t_recovered == pytest.approx(g.t_parallel) and g.t_recovered >= 3.0 * T_p
    assert g.t_recovered < 5.0
    assert g.d_max_live < 0.5 and g.governing_side == "failed"
    assert math.degrees(result.peaks.heading) < 8.0  # 25.8 deg with the swing counted


def test_recovery_needs_the_rudder_that_stops_the_yaw_within_reach():
    # The twin jet on a wet runway (factor 0.3) at t_pd 0, with the faster 0.7 s / 0.4 s loops the recovery
    # pilot first had: the path came back parallel at 1.8 s, 0.16 m off, while the failed engine still spooled
    # down, and with its thrust gone full rudder could not hold the airplane (16.9 m). A recovery counted on the
    # pilot's command (which eases on purpose) reported V_MCG 44.0 m/s and the run at + 1 kt exceeded the limit.
    twin = load_aircraft(AIRCRAFT_DIR / "twinjet.yaml")  # (no pilot: section)
    assert twin.pilot is None
    fast = twin.model_copy(update=dict(pilot=Pilot(aim_time="4 s", track_time_constant="0.7 s", yaw_rate_time_constant="0.4 s")))
    point = GroundConditions(mass=70_000.0, cg=0.25, t_pd=0.0, failed_engine="right", runway_friction_factor=0.3)
    result = find_vmcg(fast, point, peaks=False)
    assert result.status == "ok" and result.V_mcg > 44.5
    s = simulate_engine_failure(fast, point, result.V_mcg + KNOT, end="rotation", keep_history=False).summary
    assert s.outcome == "recovered" and s.toward_failed_max <= point.deviation_limit


def test_peaks_are_those_up_to_completed_recovery(aircraft, cond):
    model = build_model(aircraft, cond, "right_outboard")
    stopped = simulate_engine_failure(aircraft, cond, 40.0)
    continued = simulate_engine_failure(aircraft, cond, 40.0, end="rotation")
    assert continued.history.t[-1] > stopped.history.t[-1] + 1.0
    a, b = run_peaks(model, stopped), run_peaks(model, continued)
    assert a.heading == pytest.approx(b.heading, abs=1e-9) and a.rudder == pytest.approx(b.rudder, abs=1e-9)
    assert np.max(np.abs(continued.history.psi)) >= a.heading


def test_a_transient_return_to_parallel_is_not_a_recovery(aircraft, cond):
    # Instant reaction at 24.67 m/s: the path is parallel again within a second, while the failed
    # engine still gives about half its thrust; it turns back toward the failed engine.
    point = replace(cond, t_pd=0.0)
    s = simulate_engine_failure(aircraft, point, 24.67).summary
    assert s.t_parallel is not None and s.t_parallel < 1.0
    assert s.outcome in ("exceeded", "departed") and s.governing_side == "failed"
    assert find_vmcg(aircraft, point).V_mcg > 28.0


def test_the_limit_applies_on_the_live_engine_side_too(aircraft, cond):
    # Full rudder held to the settling time after an instant reaction at 45 m/s swings the airplane
    # 20 m toward the live engine before recovery is completed: that run fails on the live side.
    held = replace(cond, t_pd=0.0, recovery_law="hold_full_rudder")
    s = simulate_engine_failure(aircraft, held, 45.0, keep_history=False).summary
    assert s.outcome == "exceeded" and s.governing_side == "live" and s.d_max_live > 9.0 > s.d_max
    # The search goes on below such speeds: issue 12's V_MCG at its lower window edge.
    assert find_vmcg(aircraft, held).V_mcg == pytest.approx(29.11, abs=0.1)
    tracked = simulate_engine_failure(aircraft, replace(held, recovery_law="track_centerline"), 45.0).summary
    assert tracked.outcome == "recovered" and tracked.d_max_live < 3.0


def test_a_departure_is_an_outcome_with_its_reason_and_the_runway_width_counts(aircraft, cond):
    held = replace(cond, recovery_law="hold_full_rudder")
    wide = simulate_engine_failure(aircraft, held, 40.0, end="rotation", keep_history=False).summary
    narrow = simulate_engine_failure(aircraft, replace(held, runway_width=30.0), 40.0, end="rotation",
                                     keep_history=False).summary
    assert wide.ended_by == narrow.ended_by == "departed" and "left the runway" in wide.departure
    assert narrow.t_departure < wide.t_departure
    # the main wheel at the edge: CG within half the width, minus the half track, give or take a step
    assert wide.toward_live_max == pytest.approx(22.5 - 2.46, abs=2.0)


@pytest.mark.parametrize("model", ["jsbsim-737", "jsbsim-a320"])
def test_a_path_that_never_turns_toward_the_failed_engine_demonstrates_control(model):
    ac = load_aircraft(AIRCRAFT_DIR / f"{model}.yaml")
    point = GroundConditions(mass=ac.mass.reference_mass, cg=ac.aerodynamics.reference_cg, t_pd=0.0,
                             failed_engine="right", elevator_law="fixed")
    result = find_vmcg(ac, point)
    assert result.status == "ok"  # issue 12: an error (A320) or no control at any speed (737)
    fast = simulate_engine_failure(ac, point, 66.0, keep_history=False).summary
    assert fast.outcome == "recovered" and fast.d_max < 1.0


def test_a_failed_search_keeps_the_balance_vmcg(aircraft, cond, monkeypatch):
    import flighttest.runner.evaluate as evaluate

    def broken(*args, **kwargs):
        raise FloatingPointError("a state is not finite")

    class Point:  # what evaluate_point reads of a V_MCG point
        sample_of, kind, conditions = None, "vmcg", cond

    monkeypatch.setattr(evaluate, "find_vmcg", broken)
    with pytest.raises(evaluate.SearchFailure) as info:
        evaluate.evaluate_point(aircraft, Point())
    balance = info.value.evaluation.balance
    assert balance.status == "ok" and balance.V_mcg == pytest.approx(42.2, abs=0.1)
    assert isinstance(info.value, FloatingPointError) and "not finite" in str(info.value)


def test_the_pedal_force_limit_is_applied_at_every_instant():
    twin = load_aircraft(AIRCRAFT_DIR / "twinjet-example.yaml")
    point = GroundConditions(mass=70_000.0, cg=0.25, t_pd=1.45, failed_engine="right")
    result = find_vmcg(twin, point)
    assert result.status == "ok"
    # 671 N at V_MCG in issue 12's model, which computed the force and did not limit it
    assert result.peaks.pedal_force <= 667.0 + 1e-6 and result.peaks.pedal_force_limit == 667.0
    assert result.governing.summary.peak_pedal_force == result.peaks.pedal_force
    light = replace(point, pedal_force_limit=400.0, t_pd=1.0)
    lighter = find_vmcg(twin, light)
    assert lighter.peaks.pedal_force <= 400.0 + 1e-6 and lighter.peaks.pedal_force_limit == 400.0
    assert lighter.V_mcg > find_vmcg(twin, replace(light, pedal_force_limit=667.0)).V_mcg + 1.0
    mil = find_vmcg(twin, replace(point, pedal_force_limit=800.7))  # MIL-STD-1797A's 180 lbf
    assert mil.V_mcg <= result.V_mcg
    # without the relation in the file there is no limit to apply
    plain = twin.model_copy(update={"controls": twin.controls.model_copy(update={"pedal_force": None})})
    assert find_vmcg(plain, point).peaks.pedal_force_limit is None


def test_v1_mcg_adds_the_recognition_interval_not_t_pd(aircraft, cond):
    result = find_vmcg(aircraft, cond)
    h = result.governing.history
    assert result.peaks.V1_mcg == pytest.approx(np.interp(1.0, h.t, h.V_cas), rel=1e-12)
    model = build_model(aircraft, replace(cond, v1_recognition_time=2.0), "right_outboard")
    later = run_peaks(model, result.governing)
    assert later.V1_mcg == pytest.approx(np.interp(2.0, h.t, h.V_cas), rel=1e-12)
    assert later.V1_mcg > result.peaks.V1_mcg + 0.5 and later.v1_recognition_time == 2.0
    slow = find_vmcg(aircraft, replace(cond, t_pd=1.5))  # t_pd changes V_MCG, not the interval
    hs = slow.governing.history
    assert slow.peaks.V1_mcg == pytest.approx(np.interp(1.0, hs.t, hs.V_cas), rel=1e-12)


def test_a_file_with_no_elevator_power_and_no_law_loads_as_fixed(tmp_path):
    text = (AIRCRAFT_DIR / "twinjet.yaml").read_text().replace('C_m_de: "-1.4 1/rad"', 'C_m_de: "0 1/rad"')
    path = tmp_path / "twin.yaml"
    path.write_text(text)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        twin = load_aircraft(path)
    notices = [w for w in caught if issubclass(w.category, InputNotice)]
    assert len(notices) == 1 and "elevator_law fixed" in str(notices[0].message)
    assert "\n" not in str(notices[0].message)
    point = GroundConditions(mass=60_000.0, cg=0.25, t_pd=1.0, failed_engine="right")
    result = find_vmcg(twin, point)
    assert result.status == "ok" and np.all(result.governing.history.delta_e == 0.0)
    assert build_model(twin, point, "right").params.elevator_law == 1  # fixed
    with pytest.raises(ValueError, match="C_m_de is 0"):  # a law named that needs the elevator still cannot fly
        build_model(twin, replace(point, elevator_law="forward_stick"), "right")


CONTINUED = [("huang2011-4eng", 54_000.0, 0.25, "right_outboard"), ("twinjet", 70_000.0, 0.25, "right"),
             ("twinjet-example", 70_000.0, 0.25, "right"), ("jsbsim-a320", None, None, "right"),
             ("jsbsim-737", None, None, "right"), ("jsbsim-787-8", None, None, "right")]


@pytest.mark.parametrize("name, mass, cg, engine", CONTINUED, ids=[c[0] for c in CONTINUED])
def test_every_example_continued_from_vmcg_reaches_v_r_on_the_runway(name, mass, cg, engine):
    ac = load_aircraft(AIRCRAFT_DIR / f"{name}.yaml")
    for t_pd in (0.0, 0.5, 1.0, 1.5, 2.0):
        point = GroundConditions(mass=mass or ac.mass.reference_mass, cg=ac.aerodynamics.reference_cg if cg is None
                                 else cg, t_pd=t_pd, failed_engine=engine)
        result = find_vmcg(ac, point, peaks=False)
        if name != "jsbsim-787-8" and t_pd <= 1.0:  # (the 787-8 demonstrates control at no t_pd)
            assert result.status == "ok", (name, t_pd)
        if result.status != "ok":
            continue
        model = build_model(ac, point, engine)
        V_R = float(tas_to_cas(model.params.rotation_speed_tas, model.atmosphere))
        for V in np.linspace(result.V_mcg, V_R - KNOT, 6):
            s = simulate_engine_failure(ac, point, float(V), end="rotation", keep_history=False).summary
            assert s.ended_by == "liftoff" and s.departure == "", (name, t_pd, V, s)
            assert s.toward_live_max <= point.deviation_limit, (name, t_pd, V, s)
