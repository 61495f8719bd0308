"""Benchmark: an uncertainty run of one V_MCG point (twin-jet example, t_pd 1 s) on two local workers.

Ours: :func:`flighttest.runner.run_campaign` of a campaign with ``uncertainty: samples: N`` (four
uncertain inputs), report and Rerun log off, timed from loading the campaign (drawing the samples)
to the results tables: the samples are ordinary points (records, resume), their searches hinted
with the base point's V_MCG, in batches of up to ``MAX_BATCH["vmcg_sample"]``. The same campaign is
then run on one worker (``--jobs 1``) and its ``results.csv`` and ``uncertainty*.csv`` compared byte
for byte with the two workers' (``--no-check`` skips it). Baseline, what a competent user would
write: a ``multiprocessing.Pool(2)`` mapping :func:`flighttest.ground.find_vmcg` over the same
sampled conditions (no records, no hint), on ``--baseline-samples`` of them, scaled per sample.
CPU times are of this process and its reaped workers (the machine may be shared). The last line::

    samples=<N> wall_s=<s> cpu_s=<s> per_sample_ms=<wall/N> baseline_per_sample_ms=<ms>
    ratio=<baseline/ours> jobs1_wall_s=<s> jobs_1_2_identical=<yes|no|unchecked>

Run: ``python benchmarks/bench_uncertainty.py [--samples 10000] [--baseline-samples 1000] [--no-check]``.
"""

from __future__ import annotations

import argparse
import multiprocessing
import resource
import tempfile
import time
from functools import partial
from pathlib import Path

# flighttest is imported in the functions: a spawned worker imports this script again (as
# ``__mp_main__``), and should load only what its task needs, as under the ``flighttest`` command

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
    from flighttest.ground import find_vmcg

    return find_vmcg(aircraft, conditions).V_mcg


def _cpu() -> float:
    """CPU time [s] of this process and of its children that have ended."""
    return sum(getattr(resource.getrusage(who), f) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)
               for f in ("ru_utime", "ru_stime"))


def _run(path: Path, out: Path, jobs: int) -> tuple[float, float, object, object]:
    """Load and run the campaign at ``path`` into ``out`` on ``jobs`` workers: wall [s], CPU [s], campaign, outcome."""
    from flighttest.campaign import load_campaign
    from flighttest.runner import LocalExecutor, run_campaign

    wall, cpu = time.perf_counter(), _cpu()
    campaign = load_campaign(path)
    outcome = run_campaign(campaign, out, LocalExecutor(jobs), rerun=False, progress_stream=open("/dev/null", "w"))
    return time.perf_counter() - wall, _cpu() - cpu, campaign, outcome


def _same(a: Path, b: Path) -> bool:
    """Whether two run directories hold byte-identical results and uncertainty tables."""
    names = ("results.csv", "uncertainty.csv", "uncertainty_tornado.csv")
    return all((a / n).read_bytes() == (b / n).read_bytes() for n in names)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--baseline-samples", type=int, default=1000)
    parser.add_argument("--no-check", action="store_true", help="skip the --jobs 1 run and its comparison")
    args = parser.parse_args(argv)
    import flighttest.campaign.loader, flighttest.ground, flighttest.runner.orchestration  # noqa: F401, E401 - before the clocks
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "uncertainty.yaml"
        path.write_text(CAMPAIGN.format(aircraft=AIRCRAFT, samples=args.samples))
        wall, cpu, campaign, outcome = _run(path, Path(tmp) / "two", 2)
        print(f"jobs=2 wall_s={wall:.2f} cpu_s={cpu:.2f} points={len(outcome.records)} "
              f"worker_eval_ms={1e3 * sum(outcome.timings.values()) / len(outcome.timings):.2f}", flush=True)
        one_wall, agreed = float("nan"), "unchecked"
        if not args.no_check:
            one_wall, one_cpu, _, _ = _run(path, Path(tmp) / "one", 1)
            agreed = "yes" if _same(Path(tmp) / "two", Path(tmp) / "one") else "no"
            print(f"jobs=1 wall_s={one_wall:.2f} cpu_s={one_cpu:.2f}", flush=True)
        samples = [p.conditions for p in campaign.points if p.sample_of is not None][: args.baseline_samples]
    from flighttest import load_aircraft

    aircraft = load_aircraft(AIRCRAFT)
    base = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        pool.map(partial(_vmcg, aircraft), samples, chunksize=max(1, len(samples) // 16))
    base_ms = 1e3 * (time.perf_counter() - base) / len(samples)
    ours_ms = 1e3 * wall / args.samples
    print(f"samples={args.samples} wall_s={wall:.1f} cpu_s={cpu:.1f} per_sample_ms={ours_ms:.2f} "
          f"baseline_per_sample_ms={base_ms:.2f} ratio={base_ms / ours_ms:.2f} jobs1_wall_s={one_wall:.1f} "
          f"jobs_1_2_identical={agreed}")


if __name__ == "__main__":
    main()
