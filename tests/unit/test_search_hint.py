"""The hinted V_MCG search (``find_vmcg(hint=...)``): the unhinted search's V_MCG, in fewer runs near the hint."""

from dataclasses import replace
from pathlib import Path

import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg

DATA = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"


@pytest.fixture(scope="module")
def huang():
    return load_aircraft(DATA / "huang2011-4eng.yaml")


@pytest.fixture(scope="module")
def twin():
    return load_aircraft(DATA / "twinjet-example.yaml")


def huang_cond(t_pd):
    return GroundConditions(mass=54_000.0, cg=0.25, t_pd=t_pd, failed_engine="right_outboard")


@pytest.mark.parametrize("t_pd", [0.5, 1.5, 2.0, 2.19])
@pytest.mark.parametrize("offset", [-15.0, -3.0, 0.0, 0.05, 2.5, 30.0])
def test_hint_gives_the_unhinted_vmcg(huang, t_pd, offset):
    # far below, just below, at and above the true V_MCG, and above V_R: the same grid and bisection
    plain = find_vmcg(huang, huang_cond(t_pd))
    assert plain.status == "ok"
    hinted = find_vmcg(huang, huang_cond(t_pd), hint=plain.V_mcg + offset)
    assert hinted.status == "ok"
    assert hinted.V_mcg == plain.V_mcg  # identical, not only within the tolerance


def test_hint_near_the_result_saves_runs(huang):
    plain = find_vmcg(huang, huang_cond(1.5))
    hinted = find_vmcg(huang, huang_cond(1.5), hint=plain.V_mcg)
    assert len(hinted.runs) < len(plain.runs)
    assert hinted.window[0] == plain.window[0] and hinted.window[1] <= plain.window[1]


def test_hint_for_a_neighbouring_sample(twin):
    # an uncertainty sample: the base point's V_MCG as the hint of a point with another delay and friction
    base = GroundConditions(mass=70_000.0, cg=0.25, t_pd=1.0, failed_engine="right")
    hint = find_vmcg(twin, base).V_mcg
    for change in ({"t_pd": 0.6}, {"t_pd": 1.6}, {"runway_friction_factor": 0.6}, {"thrust_scale": 1.1}):
        sample = replace(base, **change)
        assert find_vmcg(twin, sample, hint=hint).V_mcg == find_vmcg(twin, sample).V_mcg, change


def test_hint_keeps_not_demonstrable(huang):
    # Table 1: t_pd = 2.5 s has no controllable speed; a hint must not invent one
    plain = find_vmcg(huang, huang_cond(2.5))
    assert plain.status == "not_demonstrable"
    for hint in (40.0, 55.0, 70.0):
        assert find_vmcg(huang, huang_cond(2.5), hint=hint).status == "not_demonstrable"


def test_without_peaks_no_governing_history(huang):
    full = find_vmcg(huang, huang_cond(1.5))
    lean = find_vmcg(huang, huang_cond(1.5), peaks=False)
    assert lean.V_mcg == full.V_mcg and lean.peaks is None and full.peaks is not None
    assert lean.governing.history is None and len(lean.runs) == len(full.runs)
