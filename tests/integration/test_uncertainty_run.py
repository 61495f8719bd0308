"""An uncertainty run end to end: the same seed gives byte-identical outputs whatever --jobs, and resume reuses the samples."""

from pathlib import Path

import pandas as pd
import pytest

from flighttest.campaign import load_campaign
from flighttest.runner import make_batches, run_campaign
from flighttest.runner.executors import LocalExecutor

pytestmark = pytest.mark.slow  # a Monte Carlo campaign run four times

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "twinjet-example.yaml"
CAMPAIGN = f"""format: flighttest-campaign/1
title: uncertainty run
aircraft: {AIRCRAFT}
defaults: {{weight: 70 t, cg: 25 %, failed_engine: right}}
points:
  - {{kind: vmcg, label: base, t_pd: 1 s}}
uncertainty:
  samples: 6
  seed: 7
  inputs:
    t_pd: {{distribution: normal, mean: 1 s, sd: 0.3 s, low: 0.4 s, high: 1.6 s}}
    thrust_scale: {{distribution: uniform, low: 0.95, high: 1.05}}
"""


def test_same_seed_same_bytes_whatever_the_jobs(tmp_path):
    path = tmp_path / "u.yaml"
    path.write_text(CAMPAIGN)
    campaign = load_campaign(path)
    assert len(campaign.points) == 1 + 6 + 4
    one = run_campaign(campaign, tmp_path / "one", LocalExecutor(1), progress_stream=open("/dev/null", "w"))
    two = run_campaign(load_campaign(path), tmp_path / "two", LocalExecutor(2), batch_size=1,
                       progress_stream=open("/dev/null", "w"))
    for name in ("uncertainty.csv", "uncertainty_tornado.csv", "uncertainty.json", "results.csv"):
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes(), name
    table = pd.read_csv(tmp_path / "one" / "uncertainty.csv")
    assert table.loc[0, "status"] == "ok" and table.loc[0, "samples"] == 6
    speeds = sorted(r["vmcg"]["V_mcg"] for r in one.records if r["point_id"] in campaign.uncertainty.bases[0].sample_ids)
    assert table.loc[0, "vmcg_p50_mps"] == speeds[2]  # ceil(0.5 * 6) = 3rd
    tornado = pd.read_csv(tmp_path / "one" / "uncertainty_tornado.csv").set_index("input")
    assert tornado.loc["t_pd", "vmcg_high_kt"] > tornado.loc["t_pd", "vmcg_nominal_kt"] > tornado.loc["t_pd", "vmcg_low_kt"]
    again = run_campaign(load_campaign(path), tmp_path / "one", LocalExecutor(1), resume=True,
                         progress_stream=open("/dev/null", "w"))
    assert not again.computed and len(again.reused) == 11
    assert (tmp_path / "one" / "uncertainty.csv").read_bytes() == (tmp_path / "two" / "uncertainty.csv").read_bytes()


def test_the_report_shows_the_distribution_and_leaves_the_samples_out_of_the_other_chapters(tmp_path):
    from flighttest.report.context import build_context
    from flighttest.report.render import render_report

    path = tmp_path / "u.yaml"
    path.write_text(CAMPAIGN)
    campaign = load_campaign(path)
    run_campaign(campaign, tmp_path / "run", LocalExecutor(1), progress_stream=open("/dev/null", "w"))
    context = build_context(tmp_path / "run")
    assert context["conditions"]["vmcg"]["n_points"] == 1  # the base point only
    (u,) = context["uncertainty"]
    (base,) = u["bases"]
    assert len(base["vmcg_kt"]) + base["n_not_demonstrable"] == 6
    assert base["tornado"][0]["swing_kt"] >= base["tornado"][-1]["swing_kt"]  # widest first
    html = render_report(tmp_path / "run", pdf=False)["html"].read_text()
    assert "Uncertainty of the prediction" in html and "P05 / P50 / P95 / P99" in html
    assert (tmp_path / "run" / "figures" / f"uncertainty-tornado-{base['point_id']}.svg").is_file()


def test_batched_samples_give_the_same_bits_on_one_worker_and_on_two(tmp_path):
    # the default batching: several samples per task, the tasks shared by both workers
    path = tmp_path / "u.yaml"
    path.write_text(CAMPAIGN.replace("samples: 6", "samples: 40"))
    campaign = load_campaign(path)
    samples = [p for p in campaign.points if p.sample_of is not None]
    batches = make_batches(samples, workers=2)
    assert len(batches) >= 4 and min(map(len, batches)) > 1
    runs = {jobs: run_campaign(load_campaign(path), tmp_path / f"jobs{jobs}", LocalExecutor(jobs),
                               progress_stream=open("/dev/null", "w")) for jobs in (1, 2)}
    for name in ("results.csv", "uncertainty.csv", "uncertainty_tornado.csv"):
        assert (tmp_path / "jobs1" / name).read_bytes() == (tmp_path / "jobs2" / name).read_bytes(), name
    for point in samples:  # each sample's record, every run of its search included
        one, two = (runs[jobs].run.read_point(point.point_id) for jobs in (1, 2))
        assert one["status"] == "ok" and one["vmcg"] == two["vmcg"]
