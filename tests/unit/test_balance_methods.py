"""The three balance-equation variants: each selectable, each what its name says (HUANG 2011 sec. 7)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from flighttest.aircraft import load_aircraft
from flighttest.core.atmosphere import cas_to_tas
from flighttest.core.conditions import GroundConditions
from flighttest.ground import balance_vmcg
from flighttest.ground.balance import METHODS, balance_residual
from flighttest.ground.forces import forces_and_moments
from flighttest.ground.parameters import build_model
from flighttest.ground.pilot import aileron_command, elevator_command

ROOT = Path(__file__).resolve().parents[2]
TWIN = load_aircraft(ROOT / "campaigns/aircraft/twinjet.yaml")
POINT = GroundConditions(mass=60000.0, cg=0.25, t_pd=1.0, failed_engine="right")


@pytest.fixture(scope="module")
def results():
    return {m: balance_vmcg(TWIN, dataclasses.replace(POINT, balance_method=m)) for m in METHODS}


def test_each_method_is_selected_by_the_conditions(results):
    assert [results[m].method for m in METHODS] == list(METHODS)
    assert all(r.status == "ok" for r in results.values())
    speeds = [results[m].V_mcg for m in METHODS]
    assert len({round(v, 3) for v in speeds}) == 3, speeds  # three different balances


def test_path_axis_balances_every_force_normal_to_the_path(results):
    """At its V_MCG and beta_k, the force across the path and the yawing moment vanish; the body-y
    side force alone does not (the thrust's component across the path balances part of it)."""
    r = results["path_axis"]
    model = build_model(TWIN, dataclasses.replace(POINT, balance_method="path_axis"), "right")
    V_a = float(cas_to_tas(r.V_mcg, model.atmosphere))
    residual, beta, delta_r = balance_residual(model, V_a, "path_axis")
    assert residual == pytest.approx(0.0, abs=50.0)  # N m, of moments of order 1e6
    assert beta == pytest.approx(r.beta_k, abs=1e-3)
    p = model.params

    thrust = np.zeros(2)
    off = forces_and_moments(math.inf, V_a, beta, 0.0, V_a, beta, delta_r, 0.0, 0.0, p, model.packed, False, thrust)
    q = 0.5 * p.air_density * V_a * V_a
    da = aileron_command(True, q * p.wing_area * p.span, off.L_without_aileron, p)
    on = forces_and_moments(math.inf, V_a, beta, 0.0, V_a, beta, delta_r, da,
                            elevator_command(off.wheel_load, off.M_0, off.M_de, p), p, model.packed, True, thrust)
    across = -on.F_x * math.sin(beta) + on.F_y * math.cos(beta)
    assert abs(across) < 1e-6 * p.mass * p.gravity
    assert abs(on.side_force + on.F_y_wheels) > 100.0 * max(abs(across), 1.0)  # not the body-axis balance


def test_an_unknown_method_is_refused():
    with pytest.raises(ValueError, match="unknown balance method"):
        balance_vmcg(TWIN, dataclasses.replace(POINT, balance_method="sideways"))
