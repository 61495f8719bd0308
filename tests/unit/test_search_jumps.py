"""The scan's predicted jumps (``search._jump``, ``search._jumped``): the step-by-step scan's V_MCG, window,
d_max and governing run, in fewer runs; a jump that meets a speed above the window leaves the rest to the steps."""

from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import pytest

from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg, search

DATA = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft"

CASES = [("huang2011-4eng.yaml", "right_outboard", 54_000.0, t_pd) for t_pd in (0.0, 0.5, 1.0, 1.5, 2.0, 2.19, 2.5)] + [
    ("twinjet-example.yaml", "right", 70_000.0, t_pd) for t_pd in (0.3, 1.0, 1.6)] + [
    ("jsbsim-737.yaml", "critical", 60_000.0, 1.0), ("jsbsim-a320.yaml", "critical", 64_000.0, 1.65)]


@pytest.fixture(scope="module")
def airplanes():
    return {name: load_aircraft(DATA / name) for name in {c[0] for c in CASES}}


def _step_by_step(monkeypatch, aircraft, cond, **kw):
    with monkeypatch.context() as m:
        m.setattr(search, "_jump", lambda *a: None)
        return find_vmcg(aircraft, cond, **kw)


@pytest.mark.parametrize("name, engine, mass, t_pd", CASES)
def test_jumps_give_the_step_by_step_result(monkeypatch, airplanes, name, engine, mass, t_pd):
    cond = GroundConditions(mass=mass, cg=0.25, t_pd=t_pd, failed_engine=engine)
    plain = _step_by_step(monkeypatch, airplanes[name], cond)
    jumped = find_vmcg(airplanes[name], cond)
    # identical, not within a tolerance (best_d_max is the smallest over the runs made: a jump can skip it)
    assert (jumped.status, jumped.V_mcg, jumped.window) == (plain.status, plain.V_mcg, plain.window)
    assert jumped.d_max == plain.d_max
    assert (jumped.governing and jumped.governing.summary) == (plain.governing and plain.governing.summary)
    # a jump that lands beyond the edge costs a run or two near it; far from it, it saves many
    assert len(jumped.runs) <= len(plain.runs) + 2


def test_the_huang_point_takes_eight_runs_instead_of_thirteen(monkeypatch, airplanes):
    cond = GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard")
    assert len(_step_by_step(monkeypatch, airplanes["huang2011-4eng.yaml"], cond).runs) == 13
    assert len(find_vmcg(airplanes["huang2011-4eng.yaml"], cond).runs) == 8


def test_jumps_in_a_crosswind_and_on_a_wet_runway(monkeypatch, airplanes):
    base = GroundConditions(mass=70_000.0, cg=0.25, t_pd=1.0, failed_engine="critical")
    changes = ({"wind_speed": 10.0, "wind_from": 1.57}, {"runway_friction_factor": 0.5}, {"deviation_at": "main_gear"})
    for change in changes:
        cond = replace(base, **change)
        plain = _step_by_step(monkeypatch, airplanes["twinjet-example.yaml"], cond)
        jumped = find_vmcg(airplanes["twinjet-example.yaml"], cond)
        assert (jumped.status, jumped.V_mcg, jumped.window) == (plain.status, plain.V_mcg, plain.window), change


def test_jumps_save_runs_over_the_cases(monkeypatch, airplanes):
    n_plain = n_jumped = 0
    for name, engine, mass, t_pd in CASES:
        cond = GroundConditions(mass=mass, cg=0.25, t_pd=t_pd, failed_engine=engine)
        n_plain += len(_step_by_step(monkeypatch, airplanes[name], cond).runs)
        n_jumped += len(find_vmcg(airplanes[name], cond).runs)
    assert n_jumped <= 0.9 * n_plain  # 130 against 146


def _fake(V, outcome, d=5.0):
    return SimpleNamespace(summary=SimpleNamespace(V_ef=V, outcome=outcome, d=d))


def test_a_jump_onto_a_speed_above_the_window_is_left_to_the_steps():
    grid = lambda k: 60.0 - 2.0 * k  # noqa: E731
    runs = [_fake(58.0, "recovered", 2.0)]
    outcomes = {50.0: "not_parallel"}

    def simulate(V):
        runs.append(_fake(V, outcomes.get(V, "recovered" if V > 45.0 else "exceeded"), 12.0 if V <= 45.0 else 4.0))
        return runs[-1]

    passes = lambda r: r.summary.outcome == "recovered"  # noqa: E731
    above = lambda r: r.summary.outcome == "not_parallel"  # noqa: E731
    excess = lambda r: 1 / 9 - 1 / r.summary.d  # noqa: E731
    assert search._jumped(5, 1, grid, simulate, passes, above, excess, runs) is None  # landed above: steps
    edge = search._jumped(9, 1, grid, simulate, passes, above, excess, runs)  # 42 fails: the edge between
    assert edge is None  # the bisection between met 50 (not parallel): steps decide
    runs[:] = [_fake(58.0, "recovered", 2.0)]
    outcomes.clear()
    pass_run, fail_run = search._jumped(9, 1, grid, simulate, passes, above, excess, runs)
    assert (pass_run.summary.V_ef, fail_run.summary.V_ef) == (46.0, 44.0)  # adjacent on the grid


def test_the_governing_run_is_the_bisections_own_with_the_history_of_a_run_at_vmcg(airplanes):
    # the last bisection keeps its runs' histories (a pass never reaches the search's stop): no run again
    from flighttest.ground.simulate import simulate_engine_failure

    for name, engine, mass, t_pd in (CASES[3], CASES[8]):
        cond = GroundConditions(mass=mass, cg=0.25, t_pd=t_pd, failed_engine=engine)
        result = find_vmcg(airplanes[name], cond)
        alone = simulate_engine_failure(airplanes[name], cond, result.V_mcg, failed_engine=result.failed_engine)
        assert result.governing.summary == alone.summary
        for field in ("t", "y", "psi", "delta_r", "thrust", "N_nose", "V_cas"):
            assert (getattr(result.governing.history, field) == getattr(alone.history, field)).all(), field
        assert all(run.history is None for run in result.runs)  # the log as asked: keep_histories=False
        assert any(run.summary == result.governing.summary for run in result.runs)  # one of the search's runs
