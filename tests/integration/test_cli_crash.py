"""kill -9 in the middle of a run, then --resume: nothing lost, nothing computed twice; with the
Rerun log on, the merged log holds every point once and equals a clean run's."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from rerun.chunk import RrdReader

from flighttest.campaign import load_campaign
from flighttest.cli import main

pytestmark = pytest.mark.slow  # per case the 24-point demo matrix run, killed, resumed and run again clean

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "campaigns" / "demo-matrix.yaml"
OPTIONS = ["--jobs", "2", "--no-pdf"]
RERUN = str(Path(sys.executable).parent / "rerun")


@pytest.fixture(scope="module")
def demo(tmp_path_factory) -> Path:
    """The demo matrix at an eighth of its integration step: the same 24 points at eight times the work, so
    that a run is still computing when it is killed (at 0.04 s a point takes about 20 ms, and the last 20 of
    them could finish between two looks at the run folder)."""
    text = DEMO.read_text().replace("aircraft: aircraft/", f"aircraft: {DEMO.parent}/aircraft/")
    path = tmp_path_factory.mktemp("campaign") / DEMO.name
    path.write_text(text.replace("defaults:\n", "defaults:\n  integration_step: 5 ms\n", 1))
    return path


def stored(out: Path) -> dict[str, bytes]:
    return {p.stem: p.read_bytes() for p in (out / "points").glob("*.json")}


@pytest.mark.parametrize("log", ["--no-rerun", "rerun"])
def test_kill_9_then_resume_equals_a_clean_run(tmp_path, log, demo):
    options = OPTIONS + (["--no-rerun"] if log == "--no-rerun" else [])
    out = tmp_path / "crashed"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    process = subprocess.Popen(
        [sys.executable, "-c", "import sys; from flighttest.cli import main; sys.exit(main(sys.argv[1:]))",
         "run", str(demo), "-o", str(out), *options],
        env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    n_points = len(load_campaign(demo).points)
    # A guard against a run that never stores its points (a hang), not a speed check: generous, since the
    # first points cost seconds of CPU with the compiled model cached and a compile of a minute or two per
    # worker on a fresh machine, and a shared machine stretches that several times.
    deadline = time.monotonic() + 600
    while (len(stored(out)) if (out / "points").is_dir() else 0) < 4:
        assert process.poll() is None, "the run ended before it could be killed"
        assert time.monotonic() < deadline
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGKILL)  # the run and its workers, at once
    process.wait()
    before = stored(out)
    assert 4 <= len(before) < n_points

    assert main(["run", str(demo), "-o", str(out), "--resume", *options]) == 0
    after = stored(out)
    manifest = pd.read_json(out / "manifest.json", typ="series")
    last = manifest["runs"][-1]
    assert set(last["reused"]) == set(before)  # every point stored before the kill was kept ...
    assert not set(last["computed"]) & set(before)  # ... and none of them computed again
    assert set(last["computed"]) | set(before) == set(after) and len(after) == n_points
    assert all(after[k] == v for k, v in before.items())  # the stored records are untouched

    assert main(["run", str(demo), "-o", str(tmp_path / "clean"), *options]) == 0
    resumed = pd.read_parquet(out / "results.parquet")
    clean = pd.read_parquet(tmp_path / "clean" / "results.parquet")
    numbers = clean.select_dtypes("number").columns
    assert resumed.drop(columns=numbers).equals(clean.drop(columns=numbers))
    np.testing.assert_allclose(resumed[numbers].to_numpy(), clean[numbers].to_numpy(), rtol=0, atol=1e-9)

    if log == "rerun":  # every point once, from the part its record names; the same data as a clean run
        entities = [chunk.entity_path for chunk in RrdReader(out / "timehistories.rrd").store().stream().to_chunks()]
        for point_id in after:
            assert entities.count(f"/points/{point_id}/summary") == 1, point_id
        proc = subprocess.run([RERUN, "rrd", "compare", "--unordered", str(out / "timehistories.rrd"),
                               str(tmp_path / "clean" / "timehistories.rrd")], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]



def _run_in_background(campaign: Path, out: Path, *options: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    # As from a terminal: Ctrl-C not ignored, whatever started the tests (a shell's background job and nohup
    # start with SIGINT ignored, and a child inherits that: the run would then never see the Ctrl-C).
    return subprocess.Popen(
        [sys.executable, "-c", "import sys; from flighttest.cli import main; sys.exit(main(sys.argv[1:]))",
         "run", str(campaign), "-o", str(out), *OPTIONS, *options],
        env=env, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _wait_for(process: subprocess.Popen, ready) -> None:
    deadline = time.monotonic() + 600  # a guard against a hang, as above
    while not ready():
        assert process.poll() is None, "the run ended before it could be interrupted"
        assert time.monotonic() < deadline
        time.sleep(0.02)


def _interrupted(process: subprocess.Popen) -> str:
    """Ctrl-C as a terminal sends it (SIGINT to the process group: the run and its workers); its stderr."""
    os.killpg(process.pid, signal.SIGINT)
    _, stderr = process.communicate(timeout=600)
    assert process.returncode == 130, stderr[-2000:]
    assert "Traceback" not in stderr and "KeyboardInterrupt" not in stderr
    assert "interrupted; the points finished so far are stored (continue with --resume)" in stderr
    return stderr


def test_ctrl_c_while_computing_ends_with_one_line_and_keeps_the_stored_points(tmp_path, demo):
    """In the middle of a run: exit status 130, one line saying what is kept, no traceback from the run or a
    worker; the points stored before it stay and are reused by --resume."""
    out = tmp_path / "interrupted"
    process = _run_in_background(demo, out, "--no-rerun")
    _wait_for(process, lambda: (out / "points").is_dir() and len(stored(out)) >= 2)
    _interrupted(process)
    kept = stored(out)
    assert 2 <= len(kept) < len(load_campaign(demo).points)
    assert main(["run", str(demo), "-o", str(out), "--resume", *OPTIONS, "--no-rerun"]) == 0
    assert set(pd.read_json(out / "manifest.json", typ="series")["runs"][-1]["reused"]) >= set(kept)


def test_ctrl_c_while_a_worker_starts_shows_no_worker_traceback(tmp_path):
    """Half a second after the run folder is prepared the worker is still importing numpy and numba: a
    SIGINT there printed the worker's KeyboardInterrupt traceback before the workers ignored it from their
    start."""
    campaign = tmp_path / "one.yaml"
    campaign.write_text(f"format: flighttest-campaign/1\ntitle: one point\naircraft: {ROOT / 'campaigns/aircraft/huang2011-4eng.yaml'}\n"
                        "points:\n  - {kind: vmcg, weight: 54 t, t_pd: 1 s, failed_engine: right_outboard}\n")
    out = tmp_path / "out"
    process = _run_in_background(campaign, out)
    _wait_for(process, lambda: (out / "manifest.json").is_file())
    time.sleep(0.5)
    _interrupted(process)
