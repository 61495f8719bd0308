"""The run directory: atomic writes, no overwrite without a flag, a deterministic results table."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from flighttest.errors import InputError
import numpy as np

from flighttest.rundir.files import atomic_write, json_line, jsonable
from flighttest.rundir.store import MANIFEST_FORMAT, RESULT_COLUMNS, RunDirectory, results_frame


def record(point_id: str, kind: str = "vmcg", status: str = "ok", **extra) -> dict:
    base = {"point_id": point_id, "kind": kind, "status": status, "input_hash": "h-" + point_id,
            "label": point_id, "conditions": {"weight_kg": 54_000.0, "altitude_m": 0.0},
            "vmcg": None, "balance": None, "vmca": None, "error": None}
    base.update(extra)
    return base


def test_atomic_write_leaves_only_the_final_file(tmp_path):
    target = tmp_path / "a.json"
    atomic_write(target, "one")
    atomic_write(target, b"two")
    assert target.read_text() == "two"
    assert [p.name for p in tmp_path.iterdir()] == ["a.json"]


def test_prepare_refuses_an_existing_folder_without_a_flag(tmp_path):
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_manifest({"format": MANIFEST_FORMAT, "run_id": "x"})
    with pytest.raises(InputError, match="--resume.*--force"):
        RunDirectory.prepare(tmp_path / "out")
    RunDirectory.prepare(tmp_path / "out", resume=True)
    assert (tmp_path / "out" / "manifest.json").exists()
    RunDirectory.prepare(tmp_path / "out", force=True)
    assert not (tmp_path / "out" / "manifest.json").exists()


def test_force_never_deletes_a_folder_that_is_not_a_run(tmp_path):
    (tmp_path / "thesis.tex").write_text("years of work")
    with pytest.raises(InputError, match="not a flighttest run directory"):
        RunDirectory.prepare(tmp_path, force=True)
    assert (tmp_path / "thesis.tex").read_text() == "years of work"


def test_partial_files_of_a_killed_run_are_removed(tmp_path):
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_manifest({"format": MANIFEST_FORMAT, "run_id": "x"})
    (run.points / ".vmcg-1.json.abc.tmp").write_text("{half")
    RunDirectory.prepare(tmp_path / "out", resume=True)
    assert list(run.points.iterdir()) == []


def test_reusable_needs_the_same_input_hash_and_no_error(tmp_path):
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_point(record("vmcg-a"))
    run.write_point(record("vmcg-b", status="error", error="diverged"))
    assert run.reusable("vmcg-a", "h-vmcg-a")["status"] == "ok"
    assert run.reusable("vmcg-a", "other") is None
    assert run.reusable("vmcg-b", "h-vmcg-b") is None
    assert run.reusable("vmcg-c", "h-vmcg-c") is None


def test_point_history_is_written_with_the_record(tmp_path):
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_point(record("vmcg-a"), pd.DataFrame({"t_s": [0.0, 0.1], "y_m": [0.0, 0.2]}))
    assert pd.read_parquet(run.history_path("vmcg-a"))["y_m"].tolist() == [0.0, 0.2]
    assert json.loads(run.point_path("vmcg-a").read_text())["point_id"] == "vmcg-a"


def test_jsonable_turns_non_finite_numbers_into_null():
    assert jsonable({"a": math.inf, "b": (1.0, math.nan), "c": "x"}) == {"a": None, "b": [1.0, None], "c": "x"}


@pytest.mark.parametrize("value", [
    {"a": 1.5, "b": [0.1, (2, "x")], "c": None, "d": True, "e": {"f": 1e-300}},  # plain: the C encoder
    {"a": np.float64(0.1), "b": np.int64(3), "c": np.bool_(True), "d": [np.float32(0.5)]},  # numpy scalars
    {"a": math.inf, "b": (1.0, math.nan), "c": np.float64("nan")},  # non-finite: converted first
    {(1, 2): 1.0, 3: "x"},  # keys that are not text
])
def test_a_record_line_is_the_json_of_its_plain_data(value):
    assert json_line(value) == json.dumps(jsonable(value), allow_nan=False) + "\n"


def test_results_table_has_the_column_contract_and_keeps_the_campaign_order(tmp_path):
    vmcg = {"V_mcg": 40.0, "d_max": 8.5, "failed_engine": "right_outboard", "window": [40.0, 55.0],
            "governing": {"d_max_main_gear": 10.1}, "reason": ""}
    vmca = {"V_mca_tas": 80.0, "V_mca_cas": 79.0, "branch": "rudder_limited", "beta": 0.01, "delta_r": 0.26,
            "delta_a": 0.1, "V_stall_tas": 60.0, "ratio_to_stall": 1.33, "meets_113_vsr": False, "thrust": 2e5,
            "failed_engine": "right_outboard", "reason": ""}
    records = [record("vmcg-b", vmcg=vmcg, balance={"V_mcg": 42.2, "beta_k": math.radians(4.3)}),
               record("vmca-a", kind="vmca", vmca=vmca),
               record("vmcg-c", status="error", error="FloatingPointError: diverged")]
    frame = results_frame(records)
    assert tuple(frame.columns) == RESULT_COLUMNS
    assert frame["point_id"].tolist() == ["vmcg-b", "vmca-a", "vmcg-c"]
    row = frame.set_index("point_id").loc["vmcg-b"]
    assert row["vmcg_kt"] == pytest.approx(40.0 / 0.514444, rel=1e-5)
    assert row["beta_k_balance_deg"] == pytest.approx(4.3)
    assert row["d_max_m"] == 8.5 and math.isnan(row["vmca_mps"])
    assert frame.set_index("point_id").loc["vmcg-c", "message"] == "FloatingPointError: diverged"
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_results(records)
    first = (run.path / "results.csv").read_bytes(), (run.path / "results.parquet").read_bytes()
    run.write_results(records)
    assert ((run.path / "results.csv").read_bytes(), (run.path / "results.parquet").read_bytes()) == first


def test_results_csv_has_no_float_noise_and_parquet_keeps_every_digit(tmp_path):
    """results.csv rounds to CSV_DIGITS significant digits (docs/contracts.md): 30 ft read by pint is
    9.143999999999998 m in the record and the Parquet table, 9.144 in the CSV; whole numbers stay floats."""
    from flighttest.rundir.files import CSV_DIGITS
    from flighttest.units import KNOT, to_si

    limit = to_si("30 ft", "length")
    assert repr(limit) != "9.144"  # the noise this test is about (pint's conversion)
    conditions = {"weight_kg": 54_000.0, "altitude_m": 0.0, "deviation_limit_m": limit}
    vmcg = {"V_mcg": 40.0 + 1e-15, "d_max": 8.5, "window": [40.0, 60.0], "status": "ok", "failed_engine": "right",
            "deviation_limit": limit, "reason": ""}
    run = RunDirectory.prepare(tmp_path / "out")
    run.write_results([record("vmcg-a", conditions=conditions, vmcg=vmcg)])
    text = (run.path / "results.csv").read_text()
    assert "9.144," in text and "9.143999" not in text and "54000.0," in text
    row = pd.read_csv(run.path / "results.csv").iloc[0]
    assert row["deviation_limit_m"] == 9.144 and row["weight_kg"] == 54_000.0
    assert row["vmcg_kt"] == pytest.approx(40.0 / KNOT, rel=10.0 ** (1 - CSV_DIGITS))
    assert pd.read_parquet(run.path / "results.parquet").iloc[0]["deviation_limit_m"] == limit  # every digit
