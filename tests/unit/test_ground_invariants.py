"""Physical invariants of the ground-run model (flighttest.ground)."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.core.constants import G0
from flighttest.core.critical_engine import mirror_symmetric
from flighttest.core.thrust import point_thrust
from flighttest.ground import find_vmcg, simulate_engine_failure
from flighttest.ground.model import N_STATE, Output, State, derivatives, n_outputs
from flighttest.ground.parameters import build_model
from flighttest.ground.pilot import BEFORE_REACTION

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(AIRCRAFT)


@pytest.fixture
def cond():
    return GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard")


def test_left_and_right_failures_are_mirror_images(aircraft, cond):
    right = simulate_engine_failure(aircraft, cond, 42.0, failed_engine="right_outboard").history
    left = simulate_engine_failure(aircraft, cond, 42.0, failed_engine="left_outboard").history
    assert len(left.t) == len(right.t)
    for odd in ("y", "psi", "chi", "beta_k", "r", "delta_r", "delta_a", "Fy_main_left", "Fy_nose"):
        a, b = getattr(right, odd), getattr(left, odd)
        if odd == "Fy_main_left":
            b = left.Fy_main_right
        assert np.max(np.abs(a + b)) < 1e-9 * max(1.0, np.max(np.abs(a))), odd
    for even in ("x", "V", "N_nose"):
        assert np.allclose(getattr(right, even), getattr(left, even), rtol=0, atol=1e-9)
    assert np.allclose(right.N_main_left, left.N_main_right, rtol=1e-12, atol=1e-6)
    assert np.allclose(right.thrust, left.thrust[:, ::-1], rtol=1e-12, atol=1e-6)
    # The deviation is toward the failed engine: right of the centerline for a right failure.
    assert right.y[-1] > 0 and right.psi[5] > 0


def test_crosswind_trim_holds_the_centerline_with_all_engines(aircraft, cond):
    windy = replace(cond, wind_speed=2.5, wind_from=math.radians(60))
    run = simulate_engine_failure(aircraft, windy, 35.0, failed_engine=None)
    h = run.history
    assert h.delta_r[0] != 0.0 and h.psi[0] != 0.0
    # Trimmed at the cut; the trim drifts off slowly as the speed grows (rudder held, eq. 21).
    assert np.max(np.abs(h.y[h.t < 2.0])) < 0.02


def test_all_engines_running_gives_no_lateral_drift(aircraft, cond):
    run = simulate_engine_failure(aircraft, cond, 30.0, failed_engine=None)
    h = run.history
    assert run.summary.ended_by == "liftoff"
    assert np.max(np.abs(h.y)) < 1e-9
    assert np.max(np.abs(h.psi)) < 1e-12
    assert np.max(np.abs(h.delta_r)) < 1e-12
    assert np.all(np.diff(h.V) > 0)


def test_initial_acceleration_matches_hand_calculation(aircraft, cond):
    # m dV/dt = n T cos(phi_T) - D - mu (m g - L - n T sin(phi_T)) on the centerline, all engines at
    # their available thrust at the instant of the cut (HUANG 2011 eq. 1, x row).
    V = 40.0
    model = build_model(aircraft, cond, "right_outboard")
    prop = aircraft.propulsion
    T = point_thrust(prop, model.atmosphere, cond.altitude)(V)  # sea level ISA: T_0 (1 + k_1 V + k_2 V^2)
    q = 0.5 * model.params.air_density * V**2
    S_ref = aircraft.geometry.wing_area
    ga = aircraft.aerodynamics.ground_run
    n, phi, mu = len(aircraft.engines), prop.installation_angle, aircraft.gear.rolling_friction
    hand = (n * T * math.cos(phi) - ga.C_D * q * S_ref - mu * (cond.mass * G0 - ga.C_L * q * S_ref - n * T * math.sin(phi))) / cond.mass

    s = np.zeros(N_STATE)
    s[State.V_K] = V
    ds, aux = np.zeros(N_STATE), np.zeros(n_outputs(n))
    derivatives(0.0, s, BEFORE_REACTION, model.params, model.packed, ds, aux)
    assert ds[State.V_K] == pytest.approx(hand, rel=1e-12)
    assert ds[State.CHI] == 0.0 and abs(ds[State.R]) < 1e-15  # thrust moments cancel to rounding
    # Loads carry weight less lift and thrust lift, the nose wheel the pilot's light load.
    assert aux[Output.N_MAIN_LEFT] + aux[Output.N_MAIN_RIGHT] + aux[Output.N_NOSE] == pytest.approx(
        cond.mass * G0 - ga.C_L * q * S_ref - n * T * math.sin(phi))


def test_vmcg_does_not_decrease_with_reaction_delay(aircraft):
    speeds = []
    for t_pd in (0.5, 0.8, 1.0, 1.2, 1.5, 1.8, 2.0, 2.2):
        r = find_vmcg(aircraft, GroundConditions(mass=54_000.0, cg=0.25, t_pd=t_pd, failed_engine="right_outboard"))
        speeds.append(math.inf if r.V_mcg is None else r.V_mcg)
    # Non-decreasing to within the search tolerance (0.1 m/s).
    assert all(b >= a - 0.1 for a, b in zip(speeds, speeds[1:])), speeds


def test_halving_the_step_changes_vmcg_by_less_than_5_cm_per_s(aircraft, cond):
    coarse = find_vmcg(aircraft, cond, tolerance=0.005)
    fine = find_vmcg(aircraft, cond, tolerance=0.005, dt=0.01)
    assert abs(coarse.V_mcg - fine.V_mcg) < 0.05


def test_critical_engine_is_the_upwind_outboard_in_a_crosswind(aircraft, cond):
    # A crosswind from the left weathercocks the nose left, the way a left engine failure yaws it:
    # the upwind (left) engine is critical, and "critical" returns the side with the higher V_MCG.
    windy = replace(cond, failed_engine="critical", wind_speed=2.5, wind_from=math.radians(-90))
    both = {e: find_vmcg(aircraft, replace(windy, failed_engine=e)) for e in ("left_outboard", "right_outboard")}
    critical = find_vmcg(aircraft, windy)
    worst = max(both, key=lambda e: both[e].V_mcg or math.inf)
    assert critical.failed_engine == worst
    assert critical.V_mcg == both[worst].V_mcg
    assert worst == "left_outboard"
    assert both["left_outboard"].V_mcg > both["right_outboard"].V_mcg + 0.5


def test_parallel_event_is_where_the_deviation_peaks(aircraft, cond):
    run = simulate_engine_failure(aircraft, cond, 45.0)
    h, s = run.history, run.summary
    assert s.ended_by == "parallel" and s.outcome == "recovered"
    # The path turns parallel inside a step: chi changes sign across t_parallel, and the deviation
    # peaks there (cubic Hermite on y), a little above the largest step-end value; the run continued
    # past it shows the sign change.
    past = simulate_engine_failure(aircraft, cond, 45.0, end="rotation").history
    before, after = past.chi[past.t < s.t_parallel][-1], past.chi[past.t > s.t_parallel][0]
    assert before > 0.0 >= after
    assert s.t_d_max == s.t_parallel
    assert np.max(h.y) <= s.d_max <= np.max(past.y[past.t <= s.t_recovered]) + 1e-3
    # Located inside the step, the peak is the one of a run with 8 times smaller steps to 1 mm.
    fine = simulate_engine_failure(aircraft, cond, 45.0, dt=0.0025, keep_history=False).summary
    assert s.d_max == pytest.approx(fine.d_max, abs=1e-3)
    assert s.t_parallel == pytest.approx(fine.t_parallel, abs=1e-3)


def test_critical_on_a_symmetric_airplane_without_crosswind_is_either_outboard(aircraft, cond):
    calm = replace(cond, failed_engine="critical")
    critical = find_vmcg(aircraft, calm)
    left = find_vmcg(aircraft, replace(cond, failed_engine="left_outboard"))
    right = find_vmcg(aircraft, replace(cond, failed_engine="right_outboard"))
    assert abs(left.V_mcg - right.V_mcg) < 1e-9
    assert critical.failed_engine == "right_outboard" and critical.V_mcg == right.V_mcg
    assert mirror_symmetric(aircraft.engines)


def test_an_instant_reaction_is_the_limit_of_short_delays(aircraft, cond):
    instant = find_vmcg(aircraft, replace(cond, t_pd=0.0))
    short = find_vmcg(aircraft, replace(cond, t_pd=0.02))
    assert instant.status == "ok" and instant.governing.summary.ended_by == "parallel"
    assert instant.governing.history.delta_r[1] > 0.0, "full rudder is commanded from the cut"
    # The limit, to the search's bracket (V_MCG is not monotone in t_pd below about 0.3 s: the pilot's
    # t1 comes while the failed engine still runs down, docs/method.md)
    assert abs(short.V_mcg - instant.V_mcg) <= 2.0 * instant.tolerance


def test_a_failure_before_the_airplane_rolls_is_refused(aircraft, cond):
    with pytest.raises(ValueError, match="ground speed"):
        simulate_engine_failure(aircraft, replace(cond, wind_speed=10.0), 5.0)
