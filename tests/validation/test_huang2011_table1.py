"""Validation against HUANG, WANG and JIA (2011), Table 1 (ISAA 2011, Procedia Engineering).

The example aircraft of the paper (four-engine turboprop, right outboard engine critical, sea
level) is reconstructed in campaigns/aircraft/huang2011-4eng.yaml: published class geometry and
mass, with the unpublished parameters calibrated to Table 1 by tools/calibrate_huang2011.py.

Tolerances: 0.5 m/s (about 1 kt, the Part 60 V_EF acceptance band, REGULATIONS.md) at t_pd = 1
and 1.5 s; 1.0 m/s at t_pd = 2 s, where V_MCG rises steeply with t_pd (10 m/s per 0.5 s) so that
small parameter differences move it more; beta_k 0.3 deg (the paper prints one decimal).
"""

import math
from pathlib import Path

import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import balance_vmcg, find_vmcg

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"


@pytest.fixture(scope="module")
def aircraft():
    return load_aircraft(AIRCRAFT)


def point(t_pd: float) -> GroundConditions:
    # Sea level, ISA, reference mass and CG of the example, right outboard engine failed (section 7).
    return GroundConditions(mass=54_000.0, cg=0.25, t_pd=t_pd, failed_engine="right_outboard")


@pytest.mark.parametrize("t_pd, expected, tol", [(1.0, 34.0, 0.5), (1.5, 39.8, 0.5), (2.0, 50.1, 1.0)])
def test_dynamic_vmcg_table1(aircraft, t_pd, expected, tol):
    result = find_vmcg(aircraft, point(t_pd))
    assert result.status == "ok"
    assert result.V_mcg == pytest.approx(expected, abs=tol)
    # The governing run comes back parallel with d_max at the limit (within the search tolerance).
    assert result.governing.summary.outcome == "recovered"
    assert result.d_max <= 9.0


def test_not_demonstrable_at_2_5_s(aircraft):
    # Section 7: "When t_pd = 2.5 s, this will happen": not parallel again before liftoff.
    result = find_vmcg(aircraft, point(2.5))
    assert result.status == "not_demonstrable"
    assert result.V_mcg is None
    assert result.reason
    assert result.best_d_max > 9.0


def test_balance_method_table1(aircraft):
    result = balance_vmcg(aircraft, point(1.5))
    assert result.status == "ok"
    assert result.V_mcg == pytest.approx(42.2, abs=0.5)
    assert math.degrees(abs(result.beta_k)) == pytest.approx(4.3, abs=0.3)


def test_balance_with_tires_needs_far_less_sideslip(aircraft):
    # DESIGN.md: with the tire side forces the wheels carry the rudder's side force.
    aero = balance_vmcg(aircraft, point(1.5))
    tires = balance_vmcg(aircraft, point(1.5), method="with_tires")
    assert tires.status == "ok"
    assert abs(tires.beta_k) < 0.5 * abs(aero.beta_k)
