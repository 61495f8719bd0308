"""The ground-run forces (flighttest.ground.forces) function by function, against hand calculations.

Each test sets the parameters it reads to round numbers (on the example aircraft's parameter
tuple) and writes out the arithmetic it expects.
"""

import math
from pathlib import Path

import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground.forces import aerodynamics, airflow, gear_loads, tire_side_force_ratio
from flighttest.ground.parameters import build_model

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"
DEG = math.pi / 180.0


@pytest.fixture(scope="module")
def model():
    return build_model(load_aircraft(AIRCRAFT), GroundConditions(mass=54e3, cg=0.25, failed_engine="right_outboard"),
                       "right_outboard")


@pytest.fixture(scope="module")
def tire(model):
    return model.tables.tire_slip, model.tables.tire_K


@pytest.fixture(scope="module")
def tables(model):
    return model.packed


def test_airflow_in_a_headwind_and_a_crosswind(model):
    p = model.params
    # wind_x is the wind's velocity along the runway (a 5 m/s headwind: -5): V_a = 50 + 5.
    V_a, beta = airflow(50.0, 0.0, 0.0, p._replace(wind_x=-5.0, wind_y=0.0))
    assert V_a == pytest.approx(55.0, rel=1e-12) and beta == 0.0
    # Wind from the right at 10 m/s (blowing toward -y): u = 50, v = +10, V_a = sqrt(2600) = 50.990 m/s,
    # beta = asin(10 / 50.990) = 11.31 deg, positive: the air comes from the right of the nose.
    V_a, beta = airflow(50.0, 0.0, 0.0, p._replace(wind_x=0.0, wind_y=-10.0))
    assert V_a == pytest.approx(math.sqrt(2600.0), rel=1e-12)
    assert beta == pytest.approx(math.asin(10.0 / math.sqrt(2600.0)), rel=1e-12) and beta > 0
    # Calm air, nose 0.1 rad right of the path: the air comes from the left, beta = -0.1 rad.
    V_a, beta = airflow(50.0, 0.0, 0.1, p._replace(wind_x=0.0, wind_y=0.0))
    assert V_a == pytest.approx(50.0, rel=1e-12) and beta == pytest.approx(-0.1, rel=1e-12)


def test_aerodynamic_forces_and_moments_have_the_stated_signs(model):
    p = model.params._replace(air_density=1.225, wing_area=100.0, span=40.0, C_D=0.09, C_L=0.55,
                              C_Y_beta=-0.9, C_Y_dr=0.15, C_Y_da=0.0, C_n_beta=0.1, C_n_dr=-0.19, C_n_da=0.0,
                              C_n_r=-0.15, C_l_beta=-0.1, C_l_dr=0.01, C_l_da=0.15)
    # V_a = 40 m/s: q = 0.5 1.225 40^2 = 980 Pa, q S = 98,000 N, q S b = 3,920,000 N m.
    q, D, C, lift, L_A, N_A = aerodynamics(40.0, 0.0, 0.0, 0.0, 0.0, p)
    assert (q, D, C, lift, L_A, N_A) == pytest.approx((980.0, 8820.0, 0.0, 53900.0, 0.0, 0.0), rel=1e-12)
    # Sideslip 0.05 rad (air from the right): C_Y = -0.045 -> C = -4410 N (to the left);
    # C_n = +0.005 -> N_A = +19,600 N m (weathercock: nose right, into the air); C_l = -0.005 -> -19,600 N m.
    _, _, C, _, L_A, N_A = aerodynamics(40.0, 0.05, 0.0, 0.0, 0.0, p)
    assert (C, L_A, N_A) == pytest.approx((-4410.0, -19600.0, 19600.0), rel=1e-12)
    # Rudder 0.2 rad trailing edge left: C_Y = +0.03 -> +2940 N (right); C_n = -0.038 -> N_A = -148,960 N m
    # (nose left); C_l = +0.002 -> +7840 N m.
    _, _, C, _, L_A, N_A = aerodynamics(40.0, 0.0, 0.0, 0.2, 0.0, p)
    assert (C, L_A, N_A) == pytest.approx((2940.0, 7840.0, -148960.0), rel=1e-12)
    # Yaw rate 0.1 rad/s nose right: r b / (2 V_a) = 0.05, C_n = -0.0075 -> N_A = -29,400 N m (damping).
    _, _, _, _, _, N_A = aerodynamics(40.0, 0.0, 0.1, 0.0, 0.0, p)
    assert N_A == pytest.approx(-29400.0, rel=1e-12)
    # Aileron 0.1 rad rolling right: C_l = 0.015 -> L_A = +58,800 N m.
    _, _, _, _, L_A, _ = aerodynamics(40.0, 0.0, 0.0, 0.0, 0.1, p)
    assert L_A == pytest.approx(58800.0, rel=1e-12)


def test_the_tire_curve_interpolates_saturates_and_opposes_the_slip(tables):
    # The example file's table [1/deg] at 4 and 6 deg: 0.1206 and 0.1069. At 4 deg F_y / N = 0.1206 x 4.
    assert tire_side_force_ratio(4.0 * DEG, tables) == pytest.approx(-0.4824, rel=1e-9)
    assert tire_side_force_ratio(-4.0 * DEG, tables) == pytest.approx(0.4824, rel=1e-9)
    # 5 deg, halfway: K = (0.1206 + 0.1069) / 2 = 0.11375 / deg -> 0.56875.
    assert tire_side_force_ratio(5.0 * DEG, tables) == pytest.approx(-0.56875, rel=1e-9)
    # Past the table (20 deg, K 0.0364 / deg) the force stays at its last value 0.728.
    assert tire_side_force_ratio(25.0 * DEG, tables) == pytest.approx(-0.728, rel=1e-9)
    assert tire_side_force_ratio(0.0, tables) == 0.0


def test_the_tire_table_is_the_jsbsim_default_curve(tire):
    # docs/tire_curve.md: F_y / (mu N) = sin(C atan(B b - E (B b - atan(B b)))), B = 0.06 / deg, C = 2.8,
    # E = 1.03, mu = 0.8; the table holds K = F_y / N / b at its slips (4 decimals).
    slip, K = tire
    for s, k in zip(slip / DEG, K * DEG):
        if s == 0.0:
            # The slope at zero, mu C B = 0.1344 / deg; the file holds 0.1340 (0.3 % low, within 1 deg
            # of slip only: the 1 deg entry, 0.1334, is the formula's).
            assert k == pytest.approx(0.8 * 2.8 * 0.06, abs=5e-4)
            continue
        x = 0.06 * s
        expected = 0.8 * math.sin(2.8 * math.atan(x - 1.03 * (x - math.atan(x)))) / s
        assert k == pytest.approx(expected, abs=6e-5), s


def _round(model):
    return model.params._replace(main_gear_arm=1.0, nose_gear_arm=9.0, main_gear_half_track=2.5, cg_height=3.0,
                                 rolling_friction=0.02, nose_wheel_fixed=True)


def test_gear_normal_loads_rolling_straight(model, tables):
    p = _round(model)
    # Pitch: N_n (x_m + x_n) = (x_m + h mu) W - M  ->  N_n = 1.06 x 500,000 / 10 = 53,000 N; N_m = 447,000 N.
    N_L, N_R, N_n, c_L, c_R, c_n = gear_loads(50.0, 0.0, 0.0, 500e3, 0.0, 0.0, 0.0, 0.0, p, tables)
    assert (N_L, N_R, N_n) == pytest.approx((223500.0, 223500.0, 53000.0), rel=1e-12)
    assert c_L == c_R == c_n == 0.0
    # A nose-down moment of 100,000 N m (elevator 0.1 rad x M_de -1e6 N m/rad) loads the nose:
    # N_n = (530,000 + 100,000) / 10 = 63,000 N.
    _, _, N_n, *_ = gear_loads(50.0, 0.0, 0.0, 500e3, 0.0, 0.0, -1e6, 0.1, p, tables)
    assert N_n == pytest.approx(63000.0, rel=1e-12)
    # Roll right 100,000 N m: y_m (N_L - N_R) = -L -> N_L - N_R = -40,000 N: the right gear carries more.
    N_L, N_R, *_ = gear_loads(50.0, 0.0, 0.0, 500e3, 1e5, 0.0, 0.0, 0.0, p, tables)
    assert (N_L, N_R) == pytest.approx((203500.0, 243500.0), rel=1e-12)


def test_gear_side_forces_with_slip_and_yaw_rate(model, tables):
    p = _round(model)
    # Path sideslip 0.05 rad (2.8648 deg), no yaw rate: every wheel slips 0.05 rad to the right;
    # K = 0.1307 + 0.8648 (0.1263 - 0.1307) = 0.126895 / deg -> c = -0.126895 x 2.8648 = -0.36353.
    N_L, N_R, N_n, c_L, c_R, c_n = gear_loads(50.0, 0.05, 0.0, 500e3, 0.0, 0.0, 0.0, 0.0, p, tables)
    s = 0.05 / DEG
    expected = -(0.1307 + (s - 2.0) * (0.1263 - 0.1307)) * s
    assert c_L == pytest.approx(expected, rel=1e-9) and c_R == c_L and c_n == c_L
    assert expected == pytest.approx(-0.36353, abs=1e-5)
    # The side forces at the ground (h below the CG) roll the airplane: the balances still hold.
    h, ym, xm, xn, mu = 3.0, 2.5, 1.0, 9.0, 0.02
    assert ym * (N_L - N_R) - h * (c_L * N_L + c_R * N_R + c_n * N_n) == pytest.approx(0.0, abs=1e-6)
    assert N_L + N_R + N_n == pytest.approx(500e3, rel=1e-12)
    assert -xm * (N_L + N_R) + xn * N_n - h * mu * 500e3 == pytest.approx(0.0, abs=1e-6)
    # Yaw rate 0.1 rad/s nose right, no sideslip, 50 m/s: the nose wheel (9 m ahead) moves right at
    # 0.9 m/s, slip atan(0.9 / 50) = 1.0312 deg -> c_n = -(0.1334 - 0.0312 x 0.0027) x 1.0312 = -0.13748;
    # the main wheels (1 m aft) move left at 0.1 m/s: slip atan2(-0.1, 50 +/- 0.25), force to the right.
    _, _, _, c_L, c_R, c_n = gear_loads(50.0, 0.0, 0.1, 500e3, 0.0, 0.0, 0.0, 0.0, p, tables)
    nose = math.degrees(math.atan2(0.9, 50.0))
    assert c_n == pytest.approx(-(0.1334 + (nose - 1.0) * (0.1307 - 0.1334)) * nose, rel=1e-9)
    assert c_n == pytest.approx(-0.13748, abs=1e-5)
    left, right = math.degrees(math.atan2(-0.1, 50.25)), math.degrees(math.atan2(-0.1, 49.75))
    assert c_L == pytest.approx(-(0.1340 + abs(left) * (0.1334 - 0.1340)) * left, rel=1e-9) and c_L > 0
    assert c_R == pytest.approx(-(0.1340 + abs(right) * (0.1334 - 0.1340)) * right, rel=1e-9) and c_R > c_L
    # A castoring nose wheel carries no side force.
    _, _, _, _, _, c_n = gear_loads(50.0, 0.0, 0.1, 500e3, 0.0, 0.0, 0.0, 0.0, p._replace(nose_wheel_fixed=False),
                                    tables)
    assert c_n == 0.0
