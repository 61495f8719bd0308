"""Wall time of a 1,000-point V_MCG campaign on two workers: local processes against Dask.

The campaign (written to a temporary folder) is the demo aircraft over 10 weights x 5 CG
positions x 5 pilot delays x 4 runway altitudes, critical engine. Each executor runs it from
scratch into its own run directory, as ``flighttest run CAMPAIGN -o OUT --jobs 2 --no-rerun``
would (without the report): worker start-up, batching, storing every point and the results
table included. The Dask run uses a LocalCluster of two single-threaded worker processes on
127.0.0.1.

Prints the wall time and points per second of each, then a last line
``local_s=<s> dask_s=<s> ratio=<dask/local>``.

    .venv/bin/python benchmarks/bench_campaign.py
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from flighttest.campaign import load_campaign
from flighttest.runner import DaskExecutor, LocalExecutor, run_campaign

CAMPAIGN = f"""\
format: flighttest-campaign/1
title: benchmark - 1000 V_MCG points
aircraft: {ROOT / "campaigns" / "aircraft" / "huang2011-4eng.yaml"}
defaults:
  failed_engine: critical
matrices:
  - kind: vmcg
    weight: {{start: 40 t, stop: 58 t, step: 2 t}}
    cg: ["15 %", "20 %", "25 %", "30 %", "35 %"]
    t_pd: [1 s, 1.25 s, 1.5 s, 1.75 s, 2 s]
    altitude: [0 ft, 2000 ft, 4000 ft, 6000 ft]
"""
JOBS = 2


def timed(campaign, out: Path, executor) -> float:
    start = time.perf_counter()
    outcome = run_campaign(campaign, out, executor, command=["bench_campaign.py"])
    seconds = time.perf_counter() - start
    n = len(outcome.records)
    print(f"{executor.name}: {n} points ({len(outcome.failed)} failed) in {seconds:.1f} s, "
          f"{n / seconds:.1f} points/s, {JOBS} workers", flush=True)
    return seconds


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.yaml"
        path.write_text(CAMPAIGN)
        campaign = load_campaign(path)
        assert len(campaign.points) == 1000
        local_s = timed(campaign, Path(tmp) / "local", LocalExecutor(JOBS))
        dask_s = timed(campaign, Path(tmp) / "dask", DaskExecutor(None, JOBS))
    print(f"local_s={local_s:.2f} dask_s={dask_s:.2f} ratio={dask_s / local_s:.3f}")


if __name__ == "__main__":
    main()
