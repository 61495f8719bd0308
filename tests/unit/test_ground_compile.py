"""The compiled ground model is compiled once per shape of its arguments (issue 24: a cold start).

Each compiled copy of :func:`flighttest.ground.model.derivatives` (the whole force tree) costs about
6 s of one core on a fresh machine: it is called, not inlined into its seven call sites, and its phase
argument is an int64 everywhere, never a literal (a literal phase compiles a copy per value). Checked
in a child process with an empty cache (a warm cache loads the callers and never the callee).
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

AIRCRAFT = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"
CHILD = f"""
from pathlib import Path
from flighttest import GroundConditions, load_aircraft
from flighttest.ground import find_vmcg
from flighttest.ground.model import derivatives
cond = GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard", wind_speed=5.0, wind_from=0.5)
find_vmcg(load_aircraft(Path({str(AIRCRAFT)!r})), cond)  # the integration, the elevator at the cut, the crosswind trim
print(sorted(str(sig[2]) for sig in derivatives.signatures))
"""


@pytest.mark.slow
def test_search_compiles_one_derivative(tmp_path):
    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", CHILD], env=env, check=True, capture_output=True, text=True).stdout
    assert out.splitlines()[-1] == "['int64']"
