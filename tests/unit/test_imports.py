"""The physics imports light: no file loaders, runner, report or viewer behind ``flighttest.ground``/``.air``.

Each import runs in a fresh interpreter, since this test process has loaded everything already.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: Loaded only by the edges (files, runner, report, Rerun log), never by the physics or the top level.
HEAVY = ("pint", "pandas", "dask", "distributed", "jinja2", "matplotlib", "rerun", "weasyprint")
#: The aircraft file's model (pydantic) stays at the edge too: the physics takes it validated.
EDGE = ("pydantic",)


def loaded_by(statement: str) -> list[str]:
    code = f"import json, sys; {statement}; print(json.dumps(sorted(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True,
                         env={**os.environ, "PYTHONPATH": str(ROOT)})
    return json.loads(out.stdout.splitlines()[-1])


@pytest.mark.parametrize("module", ["flighttest", "flighttest.ground", "flighttest.air"])
def test_importing_loads_none_of_the_heavy_modules(module):
    modules = loaded_by(f"import {module}")
    found = [m for m in HEAVY + EDGE if m in modules or any(x.startswith(m + ".") for x in modules)]
    assert found == [], f"import {module} loads {found}"
