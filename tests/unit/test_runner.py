"""The runner's plumbing with stand-in physics: batching, storing, failures, resume, executors."""

from __future__ import annotations

import json
import os
from pathlib import Path
from types import SimpleNamespace

import pytest

from flighttest.campaign import load_campaign
from flighttest.core.results import VmcaResult
from flighttest.runner import MAX_BATCH, DaskExecutor, LocalExecutor, make_batches, run_batch, run_campaign
from flighttest.runner.evaluate import Evaluation

ROOT = Path(__file__).resolve().parents[2]
B747 = ROOT / "campaigns" / "aircraft" / "b747-100.yaml"


def fake_vmca(aircraft, point):
    """Stand-in physics: a speed that grows with mass; 'diverges' above 300 t."""
    m = point.conditions.mass
    if m > 300_000:
        raise FloatingPointError("the balance diverged")
    v = 50.0 + m / 1e4
    return Evaluation("ok", vmca=VmcaResult("ok", "rudder_limited", v, v, v, 0.01, 0.2, 0.1, 40.0, 40.0, v / 40.0,
                                            False, point.conditions.failed_engine, 1e5))


def threads_of_worker(aircraft, point):
    """Stand-in physics that reports the worker's BLAS thread setting as the speed."""
    v = float(os.environ.get("OPENBLAS_NUM_THREADS", "0"))
    return Evaluation("ok", vmca=VmcaResult("ok", "rudder_limited", v, v, v, 0.0, 0.0, 0.0, 1.0, 1.0, v, True,
                                            "right_outboard", 1.0))


def dies(aircraft, point):
    """A worker killed in the middle of a point (out of memory, say)."""
    os._exit(13)


def campaign(tmp_path: Path, weights: str = "[400000 lb, 500000 lb, 600000 lb, 700000 lb]"):
    path = tmp_path / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {B747}\n"
                    f"matrices:\n  - {{kind: vmca, weight: {weights}}}\n")
    return load_campaign(path)


def test_batches_group_points_of_one_kind(tmp_path):
    points = campaign(tmp_path, "{start: 400000 lb, stop: 598000 lb, step: 2000 lb}").points
    batches = make_batches(points, workers=2)
    assert sum(len(b) for b in batches) == 100
    assert len(batches) == 15 and max(map(len, batches)) == 7  # ceil(100 / (8 batches x 2 workers))
    assert [len(b) for b in make_batches(points, workers=2, batch_size=40)] == [40, 40, 20]


def test_batches_held_to_their_largest_end_in_quarters():
    # 10,008 uncertainty samples on two workers: batches of MAX_BATCH, the last round (one per worker)
    # in quarters, so that the workers end within a quarter batch of each other; every point once, in order
    samples = [SimpleNamespace(kind="vmcg", sample_of="base") for _ in range(10_008)]
    batches = make_batches(samples, workers=2)
    size = MAX_BATCH["vmcg_sample"]
    assert [len(b) for b in batches] == [size] * 39 + [size // 4] * 4 + [10_008 - 39 * size - 4 * (size // 4)]
    assert list(map(id, (p for b in batches for p in b))) == list(map(id, samples))
    assert {len(b) for b in make_batches(samples[:2000], workers=2)} == {125}  # not held: all alike


def test_run_batch_stores_every_point_and_records_failures(tmp_path):
    c = campaign(tmp_path)
    out = tmp_path / "out"
    (out / "points").mkdir(parents=True)
    done = run_batch(c.aircraft, c.points, fake_vmca, str(out))
    statuses = {d["record"]["point_id"]: d["record"]["status"] for d in done}
    assert sorted(statuses.values()) == ["error", "ok", "ok", "ok"]
    failed = next(d["record"] for d in done if d["record"]["status"] == "error")
    assert failed["error"] == "FloatingPointError: the balance diverged"
    assert sorted(p.stem for p in (out / "points").iterdir()) == sorted(statuses)


@pytest.mark.slow
def test_local_run_then_resume_computes_nothing_twice(tmp_path):
    c = campaign(tmp_path)
    first = run_campaign(c, tmp_path / "out", LocalExecutor(2), evaluate=fake_vmca)
    assert len(first.computed) == 4 and len(first.failed) == 1
    again = run_campaign(c, tmp_path / "out", LocalExecutor(2), evaluate=fake_vmca, resume=True)
    assert again.reused == sorted(set(first.computed) - set(first.failed))
    assert again.computed == first.failed  # failed points are tried again
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    assert [len(r["computed"]) for r in manifest["runs"]] == [4, 1]
    assert manifest["runs"][0]["finished"] and manifest["input_hashes"]
    assert (tmp_path / "out" / "campaign.yaml").read_bytes() == c.path.read_bytes()


def _weights(tmp_path):
    return campaign(tmp_path, "[400000 lb, 500000 lb, 600000 lb]")  # every point ok


@pytest.mark.slow
def test_resume_recomputes_every_point_when_the_physics_source_changed(tmp_path, monkeypatch):
    from flighttest.core import sources

    first = run_campaign(_weights(tmp_path), tmp_path / "out", LocalExecutor(1), evaluate=fake_vmca)
    assert len(first.computed) == 3 and not first.failed
    # The same code: every stored point is reused.
    same = run_campaign(_weights(tmp_path), tmp_path / "out", LocalExecutor(1), evaluate=fake_vmca, resume=True)
    assert same.reused == sorted(first.computed) and not same.computed
    # An edited physics file (its digest stands in for the edit; the digest itself is tested below).
    monkeypatch.setattr(sources, "physics_digest", lambda package=sources.PACKAGE: "edited" + "0" * 58)
    edited = run_campaign(_weights(tmp_path), tmp_path / "out", LocalExecutor(1), evaluate=fake_vmca, resume=True)
    assert not edited.reused and sorted(edited.computed) == sorted(first.computed)


def test_the_physics_digest_follows_every_physics_file_and_nothing_else(tmp_path):
    import shutil

    from flighttest.core import sources

    package = tmp_path / "flighttest"
    for path in sources.physics_files():
        target = package / path.relative_to(sources.PACKAGE)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
    (package / "report").mkdir()
    (package / "report" / "text.py").write_text("TITLE = 'a'\n")
    before = sources.physics_digest(package)
    assert before == sources.physics_digest(sources.PACKAGE)  # the digest does not depend on the folder
    (package / "report" / "text.py").write_text("TITLE = 'b'\n")  # not physics: same digest
    assert sources.source_digest(sources.physics_files(package), package) == before
    for name in ("ground/forces.py", "air/vmca.py", "core/critical_engine.py", "core/constants.py", "runner/evaluate.py"):
        path = package / name
        text = path.read_bytes()
        path.write_bytes(text + b"\n# edited\n")
        assert sources.source_digest(sources.physics_files(package), package) != before, name
        path.write_bytes(text)
    assert sources.source_digest(sources.physics_files(package), package) == before


@pytest.mark.slow
def test_workers_run_with_one_blas_thread(tmp_path):
    before = os.environ.get("OPENBLAS_NUM_THREADS")
    outcome = run_campaign(campaign(tmp_path, "[500000 lb]"), tmp_path / "out", LocalExecutor(1),
                           evaluate=threads_of_worker)
    assert outcome.records[0]["vmca"]["V_mca_tas"] == 1.0
    assert os.environ.get("OPENBLAS_NUM_THREADS") == before  # the main process is left as it was


@pytest.mark.slow
def test_a_dead_worker_turns_its_points_into_errors(tmp_path):
    outcome = run_campaign(campaign(tmp_path, "[500000 lb]"), tmp_path / "out", LocalExecutor(1), evaluate=dies)
    (record,) = outcome.records
    assert record["status"] == "error" and record["error"].startswith("worker failed")


@pytest.mark.slow
def test_dask_local_cluster_gives_the_local_results(tmp_path):
    c = campaign(tmp_path)
    local = run_campaign(c, tmp_path / "local", LocalExecutor(2), evaluate=fake_vmca)
    dask = run_campaign(c, tmp_path / "dask", DaskExecutor(None, 2), evaluate=fake_vmca)
    assert (tmp_path / "local" / "results.csv").read_bytes() == (tmp_path / "dask" / "results.csv").read_bytes()
    assert local.failed == dask.failed


def test_vmca_records_carry_the_crossover_mass_computed_once_per_sweep(tmp_path, monkeypatch):
    import flighttest.runner.batches as batches
    from flighttest.air import crossover_mass

    calls = []
    monkeypatch.setattr(batches, "crossover_mass", lambda ac, cond: calls.append(cond) or crossover_mass(ac, cond))
    path = tmp_path / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: t\naircraft: {B747}\n"
                    "matrices:\n  - {kind: vmca, weight: [400000 lb, 500000 lb, 700000 lb], bank: [3 deg, 5 deg]}\n")
    c = load_campaign(path)
    (tmp_path / "out" / "points").mkdir(parents=True)
    done = run_batch(c.aircraft, c.points, fake_vmca, str(tmp_path / "out"))
    assert len(calls) == 2  # one per bank angle, not one per weight
    assert all(d["record"]["crossover_mass"] > 0 for d in done if d["record"]["status"] == "ok")
    for point, item in zip(c.points, done):
        if item["record"]["status"] == "error":  # the 700,000 lb points of fake_vmca
            assert item["record"]["crossover_mass"] is None
        else:
            assert item["record"]["crossover_mass"] == crossover_mass(c.aircraft, point.conditions)
