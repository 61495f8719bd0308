"""The pilot laws of HUANG 2011 (eqs 21-23), each against a hand calculation on the example aircraft.

Hand values from ``campaigns/aircraft/huang2011-4eng.yaml`` at 25 % MAC: CG station
11.02 + 0.25 x 3.45 = 11.8825 m, so the main gear is x_m = 13.08 - 11.8825 = 1.1975 m aft and the
nose gear x_n = 11.8825 - 3.50 = 8.3825 m forward of the CG; CG height 3.0 m, rolling friction
0.02, nose-wheel load 3 %, rudder limit 25 deg, aileron and elevator limits 20 deg, C_l_da 0.15/rad.
"""

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground.packed import pack_tables
from flighttest.ground.parameters import build_model
from flighttest.ground.pilot import (BEFORE_REACTION, FULL_RUDDER, RECOVERY, aileron_command, centerline_rudder,
                                     elevator_command, full_rudder, rudder_command, tire_time)

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"
NO_TABLES = pack_tables(SimpleNamespace())  # no rudder schedule


def schedule(q, limit):
    """Tables with the rudder-limit schedule ``limit`` [rad] against ``q`` [Pa]."""
    return pack_tables(SimpleNamespace(rudder_schedule_q=np.array(q), rudder_schedule_limit=np.array(limit)))


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(AIRCRAFT)


def params_for(aircraft, engine):
    return build_model(aircraft, GroundConditions(mass=54_000, cg=0.25), engine).params


def test_hand_geometry_of_the_example_airplane(aircraft):
    p = params_for(aircraft, "right_outboard")
    assert p.main_gear_arm == pytest.approx(1.1975, abs=1e-12)
    assert p.nose_gear_arm == pytest.approx(8.3825, abs=1e-12)


@pytest.mark.parametrize("engine, sign", [("right_outboard", 1.0), ("left_outboard", -1.0)])
def test_rudder_is_trim_before_the_reaction_then_full_away_from_the_failed_engine(aircraft, engine, sign):
    p = params_for(aircraft, engine)
    state = (3.0, 40.0, 0.01, -0.02, 1e6, 0.0)  # y_e, V_k, chi_p, r, qSb, N_other: unused before t1
    assert rudder_command(BEFORE_REACTION, 0.5, 2000.0, *state, p, NO_TABLES) == 0.0  # no trim
    # right engine failed: the nose swings right, the pilot yaws left with trailing edge left (+)
    assert rudder_command(FULL_RUDDER, 2.0, 2000.0, *state, p, NO_TABLES) == pytest.approx(
        sign * math.radians(25.0))
    # hold_full_rudder keeps it after t1
    held = p._replace(recovery_law=1)
    assert rudder_command(RECOVERY, 9.0, 2000.0, *state, held, NO_TABLES) == pytest.approx(
        sign * math.radians(25.0))


def test_full_rudder_follows_the_pedal_force_schedule_below_the_limit(aircraft):
    p = params_for(aircraft, "right_outboard")
    q, limit = np.array([1000.0, 3000.0]), np.array([0.40, 0.20])
    assert full_rudder(500.0, p, schedule(q, limit)) == pytest.approx(0.40)  # below the table: its first value
    assert full_rudder(2000.0, p, schedule(q, limit)) == pytest.approx(0.30)  # halfway: (0.40 + 0.20) / 2
    assert full_rudder(5000.0, p, schedule(q, limit)) == pytest.approx(0.20)
    assert full_rudder(0.0, p, schedule([0.0, 1.0], [1.0, 1.0])) == pytest.approx(math.radians(25.0))


def test_aileron_cancels_the_rolling_moment_within_its_limit(aircraft):
    p = params_for(aircraft, "right_outboard")
    # delta_a = -L / (q S b C_l_da) = -3e4 / (1e6 x 0.15) = -0.2 rad
    assert aileron_command(True, 1e6, 3e4, p) == pytest.approx(-0.2)
    assert aileron_command(True, 1e6, -1e5, p) == pytest.approx(math.radians(20.0))  # 0.667 rad: at the limit
    assert aileron_command(False, 1e6, 3e4, p) == 0.0  # before the reaction
    assert aileron_command(True, 0.0, 3e4, p) == 0.0  # no airspeed, no aileron


def test_elevator_holds_the_nose_wheel_load_from_the_pitch_balance(aircraft):
    p = params_for(aircraft, "right_outboard")._replace(elevator_law=0)  # unload_nose_wheel
    # (x_m + h mu) N - (x_m + x_n) 0.03 N = 1.2575 x 5e5 - 9.58 x 1.5e4 = 485050 N m;
    # delta_e = (485050 - 1e5) / (-2e6) = -0.192525 rad
    assert elevator_command(5e5, 1e5, -2e6, p) == pytest.approx(-0.192525, abs=1e-12)
    assert elevator_command(5e5, 1e5, -2e5, p) == pytest.approx(-math.radians(20.0))  # -1.9 rad: at the limit
    assert elevator_command(5e5, 1e5, 0.0, p) == 0.0  # no elevator power (zero airspeed): neutral


def test_pedal_force_limits_full_rudder_at_the_current_dynamic_pressure(aircraft):
    # F = gradient |delta_r| q / q_ref: 20 N/deg at 2.2 kPa and a 667 N limit allow
    # 667 / (20 x q / 2200) deg: 29.2 deg at 2.5 kPa (the 25 deg stop wins), 14.67 deg at 5 kPa.
    p = params_for(aircraft, "right_outboard")
    assert p.pedal_limited_rudder == math.inf  # no relation in the file
    assert full_rudder(5000.0, p, NO_TABLES) == pytest.approx(math.radians(25.0))
    twin = load_aircraft(AIRCRAFT.parent / "twinjet.yaml")
    from flighttest.aircraft.pilot import PedalForce

    pedal = PedalForce.model_validate({"gradient": "20 N/deg", "dynamic_pressure": "2.2 kPa"})
    relation = twin.controls.model_copy(update={"pedal_force": pedal})
    felt = twin.model_copy(update={"controls": relation})
    for limit in (667.0, 800.7):  # cs25, and the mil rule set's 180 lbf
        q = build_model(felt, GroundConditions(mass=60_000, cg=0.25, pedal_force_limit=limit), "right").params
        assert q.pedal_limited_rudder == pytest.approx(math.radians(limit * 2200.0 / 20.0))
        assert full_rudder(5000.0, q, NO_TABLES) == pytest.approx(
            math.radians(limit * 2200.0 / (20.0 * 5000.0)))
    assert full_rudder(2500.0, q, NO_TABLES) == pytest.approx(twin.controls.rudder_limit)


def test_centerline_rudder_by_hand(aircraft):
    # Gains aim 4 s, track 0.8 s, yaw rate 0.5 s; I_z 2.6e6 kg m^2, C_n_dr -0.1874/rad; chi_p the track the
    # path is turning to.
    p = params_for(aircraft, "right_outboard")
    assert (p.aim_time, p.track_time_constant, p.yaw_rate_time_constant) == (4.0, 0.8, 0.5)
    y, V, chi_p, r, qSb, N_other = 8.0, 50.0, -0.03, -0.05, 5e7, -2e5
    chi_c = -math.atan(8.0 / 200.0)
    r_c = (chi_c - chi_p) / 0.8
    rdot_c = (r_c - r) / 0.5
    hand = (p.yaw_inertia * rdot_c - N_other) / (qSb * p.C_n_dr)
    assert p.yaw_inertia == pytest.approx(2.6e6)
    full = math.radians(25.0)
    assert centerline_rudder(y, V, chi_p, r, qSb, N_other, full, p) == pytest.approx(hand, rel=1e-12)
    assert abs(hand) < full
    # the same in phase 2 through rudder_command; clipped to full rudder
    assert rudder_command(RECOVERY, 9.0, 2000.0, y, V, chi_p, r, qSb, N_other, p, NO_TABLES) == pytest.approx(hand, rel=1e-12)
    assert centerline_rudder(y, V, chi_p, r, qSb / 100.0, N_other, full, p) == pytest.approx(-full)
    # mirror: a left engine failed, the deviation left, the same rudder mirrored
    q = params_for(aircraft, "left_outboard")
    assert centerline_rudder(-y, V, -chi_p, -r, qSb, -N_other, full, q) == pytest.approx(-hand, rel=1e-12)


def test_tire_time_by_hand(aircraft):
    # T_t = m V / (K(0) N): 54 t at 50 m/s on 430 kN of wheel load, K(0) = 0.134/deg = 7.678/rad: 0.818 s;
    # a wet runway (factor 0.3) triples it.
    p = params_for(aircraft, "right_outboard")
    def tire(K):
        return pack_tables(SimpleNamespace(tire_slip=np.array([0.0, 0.1]), tire_K=np.array([K, 0.5 * K])))

    K = math.degrees(0.134)
    assert tire_time(50.0, 4.3e5, p, tire(K)) == pytest.approx(54_000 * 50.0 / (7.6776 * 4.3e5), rel=1e-4)
    assert tire_time(50.0, 4.3e5, p, tire(0.3 * K)) == pytest.approx(tire_time(50.0, 4.3e5, p, tire(K)) / 0.3)
    assert tire_time(50.0, 0.0, p, tire(K)) == 0.0
