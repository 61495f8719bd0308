"""Benchmark: an uncertainty run of one V_MCG point (twin-jet example, t_pd 1 s) on two local workers.

Ours: :func:`flighttest.runner.run_campaign` of a campaign with ``uncertainty: samples: N`` (four
uncertain inputs), report and Rerun log off: the samples are ordinary points (records, resume),
their searches hinted with the base point's V_MCG. Baseline, what a competent user would write: a
``multiprocessing.Pool(2)`` mapping :func:`flighttest.ground.find_vmcg` over the same sampled
conditions (no records, no hint), on ``--baseline-samples`` of them, scaled per sample. The last line::

    samples=<N> wall_s=<s> per_sample_ms=<wall/N> baseline_per_sample_ms=<ms> ratio=<baseline/ours>

Run: ``python benchmarks/bench_uncertainty.py [--samples 10000] [--baseline-samples 1000]``.
"""

from __future__ import annotations

import argparse
import multiprocessing
import tempfile
import time
from functools import partial
from pathlib import Path

from flighttest import load_aircraft
from flighttest.campaign import load_campaign
from flighttest.ground import find_vmcg
from flighttest.runner import run_campaign
from flighttest.runner.executors import LocalExecutor

AIRCRAFT = Path(__file__).resolve().parents[1] / "campaigns" / "aircraft" / "twinjet-example.yaml"
CAMPAIGN = """format: flighttest-campaign/1
title: uncertainty benchmark
aircraft: {aircraft}
defaults: {{weight: 70 t, cg: 25 %, failed_engine: right}}
points:
  - {{kind: vmcg, label: base, t_pd: 1 s}}
uncertainty:
  samples: {samples}
  seed: 14
  inputs:
    t_pd: {{distribution: normal, mean: 1 s, sd: 0.25 s, low: 0.4 s, high: 1.6 s}}
    runway_friction_factor: {{distribution: uniform, low: 0.7, high: 1.0}}
    spool_down_time_constant: {{distribution: triangular, low: 0.5 s, mode: 0.7 s, high: 1.2 s}}
    crosswind: {{distribution: normal, mean: 0 kt, sd: 4 kt, low: -10 kt, high: 10 kt}}
"""


def _vmcg(aircraft, conditions):
    return find_vmcg(aircraft, conditions).V_mcg


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--baseline-samples", type=int, default=1000)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "uncertainty.yaml"
        path.write_text(CAMPAIGN.format(aircraft=AIRCRAFT, samples=args.samples))
        wall = time.perf_counter()
        campaign = load_campaign(path)
        loaded = time.perf_counter() - wall
        outcome = run_campaign(campaign, Path(tmp) / "run", LocalExecutor(2), rerun=False,
                               progress_stream=open("/dev/null", "w"))
        wall = time.perf_counter() - wall
        samples = [p.conditions for p in campaign.points if p.sample_of is not None][: args.baseline_samples]
        print(f"load_s={loaded:.2f} run_s={wall - loaded:.2f} points={len(outcome.records)} "
              f"worker_eval_ms={1e3 * sum(outcome.timings.values()) / len(outcome.timings):.2f}")
    aircraft = load_aircraft(AIRCRAFT)
    base = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(partial(_vmcg, aircraft), samples, chunksize=max(1, len(samples) // 16))
    base_ms = 1e3 * (time.perf_counter() - base) / len(samples)
    ours_ms = 1e3 * wall / args.samples
    print(f"samples={args.samples} wall_s={wall:.1f} per_sample_ms={ours_ms:.2f} "
          f"baseline_per_sample_ms={base_ms:.2f} ratio={base_ms / ours_ms:.2f}")


if __name__ == "__main__":
    main()
