"""A report of a run directory whose point records were edited by hand into any shape (issue 13,
classes 3 and 6): ``flighttest report`` renders, or exits 2 naming the damaged file; never a
traceback. The mutations are generated from real records (a V_MCG and a V_MCA point): every key
of the record and of its parts (conditions, results) deleted, and its value replaced by null, a string, a number, a list and
an object; plus damaged files (truncated, empty, not an object, not UTF-8)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from flighttest.cli import main

ROOT = Path(__file__).resolve().parents[2]
FAST = ["--no-pdf", "--no-rerun", "--jobs", "1"]
REPLACEMENTS = {"null": None, "string": "hand-edited", "number": -1.5, "list": [1, "x"], "object": {"a": 1}}


def _campaign(tmp: Path, kind: str) -> Path:
    aircraft, point = {
        "vmcg": ("twinjet.yaml", "{kind: vmcg, weight: 70 t, failed_engine: right, t_pd: 1 s}"),
        "vmca": ("b747-100.yaml", "{kind: vmca, weight: 440000 lb, failed_engine: right_outboard}"),
    }[kind]
    path = tmp / f"{kind}.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: one {kind} point\n"
                    f"aircraft: {ROOT / 'campaigns' / 'aircraft' / aircraft}\npoints:\n  - {point}\n")
    return path


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("runs")
    out = {}
    for kind in ("vmcg", "vmca"):
        out[kind] = tmp / f"run-{kind}"
        assert main(["run", str(_campaign(tmp, kind)), "-o", str(out[kind]), *FAST]) == 0
    return out


def _paths(value, path=(), depth=1):
    """Every key path of a record down to ``depth`` levels below the top (lists: their first item)."""
    items = value.items() if isinstance(value, dict) else (list(enumerate(value))[:1] if isinstance(value, list) else [])
    for key, child in items:
        yield path + (key,)
        if depth > 0:
            yield from _paths(child, path + (key,), depth - 1)


def _mutations(record: dict):
    for path in _paths(record):
        yield path, "deleted"
        yield from ((path, name) for name in REPLACEMENTS)


def _mutate(record: dict, path: tuple, how: str) -> dict:
    record = json.loads(json.dumps(record))
    parent = record
    for key in path[:-1]:
        parent = parent[key]
    if how == "deleted":
        del parent[path[-1]]
    else:
        parent[path[-1]] = REPLACEMENTS[how]
    return record


def _record(run: Path) -> tuple[Path, dict]:
    (path,) = (run / "points").glob("*.json")
    return path, json.loads(path.read_text())


def _cases(kind: str, record: dict):
    return [pytest.param(kind, path, how, id=f"{kind}-{'.'.join(map(str, path))}-{how}") for path, how in _mutations(record)]


def _real_record(kind: str) -> dict:
    """A record as the runner writes it (``tests/data/records/``, checked against a fresh run below),
    to generate the cases at collection time."""
    return json.loads((ROOT / "tests" / "data" / "records" / f"{kind}.json").read_text())


CASES = _cases("vmcg", _real_record("vmcg")) + _cases("vmca", _real_record("vmca"))


def test_the_sample_records_have_the_shape_the_runner_writes(runs):
    for kind, run in runs.items():
        _, record = _record(run)
        sample = _real_record(kind)
        assert list(_paths(sample)) == list(_paths(record)), "regenerate tests/data/records/ from a run"


@pytest.mark.parametrize("kind, path, how", CASES)
def test_a_hand_edited_record_renders_or_is_named(runs, tmp_path, kind, path, how, capsys):
    copy = tmp_path / "run"
    shutil.copytree(runs[kind], copy)
    file, record = _record(copy)
    file.write_text(json.dumps(_mutate(record, path, how)))
    code = main(["report", str(copy), "--no-pdf"])
    err = capsys.readouterr().err
    assert code in (0, 2)
    if code == 2:
        assert f"error: {file}" in err or f"error: {copy / 'points'}" in err, err
    else:
        assert (copy / "report.html").is_file()


@pytest.mark.parametrize("damage", ["truncated", "empty", "a list", "not UTF-8"])
def test_a_damaged_record_file_is_named(runs, tmp_path, damage, capsys):
    copy = tmp_path / "run"
    shutil.copytree(runs["vmcg"], copy)
    file, _ = _record(copy)
    text = file.read_bytes()
    file.write_bytes({"truncated": text[: len(text) // 2], "empty": b"", "a list": b"[1, 2]",
                      "not UTF-8": b'{"point_id": "\xe9"}'}[damage])
    assert main(["report", str(copy), "--no-pdf"]) == 2
    assert f"error: {file}" in capsys.readouterr().err
