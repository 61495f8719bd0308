"""Benchmark: the first V_MCG search on a fresh machine (empty numba cache), issue 24 item 1.

A child process with ``XDG_CACHE_HOME`` pointing at a new empty folder imports flighttest and runs
:func:`flighttest.ground.find_vmcg` on ``bench_vmcg.py``'s point (example aircraft, t_pd = 1.5 s):
that first search compiles the ground model. The child reports the CPU time of that search (its own
``time.process_time``); the parent adds the child's whole CPU time (import included, from
``resource.getrusage``) and the wall time. CPU times are what compare on a shared machine. The last line::

    cold_vmcg_cpu_s=<first search> process_cpu_s=<whole child> wall_s=<whole child>

Run: ``python benchmarks/bench_cold_start.py``.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

AIRCRAFT = Path(__file__).resolve().parents[1] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"
CHILD = """
import time
from pathlib import Path
from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg
aircraft = load_aircraft(Path({aircraft!r}))
cond = GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard")
start = time.process_time()
result = find_vmcg(aircraft, cond)
print(f"V_MCG = {{result.V_mcg:.2f}} m/s")
print(time.process_time() - start)
"""


def main() -> None:
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, XDG_CACHE_HOME=cache)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        out = subprocess.run([sys.executable, "-c", CHILD.format(aircraft=str(AIRCRAFT))], env=env, check=True,
                             capture_output=True, text=True).stdout.splitlines()
        wall = time.perf_counter() - start
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    print(out[0])
    print(f"cold_vmcg_cpu_s={float(out[-1]):.1f} process_cpu_s={cpu:.1f} wall_s={wall:.1f}")


if __name__ == "__main__":
    main()
