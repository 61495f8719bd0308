"""The uncertainty section (flighttest.plan.uncertainty, uncertainty_stats): draws, quantiles, determinism."""

import math
from pathlib import Path

import numpy as np
import pytest

from flighttest.campaign import load_campaign
from flighttest.errors import InputError
from flighttest.plan.uncertainty_stats import quantiles, summary
from flighttest.units import KNOT

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "twinjet-example.yaml"
BASE = f"""format: flighttest-campaign/1
title: uncertainty test
aircraft: {AIRCRAFT}
defaults: {{weight: 70 t, cg: 25 %, failed_engine: right}}
points:
  - {{kind: vmcg, label: base, t_pd: 1 s}}
  - {{kind: vmcg, label: other, t_pd: 0.5 s}}
"""
SECTION = """uncertainty:
  samples: {n}
  seed: {seed}
  points: [base]
  inputs:
    t_pd: {{distribution: normal, mean: 1 s, sd: 0.25 s, low: 0.4 s, high: 1.6 s}}
    runway_friction_factor: {{distribution: uniform, low: 0.7, high: 1.0}}
    spool_down_time_constant: {{distribution: triangular, low: 0.5 s, mode: 0.7 s, high: 1.2 s}}
    crosswind: {{distribution: normal, mean: 0 kt, sd: 4 kt, low: -10 kt, high: 10 kt}}
"""


def load(tmp_path, text, name="c.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return load_campaign(path)


def test_samples_are_points_drawn_from_the_seed(tmp_path):
    c = load(tmp_path, BASE + SECTION.format(n=2000, seed=3))
    plan = c.uncertainty
    assert len(plan.bases) == 1 and plan.bases[0].point_id == c.points[0].point_id
    t_pd = np.array(plan.inputs[0].values)
    assert 0.4 <= t_pd.min() and t_pd.max() <= 1.6
    assert abs(t_pd.mean() - 1.0) < 0.02 and 0.2 < t_pd.std() < 0.25  # truncation narrows the spread
    friction = np.array(plan.inputs[1].values)
    assert 0.7 <= friction.min() and friction.max() <= 1.0 and abs(friction.mean() - 0.85) < 0.01
    spool = np.array(plan.inputs[2].values)
    assert abs(spool.mean() - (0.5 + 0.7 + 1.2) / 3) < 0.01
    by_id = {p.point_id: p for p in c.points}
    first = by_id[plan.bases[0].sample_ids[0]]
    assert first.conditions.t_pd == t_pd[0] and first.conditions.runway_friction_factor == friction[0]
    x = plan.inputs[3].values[0]
    assert first.conditions.wind_speed == pytest.approx(abs(x))
    assert first.conditions.crosswind == pytest.approx(x)
    assert first.sample_of == c.points[0].conditions and c.points[0].sample_of is None
    low, high = plan.bases[0].tornado["t_pd"]
    assert by_id[low].conditions.t_pd == 0.4 and by_id[high].conditions.t_pd == 1.6
    assert by_id[low].conditions.runway_friction_factor == 1.0  # others at the base point's values
    again = load(tmp_path, BASE + SECTION.format(n=2000, seed=3), "d.yaml")
    assert [p.point_id for p in again.points] == [p.point_id for p in c.points]
    other = load(tmp_path, BASE + SECTION.format(n=2000, seed=4), "e.yaml")
    assert other.uncertainty.inputs[0].values != plan.inputs[0].values


@pytest.mark.parametrize("section, field, words", [
    ("inputs: {t_pd: {distribution: normal, mean: 1 s, low: 0.4 s, high: 1.6 s}}", "uncertainty.inputs.t_pd", "sd is missing"),
    ("inputs: {t_pd: {distribution: uniform, low: 0.4 m, high: 1.6 s}}", "uncertainty.inputs.t_pd.low", "expected a time"),
    ("inputs: {colour: {distribution: uniform, low: 1, high: 2}}", "uncertainty.inputs.colour", "one of"),
    ("inputs: {t_pd: {distribution: triangular, low: 1 s, mode: 2 s, high: 1.6 s}}", "uncertainty.inputs.t_pd", "low <= mode"),
    ("points: [nobody]\n  inputs: {t_pd: {distribution: uniform, low: 0.4 s, high: 1.6 s}}", "uncertainty.points", "nobody"),
])
def test_bad_sections_name_file_line_and_field(tmp_path, section, field, words):
    with pytest.raises(InputError) as info:
        load(tmp_path, BASE + f"uncertainty:\n  samples: 5\n  seed: 1\n  {section}\n")
    problem = info.value.problems[0]
    assert problem.field == field and words in problem.message and problem.line and problem.line > 7


def test_quantiles_against_a_direct_computation():
    rng = np.random.default_rng(0)
    values = rng.normal(50.0, 3.0, 37)
    got = quantiles(values)
    ordered = np.sort(values)
    for name, q in (("p05", 0.05), ("p50", 0.5), ("p95", 0.95), ("p99", 0.99)):
        assert got[name] == ordered[math.ceil(q * len(values)) - 1]  # smallest value with share >= q
        assert got[name] == np.quantile(values, q, method="inverted_cdf")


def _record(v):
    if v is None:
        return {"status": "error"}
    if math.isinf(v):
        return {"status": "not_demonstrable", "vmcg": None}
    return {"status": "ok", "vmcg": {"V_mcg": v, "reason": ""}}


def test_summary_counts_not_demonstrable_as_infinite():
    # 20 samples: 18 demonstrable 40..57 m/s, 2 not (10 %), 1 error left out of everything
    speeds = [40.0 + i for i in range(18)] + [math.inf, math.inf]
    row = summary("vmcg-x", "x", [_record(v) for v in speeds] + [_record(None)])
    assert row["samples"] == 21 and row["n_ok"] == 18 and row["n_not_demonstrable"] == 2 and row["n_failed"] == 1
    assert row["share_not_demonstrable"] == pytest.approx(0.1) and row["status"] == "incomplete"
    assert row["vmcg_mean_mps"] == pytest.approx(48.5) and row["vmcg_sd_mps"] == pytest.approx(np.std(speeds[:18], ddof=1))
    assert row["vmcg_p50_mps"] == 49.0  # ceil(0.5 * 20) = 10th value
    assert row["vmcg_p05_mps"] == 40.0 and row["vmcg_p05_kt"] == pytest.approx(40.0 / KNOT)
    assert math.isinf(row["vmcg_p95_mps"]) and math.isinf(row["vmcg_p99_mps"])  # more than 5 % not demonstrable
    one = summary("vmcg-x", "x", [_record(v) for v in [40.0 + i for i in range(19)] + [math.inf]])
    assert one["vmcg_p95_mps"] == 58.0  # exactly 5 %: P95 still demonstrable
