"""What the Rerun log adds to the run time of a 1,000-point campaign, end to end.

The campaign of ``bench_campaign.py`` (1,000 V_MCG points, critical engine) is run with the
README's command, ``flighttest run CAMPAIGN -o OUT`` (two workers, report with PDF), once with the
Rerun log and once with ``--no-rerun``, alternately ``--repeat`` times, each in a fresh process
and run directory. Prints each run's wall time and its compute phase (``manifest.json``
``wall_s``: points, results table and, with the log, the parts), then the fastest of each mode
and their ratio, and the median of the ratios of each run to the plain run just before it (this
machine's speed drifts by tens of per cent within minutes):
``plain_s=<s> rerun_s=<s> ratio=<rerun/plain> median_pair_ratio=<r>``.

    .venv/bin/python benchmarks/bench_rerun_campaign.py [--repeat N] [--no-pdf]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from bench_campaign import CAMPAIGN, JOBS

FLIGHTTEST = Path(sys.executable).parent / "flighttest"


def run(campaign: Path, out: Path, options: list[str]) -> tuple[float, float]:
    """Wall time of one ``flighttest run`` [s] and of its compute phase [s]."""
    start = time.perf_counter()
    subprocess.run([str(FLIGHTTEST), "run", str(campaign), "-o", str(out), "--jobs", str(JOBS), *options],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    return wall, json.loads((out / "manifest.json").read_text())["runs"][-1]["wall_s"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=2, help="runs of each mode (default 2)")
    parser.add_argument("--no-pdf", action="store_true", help="HTML report only, in both modes")
    args = parser.parse_args(argv)
    extra = ["--no-pdf"] if args.no_pdf else []
    best = {"plain": float("inf"), "rerun": float("inf")}
    pairs = []
    with tempfile.TemporaryDirectory() as tmp:
        campaign = Path(tmp) / "bench.yaml"
        campaign.write_text(CAMPAIGN)
        run(campaign, Path(tmp) / "warm-up", ["--no-rerun", "--no-pdf"])  # compile cache, page cache
        for k in range(args.repeat):
            for mode, options in (("plain", ["--no-rerun"]), ("rerun", [])):
                out = Path(tmp) / f"{mode}-{k}"
                wall, compute = run(campaign, out, options + extra)
                size = (out / "timehistories.rrd").stat().st_size / 1e6 if mode == "rerun" else 0.0
                print(f"{mode}: {wall:.1f} s (compute phase {compute:.1f} s)" + (f", .rrd {size:.0f} MB" if size else ""),
                      flush=True)
                best[mode] = min(best[mode], wall)
                if mode == "plain":
                    plain = wall
                else:
                    pairs.append(wall / plain)
    print(f"plain_s={best['plain']:.1f} rerun_s={best['rerun']:.1f} ratio={best['rerun'] / best['plain']:.3f} "
          f"median_pair_ratio={statistics.median(pairs):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
