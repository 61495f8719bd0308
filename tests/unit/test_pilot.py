"""The pilot laws of HUANG 2011 (eqs 21-23), each against a hand calculation on the example aircraft.

Hand values from ``campaigns/aircraft/huang2011-4eng.yaml`` at 25 % MAC: CG station
11.02 + 0.25 x 3.45 = 11.8825 m, so the main gear is x_m = 13.08 - 11.8825 = 1.1975 m aft and the
nose gear x_n = 11.8825 - 3.50 = 8.3825 m forward of the CG; CG height 3.0 m, rolling friction
0.02, nose-wheel load 3 %, rudder limit 25 deg, aileron and elevator limits 20 deg, C_l_da 0.15/rad.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground.parameters import build_model
from flighttest.ground.pilot import aileron_command, elevator_command, full_rudder, rudder_command

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"
NO_SCHEDULE = np.zeros(0)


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
    assert rudder_command(False, 0.5, 2000.0, p, NO_SCHEDULE, NO_SCHEDULE) == 0.0  # no crosswind: no trim
    # right engine failed: the nose swings right, the pilot yaws left with trailing edge left (+)
    assert rudder_command(True, 2.0, 2000.0, p, NO_SCHEDULE, NO_SCHEDULE) == pytest.approx(sign * math.radians(25.0))


def test_full_rudder_follows_the_pedal_force_schedule_below_the_limit(aircraft):
    p = params_for(aircraft, "right_outboard")
    q, limit = np.array([1000.0, 3000.0]), np.array([0.40, 0.20])
    assert full_rudder(500.0, p, q, limit) == pytest.approx(0.40)  # below the table: its first value
    assert full_rudder(2000.0, p, q, limit) == pytest.approx(0.30)  # halfway: (0.40 + 0.20) / 2
    assert full_rudder(5000.0, p, q, limit) == pytest.approx(0.20)
    assert full_rudder(0.0, p, np.array([0.0, 1.0]), np.array([1.0, 1.0])) == pytest.approx(math.radians(25.0))


def test_aileron_cancels_the_rolling_moment_within_its_limit(aircraft):
    p = params_for(aircraft, "right_outboard")
    # delta_a = -L / (q S b C_l_da) = -3e4 / (1e6 x 0.15) = -0.2 rad
    assert aileron_command(True, 1e6, 3e4, p) == pytest.approx(-0.2)
    assert aileron_command(True, 1e6, -1e5, p) == pytest.approx(math.radians(20.0))  # 0.667 rad: at the limit
    assert aileron_command(False, 1e6, 3e4, p) == 0.0  # before the reaction
    assert aileron_command(True, 0.0, 3e4, p) == 0.0  # no airspeed, no aileron


def test_elevator_holds_the_nose_wheel_load_from_the_pitch_balance(aircraft):
    p = params_for(aircraft, "right_outboard")
    # (x_m + h mu) N - (x_m + x_n) 0.03 N = 1.2575 x 5e5 - 9.58 x 1.5e4 = 485050 N m;
    # delta_e = (485050 - 1e5) / (-2e6) = -0.192525 rad
    assert elevator_command(5e5, 1e5, -2e6, p) == pytest.approx(-0.192525, abs=1e-12)
    assert elevator_command(5e5, 1e5, -2e5, p) == pytest.approx(-math.radians(20.0))  # -1.9 rad: at the limit
    assert elevator_command(5e5, 1e5, 0.0, p) == 0.0  # no elevator power (zero airspeed): neutral
