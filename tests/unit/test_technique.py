"""Pilot technique, engine-failure mode, runway state and the governing run's peaks (issue 12 items 1, 2, 5, 8).

Each setting is checked so that ignoring it fails: hand calculations on the compiled functions, and
the expected trends of V_MCG on the twin jet (``campaigns/aircraft/twinjet.yaml``, 60 t, 25 % MAC,
t_pd 1 s, sea level ISA, right engine failed; baseline V_MCG 53.44 m/s).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from flighttest import GroundConditions, load_aircraft
from flighttest.aircraft import Aircraft
from flighttest.ground import balance_vmcg, find_vmcg, simulate_engine_failure
from flighttest.ground.forces import engine_thrust, spool_down_remaining
from flighttest.ground.integrate import SETTLED, _ramp_time, _spool_settled
from flighttest.ground.packed import pack_tables
from flighttest.ground.parameters import build_model
from flighttest.ground.pilot import (BEFORE_REACTION, FULL_RUDDER, aileron_command, elevator_command, nose_load_elevator,
                                     rudder_command)
from flighttest.ground.step import _lag_ramp

TWIN = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "twinjet.yaml"
NO_TABLES = pack_tables(SimpleNamespace())  # no rudder schedule
BASE = GroundConditions(mass=60_000.0, cg=0.25, t_pd=1.0, failed_engine="right")
DEG = math.radians(1.0)


def twin_with(**sections) -> Aircraft:
    """The twin jet file with the given sections' keys replaced (values as written; None removes a key)."""
    data = yaml.safe_load(TWIN.read_text())
    for section, values in sections.items():
        if not isinstance(values, dict):
            data[section] = values
            continue
        for key, value in values.items():
            if value is None:
                data[section].pop(key, None)
            else:
                data.setdefault(section, {})[key] = value
    return Aircraft.model_validate(data)


#: The twin jet with an idle thrust (6 kN, about 5 % of static: an estimate) and a pedal-force relation
#: (10 N per deg of rudder at 2 kPa).
EXTRAS = {"propulsion": {"idle_thrust": "6 kN"},
          "controls": {"pedal_force": {"gradient": "10 N/deg", "dynamic_pressure": "2 kPa"}}}


def twin_plus(**sections) -> Aircraft:
    merged = {k: dict(v) for k, v in EXTRAS.items()}
    for k, v in sections.items():
        merged.setdefault(k, {}).update(v) if isinstance(v, dict) else merged.__setitem__(k, v)
    return twin_with(**merged)


@pytest.fixture(scope="module")
def twin():
    return twin_plus()


@pytest.fixture(scope="module")
def baseline(twin):
    return find_vmcg(twin, BASE)


def vmcg(aircraft, **changes):
    return find_vmcg(aircraft, dataclasses.replace(BASE, **changes))


def params(aircraft, **changes):
    return build_model(aircraft, dataclasses.replace(BASE, **changes), "right").params


# --- rudder input -----------------------------------------------------------------------------------

def test_ramp_command_by_hand(twin):
    p = params(twin, rudder_input="ramp", rudder_rate=60 * DEG)
    # right engine failed: full rudder trailing edge left, +30 deg; the ramp from 0 at 60 deg/s from t_pd = 1 s
    x = (0.0, 50.0, 0.0, 0.0, 1e6, 0.0)  # y_e, V_k, chi_p, r, qSb, N_other (the recovery law's)
    assert rudder_command(BEFORE_REACTION, 0.5, 2000.0, *x, p, NO_TABLES) == 0.0
    assert rudder_command(FULL_RUDDER, 1.1, 2000.0, *x, p, NO_TABLES) == pytest.approx(6.0 * DEG,
                                                                                                  rel=1e-12)
    assert rudder_command(FULL_RUDDER, 1.6, 2000.0, *x, p, NO_TABLES) == pytest.approx(30.0 * DEG,
                                                                                                  rel=1e-12)
    step = params(twin)
    assert rudder_command(FULL_RUDDER, 1.1, 2000.0, *x, step, NO_TABLES) == pytest.approx(30.0 * DEG)


def test_ramp_rudder_deflection_at_t_pd_plus_0_1_s_is_the_lagged_ramp(twin):
    # Command s (t - t_pd), lag T_r = 0.15 s: delta(0.1 s) = s (0.1 - T + T exp(-0.1 / T)) = 1.6208 deg
    s, T = 60 * DEG, 0.15
    expected = s * (0.1 - T + T * math.exp(-0.1 / T))
    c = dataclasses.replace(BASE, rudder_input="ramp", rudder_rate=s, integration_step=0.01)
    h = simulate_engine_failure(twin, c, 50.0).history
    i = int(np.argmin(np.abs(h.t - 1.1)))
    assert h.t[i] == pytest.approx(1.1, abs=1e-9)
    assert h.delta_r[i] == pytest.approx(expected, rel=1e-9)
    assert math.degrees(expected) == pytest.approx(1.6208, abs=1e-4)
    # a step reaches 30 deg (1 - exp(-0.1 / 0.15)) = 14.6 deg by then
    h_step = simulate_engine_failure(twin, dataclasses.replace(c, rudder_input="step"), 50.0).history
    assert math.degrees(h_step.delta_r[i]) == pytest.approx(30 * (1 - math.exp(-0.1 / T)), rel=1e-9)


def test_ramp_lag_past_the_end_of_the_ramp():
    # A ramp of 0.5 rad at 1 rad/s, lag 0.1 s, after 0.8 s: at 0.5 s delta = 0.5 - 0.1 + 0.1 e^-5, then
    # the constant-command lag for 0.3 s.
    d_end = 0.4 + 0.1 * math.exp(-5.0)
    expected = 0.5 + (d_end - 0.5) * math.exp(-3.0)
    assert _lag_ramp(0.0, 0.0, 1.0, 0.5, 0.8, 0.1) == pytest.approx(expected, rel=1e-12)
    assert _lag_ramp(0.0, 0.0, -1.0, -0.5, 0.8, 0.1) == pytest.approx(-expected, rel=1e-12)


def test_a_ramp_rudder_raises_vmcg_and_a_slower_one_more(twin, baseline):
    fast = vmcg(twin, rudder_input="ramp", rudder_rate=1.0)
    slower = vmcg(twin, rudder_input="ramp", rudder_rate=50 * DEG)
    assert fast.V_mcg > baseline.V_mcg + 5.0  # 61.06 against 53.44 m/s
    assert slower.status != "ok" or slower.V_mcg > fast.V_mcg


def test_completed_recovery_waits_for_the_ramp(twin):
    p = params(twin, rudder_input="ramp", rudder_rate=60 * DEG)
    assert _ramp_time(p) == pytest.approx(0.5, rel=1e-12)  # 30 deg at 60 deg/s
    assert _ramp_time(params(twin)) == 0.0


# --- elevator and aileron laws ----------------------------------------------------------------------

def test_elevator_laws_by_hand(twin):
    hold = params(twin, elevator_law="unload_nose_wheel")
    wheel_load, M0, M_de = 5e5, 1e5, -2e6
    # x_m = 17.71 - 16.6475 = 1.0625 m, x_n = 11.5775 m, h mu = 0.058 m: the pitch balance needs
    # (1.1205 x 5e5 - 12.64 x 0.03 x 5e5) = 370,650 N m, so delta_e = (370,650 - 1e5) / -2e6 = -0.135325 rad
    de_hold = nose_load_elevator(wheel_load, M0, M_de, hold)
    assert de_hold == pytest.approx(-0.135325, rel=1e-9)
    assert elevator_command(wheel_load, M0, M_de, hold) == pytest.approx(de_hold, rel=1e-12)
    # forward stick: neutral while the neutral elevator leaves more than the minimum on the nose wheel (the hold
    # deflection is then aft, < 0), else the hold deflection
    fwd = params(twin, elevator_law="forward_stick")
    assert de_hold < 0 and elevator_command(wheel_load, M0, M_de, fwd) == 0.0
    M0_nose_up = 6e5  # a nose-up moment unloads the nose wheel: forward stick (370,650 - 6e5) / -2e6 = 0.114675 rad
    de_push = nose_load_elevator(wheel_load, M0_nose_up, M_de, fwd)
    assert de_push == pytest.approx(0.114675, rel=1e-9) and elevator_command(wheel_load, M0_nose_up, M_de, fwd) == pytest.approx(de_push, rel=1e-12)
    fixed = params(twin, elevator_law="fixed")._replace(elevator_fixed=0.05)
    assert elevator_command(wheel_load, M0_nose_up, M_de, fixed) == 0.05


def test_a_fixed_elevator_stays_at_its_pre_cut_value_and_changes_vmcg(twin):
    c = dataclasses.replace(BASE, elevator_law="fixed")
    h = simulate_engine_failure(twin, c, 55.0).history
    assert np.ptp(h.delta_e) == 0.0
    unload = dataclasses.replace(BASE, elevator_law="unload_nose_wheel")
    h_unload = simulate_engine_failure(twin, unload, 55.0).history
    assert h.delta_e[0] == pytest.approx(h_unload.delta_e[0], rel=1e-12)  # the pre-cut nose-load elevator
    assert np.ptp(h_unload.delta_e) > 1 * DEG  # while the nose-load law moves it
    fixed = vmcg(twin, elevator_law="fixed")
    assert abs(fixed.V_mcg - vmcg(twin, elevator_law="unload_nose_wheel").V_mcg) > 0.3  # 53.94 against 53.44 m/s


def test_forward_stick_is_the_default_and_never_pulls(twin, baseline):
    # HUANG eq. 23: neutral while the nose wheel keeps more than its minimum load (25 % MAC: it does), so
    # the default pilot leaves the elevator alone where unload_nose_wheel pulls it aft.
    assert params(twin).elevator_law == params(twin, elevator_law="forward_stick").elevator_law
    h = simulate_engine_failure(twin, BASE, 55.0).history
    assert np.all(h.delta_e == 0.0)
    assert simulate_engine_failure(twin, dataclasses.replace(BASE, elevator_law="unload_nose_wheel"),
                                   55.0).history.delta_e.min() < -1 * DEG
    assert baseline.V_mcg != pytest.approx(vmcg(twin, elevator_law="unload_nose_wheel").V_mcg, abs=0.3)


def test_forward_stick_pushes_where_the_nose_would_unload(twin):
    # At 35 % MAC the CG is 0.9 m nearer the main gear: with the elevator neutral the nose wheel would
    # carry less than 3 % of the load on the wheels, so the pilot pushes (trailing edge down) and holds
    # it at 3 %; forward only, never aft.
    aft = dataclasses.replace(BASE, cg=0.35)
    h = simulate_engine_failure(twin, aft, 50.0).history
    assert h.delta_e.min() >= 0.0 and h.delta_e.max() > 5 * DEG
    pushed = h.delta_e > 1 * DEG
    wheels = h.N_main_left + h.N_main_right + h.N_nose
    share = h.N_nose[pushed] / wheels[pushed]
    assert share == pytest.approx(0.03, abs=0.004)  # held at the minimum (behind the lag just after the cut)
    neutral = simulate_engine_failure(twin, dataclasses.replace(aft, elevator_law="fixed"), 50.0).history
    assert np.min(neutral.N_nose / (neutral.N_main_left + neutral.N_main_right + neutral.N_nose)) < 0.03


def test_neutral_aileron(twin):
    p = params(twin, aileron_law="neutral")
    assert aileron_command(True, 1e6, 3e4, p) == 0.0
    assert aileron_command(True, 1e6, 3e4, params(twin)) == pytest.approx(-3e4 / (1e6 * 0.10))
    h = simulate_engine_failure(twin, dataclasses.replace(BASE, aileron_law="neutral"), 55.0).history
    assert np.all(h.delta_a == 0.0)
    assert np.ptp(simulate_engine_failure(twin, BASE, 55.0).history.delta_a) > 0.1 * DEG


def test_the_aircraft_files_pilot_section_sets_the_defaults(twin):
    pilot = {"rudder_input": "ramp", "rudder_rate": "60 deg/s", "elevator_law": "fixed", "aileron_law": "neutral"}
    a = twin_plus(pilot=pilot)
    p = build_model(a, BASE, "right").params
    assert (p.rudder_input, p.rudder_rate, p.elevator_law, p.aileron_law) == (1, pytest.approx(60 * DEG), 1, 1)
    p = build_model(a, dataclasses.replace(BASE, rudder_input="step", aileron_law="wings_level"), "right").params
    assert (p.rudder_input, p.elevator_law, p.aileron_law) == (0, 1, 0)  # the point's own laws win


@pytest.mark.parametrize("changes, aero, words", [
    ({"elevator_law": "hold_nose_load"}, {"C_m_de": "0 1/rad"},
     "elevator_law: elevator_law unload_nose_wheel moves the elevator"),
    ({"elevator_law": "forward_stick"}, {"C_m_de": "0 1/rad"}, "aerodynamics.ground_run.C_m_de is 0"),
    ({}, {"C_l_da": "0 1/rad"}, "aileron_law: aileron_law wings_level needs aerodynamics.ground_run.C_l_da"),
    ({"rudder_input": "ramp"}, {}, "rudder_rate: rudder_input ramp needs a positive rudder_rate"),
    ({"engine_failure": "idle"}, {}, "engine_failure idle needs propulsion.idle_thrust"),
    ({"elevator_law": "up"}, {}, "elevator_law: expected one of unload_nose_wheel, fixed, forward_stick"),
    ({"recovery_law": "loop"}, {}, "recovery_law: expected one of track_centerline, hold_full_rudder"),
    ({}, {"C_n_dr": "0 1/rad"}, "recovery_law: recovery_law track_centerline steers with the rudder"),
])
def test_impossible_laws_are_refused_naming_the_field(changes, aero, words):
    data = yaml.safe_load(TWIN.read_text())
    data["aerodynamics"]["ground_run"].update(aero)
    a = Aircraft.model_validate(data)
    with pytest.raises(ValueError, match=words):
        build_model(a, dataclasses.replace(BASE, **changes), "right")


def test_fixed_elevator_and_neutral_aileron_work_without_those_coefficients():
    data = yaml.safe_load(TWIN.read_text())
    data["aerodynamics"]["ground_run"]["C_m_de"] = "0 1/rad"
    a = Aircraft.model_validate(data)
    r = find_vmcg(a, dataclasses.replace(BASE, elevator_law="fixed"))
    assert r.status == "ok" and np.all(r.governing.history.delta_e == 0.0)


# --- engine failure ---------------------------------------------------------------------------------

def test_failed_engine_thrust_by_hand(twin):
    p = params(twin, engine_failure="idle")
    tables = build_model(twin, BASE, "right").packed
    # T_i0 at 50 m/s, sea level: 120 kN (1 - 0.003 x 50 + 5e-6 x 2500) = 103.5 kN; idle 6 kN;
    # after one time constant (0.6 s): 6 + 97.5 e^-1 kN
    T = engine_thrust(1, 0.6, 50.0, 1531.25, p, tables)
    assert T == pytest.approx(6000.0 + 97500.0 * math.exp(-1.0), rel=1e-12)
    assert engine_thrust(1, math.inf, 50.0, 1531.25, p, tables) == pytest.approx(6000.0)
    # fuel cut: to windmilling drag 0.1934 d^2 / S x q S = 0.1934 x 1.73^2 x 1531.25 = 886.3 N
    drag = 0.1934 * 1.73**2 * 1531.25
    assert engine_thrust(1, math.inf, 50.0, 1531.25, params(twin), tables) == pytest.approx(-drag, rel=1e-12)


def test_idle_thrust_scales_with_density(twin):
    p = build_model(twin, dataclasses.replace(BASE, altitude=1500.0, engine_failure="idle"), "right").params
    sigma = p.air_density / 1.225
    assert p.idle_thrust == pytest.approx(6000.0 * sigma, rel=1e-4)


def test_idle_lowers_vmcg_and_the_balance_uses_the_same_end_state(twin, baseline):
    idle = vmcg(twin, engine_failure="idle")
    assert idle.V_mcg < baseline.V_mcg - 1.0  # 50.81 against 53.44 m/s
    b_idle = balance_vmcg(twin, dataclasses.replace(BASE, engine_failure="idle"))
    b_cut = balance_vmcg(twin, BASE)
    assert b_idle.V_mcg < b_cut.V_mcg - 1.0  # 53.58 against 55.37 m/s


def spooling(table):
    return twin_plus(propulsion={"idle_thrust": "6 kN", "spool_down_time_constant": None, "spool_down": table})


def test_spool_down_table(twin):
    a = spooling({"time": ["0 s", "0.5 s", "1 s", "2 s"], "thrust_fraction": [1.0, 0.4, 0.1, 0.0]})
    model = build_model(a, BASE, "right")
    p, tables = model.params, model.packed
    assert spool_down_remaining(0.75, p, tables) == pytest.approx(0.25)
    assert spool_down_remaining(5.0, p, tables) == 0.0
    # the remaining fraction falls to SETTLED (5 %) halfway between 1 s (0.1) and 2 s (0): 1.5 s
    assert _spool_settled(p, tables, math.log(1 / SETTLED)) == pytest.approx(1.5)
    # a table of exp(-t / 0.6) gives the time constant's V_MCG
    t = np.linspace(0.0, 6.0, 601)
    f = np.exp(-t / 0.6)
    f[-1] = 0.0
    r = find_vmcg(spooling({"time": [f"{x} s" for x in t], "thrust_fraction": list(f)}), BASE)
    assert r.V_mcg == pytest.approx(find_vmcg(twin, BASE).V_mcg, abs=0.15)
    with pytest.raises(ValueError, match="cannot override it"):
        build_model(a, dataclasses.replace(BASE, spool_down_time_constant=1.0), "right")


def test_spool_down_table_is_validated():
    with pytest.raises(ValueError, match="end at 0"):
        spooling({"time": ["0 s", "1 s"], "thrust_fraction": [1.0, 0.2]})
    with pytest.raises(ValueError, match="must not increase"):
        spooling({"time": ["0 s", "1 s", "2 s", "3 s"], "thrust_fraction": [1.0, 0.1, 0.2, 0.0]})
    with pytest.raises(ValueError, match="exactly one of spool_down_time_constant and spool_down"):
        twin_with(propulsion={"spool_down_time_constant": None})


def test_thrust_scales(twin, baseline):
    engines = yaml.safe_load(TWIN.read_text())["engines"]
    engines[0]["thrust_scale"] = 1.05
    model = build_model(twin_plus(engines=engines), dataclasses.replace(BASE, thrust_scale=1.02), "right")
    assert list(model.tables.thrust_scale) == pytest.approx([1.05 * 1.02, 1.02])
    # engine 0 (left, live) at 50 m/s: 1.071 x 103.5 kN
    assert engine_thrust(0, 1.0, 50.0, 1531.25, model.params, model.packed) == pytest.approx(1.071 * 103500.0)
    assert vmcg(twin, thrust_scale=1.05).V_mcg > baseline.V_mcg + 1.0  # 55.12 against 53.44 m/s


def test_time_constant_overrides(twin, baseline):
    slow_spool = vmcg(twin, spool_down_time_constant=1.2)
    assert slow_spool.V_mcg == find_vmcg(twin_plus(propulsion={"spool_down_time_constant": "1.2 s"}), BASE).V_mcg
    assert slow_spool.V_mcg < baseline.V_mcg - 5.0  # 44.88 m/s
    slow_rudder = vmcg(twin, rudder_time_constant=0.3)
    assert slow_rudder.V_mcg == find_vmcg(twin_plus(controls={"rudder_time_constant": "0.3 s"}), BASE).V_mcg
    assert slow_rudder.V_mcg > baseline.V_mcg + 2.0  # 56.94 m/s


# --- runway -----------------------------------------------------------------------------------------

def test_runway_friction_factor_scales_the_side_force_curve_only(twin, baseline):
    dry = build_model(twin, BASE, "right")
    wet = build_model(twin, dataclasses.replace(BASE, runway_friction_factor=0.5), "right")
    assert np.array_equal(wet.tables.tire_K, 0.5 * dry.tables.tire_K)
    assert wet.params.rolling_friction == dry.params.rolling_friction  # rolling resistance is not lower when wet
    assert vmcg(twin, runway_friction_factor=0.5).V_mcg > baseline.V_mcg + 0.3  # 54.19 against 53.44 m/s


# --- peaks of the governing run ---------------------------------------------------------------------

def test_peaks_of_the_governing_run(twin, baseline):
    p, h = baseline.peaks, baseline.governing.history
    # V1(MCG): the airspeed at the 25.107(a)(2) interval, 1 s by default (here t_pd is 1 s too: a grid point)
    i = int(np.argmin(np.abs(h.t - 1.0)))
    assert h.t[i] == pytest.approx(1.0, abs=1e-9)
    assert p.V1_mcg == pytest.approx(h.V_cas[i], rel=1e-12) and p.V1_mcg > baseline.V_mcg + 1.0
    assert p.v1_recognition_time == 1.0
    assert p.rudder == pytest.approx(30 * DEG, rel=1e-3)  # full rudder reached
    assert p.heading == pytest.approx(np.max(np.abs(h.psi))) and p.heading > 0
    assert p.yaw_rate == pytest.approx(np.max(np.abs(h.r)))
    assert p.beta_k == pytest.approx(np.max(np.abs(h.beta_k)))
    assert p.min_nose_wheel_load == pytest.approx(h.N_nose.min()) and p.min_nose_wheel_load > 0
    # pedal force 10 N/deg x |rudder command| x q / 2 kPa; the command is full rudder (30 deg) up to t1, which
    # the deflection reaches behind its lag: at q = 0.5 rho V^2 at V ~ V_MCG it is 30 x 10 x q / 2000 ~ 250 N
    tas = h.V_cas  # sea level ISA: CAS = TAS
    q = 0.5 * 1.225 * tas**2
    upto = h.t <= baseline.governing.summary.t_takeover
    assert p.pedal_force == pytest.approx(np.max(10.0 * 30.0 * q[upto] / 2000.0), rel=2e-3)
    assert 200 < p.pedal_force < 400 and p.pedal_force_limit == 667.0
    d = baseline.to_dict()["peaks"]
    assert d["V1_mcg"] == p.V1_mcg and d["pedal_force"] == p.pedal_force and d["pedal_force_limit"] == 667.0
    plain = find_vmcg(load_aircraft(TWIN), BASE).peaks
    assert plain.pedal_force is None and plain.pedal_force_limit is None  # no relation in the file
