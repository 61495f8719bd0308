"""Mistaken and hostile input (issues 13 and 23): each case ends in exit 2 with a message that names
the file, the line where there is one, and what to write instead; never a traceback, a hang or a
silent misreading. The corpus is ``tests/data/hostile/`` (one file per case) plus paths that are
not files. Run directories, executors and templates: ``test_run_directories.py``,
``test_cli_dask.py``, ``test_user_templates.py``."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest

from flighttest.cli import main

HOSTILE = Path(__file__).resolve().parents[1] / "data" / "hostile"

#: The corpus, by class of issue 13: file -> (class, line, what the message must say). Every case is
#: ``flighttest check FILE``: exit 2, the file and line, the remedy, no traceback, no hang, and the
#: input files left as they were. Classes: 2 hangs, 3 tracebacks, 4 silent misreadings, 5
#: plausibility, 7 locations, 10 messages in pydantic's words (1 and 6, run directories:
#: ``test_run_directories.py``). No case's message is in pydantic's words (:data:`PYDANTIC_WORDS`).
CASES = {
    "alias-bomb.yaml": (2, 1, "the YAML aliases expand this file"),
    "alias-cycle.yaml": (2, 1, "the YAML aliases expand this file"),
    "delta-isa-in-degC.yaml": (3, 7, "'10 delta_degC' or '10 K'"),
    "deep-nesting.yaml": (3, 1, "nested too deeply"),
    "range-step-underflow.yaml": (3, 7, "the range has more than 100000 values"),
    "comma-decimal.yaml": (4, 7, "a comma in a number is ambiguous"),
    "space-in-number.yaml": (4, 6, "digits separated by a space"),
    "ambiguous-ton.yaml": (4, 6, "'ton' is ambiguous: write 't' (1000 kg)"),
    "weight-in-kg-for-t.yaml": (5, 6, "points.0.weight: the weight is 0.001 times the aircraft's mass.reference_mass"),
    "aircraft-rudder-limit-in-rad.yaml": (5, 70, "controls.rudder_limit: an angle is within +-90 deg, found 1432 deg"),
    "aircraft-rudder-limit-70deg.yaml": (5, 70, "controls.rudder_limit: a control limit is at most 60 deg"),
    "aircraft-c-n-dr-positive.yaml": (5, 63, "aerodynamics.ground_run.C_n_dr: must be <= 0 (rudder positive trailing edge left"),
    "aircraft-c-m-de-positive.yaml": (5, 59, "aerodynamics.ground_run.C_m_de: must be <= 0 (elevator positive trailing edge down"),
    "aircraft-installation-angle-in-rad.yaml": (5, 45, "propulsion.installation_angle: an angle is within +-90 deg"),
    "aircraft-engines-on-centreline.yaml": (5, 49, "engines: every engine is on the plane of symmetry"),
    "aircraft-duplicate-engine-name.yaml": (7, 51, "engines.1.name: engine names must be unique, 'left' is engines.0.name"),
    "latin1-byte.yaml": (7, 4, "byte 0xe9 is not UTF-8; save the file as UTF-8"),
    "tab-after-key.yaml": (7, 6, "a tab: YAML indents and separates with spaces"),
    # round 2 (issue 23): caps on the campaign's total, checked before the work
    "afm-tables-over-the-total.yaml": (2, 6, "the campaign has 100,050 points (0 explicit, 0 from matrices, 100,050 "
                                             "from afm tables), more than the 100,000"),
    "uncertainty-samples-over-the-total.yaml": (2, 9, "3 from matrices, 120,006 from uncertainty samples and bounds)"),
    "aircraft-many-configurations.yaml": (2, 134, "configurations: 101 configurations, more than the 100"),
    "weight-of-50000-characters.yaml": (2, 7, "points.0.weight: expected a mass such as '54 t', found a text of 50,000 "
                                              "characters ('1 xxxxxxxxxxxxxxxxxx'...); a quantity is a number and a "
                                              "unit, at most 200 characters"),
    "engine-name-of-50000-characters.yaml": (3, 7, "[... 49,072 characters ...]"),
    # tracebacks and wrong exit statuses
    "uniform-low-above-high.yaml": (3, 12, "uncertainty.inputs.t_pd: expected low <= high, found low '1.5 s'"),
    "uniform-low-equals-high.yaml": (4, 12, "uncertainty.inputs.t_pd: a uniform distribution needs low < high, "
                                            "found low '1 s', high '1000 ms': give a fixed t_pd in the point or "
                                            "defaults, or widen the bounds"),
    "afm-all-blank.yaml": (3, 7, "afm.0: every cell of the table is outside the aircraft's data"),
    # silent misreadings
    "cards-empty.yaml": (4, 8, "cards: the section is empty: give its settings, 'cards: {}' for the defaults"),
    "uncertainty-empty.yaml": (4, 8, "uncertainty: the section is empty"),
    "mil-afm-without-deviation-limit.yaml": (4, 8, "afm.0: deviation_limit: rules: mil gives no value"),
    "mil-flight-without-deviation-limit.yaml": (4, 8, "flights.0: deviation_limit: rules: mil gives no value"),
    # plausibility, of the points and of every configuration
    "cg-fraction-as-percent.yaml": (5, 7, "points.0.cg: a CG of 0.25 % MAC is outside the 2 % to 70 % MAC where an "
                                          "airplane's CG lies; if 0.25 is the fraction of the MAC, write '25 %'"),
    "rudder-rate-per-minute.yaml": (5, 7, "points.0.rudder_rate: a rudder rate is 1 to 1000 deg/s"),
    "aircraft-reference-cg-fraction-as-percent.yaml": (5, 83, "aerodynamics.reference_cg: a CG of 0.25 % MAC"),
    "aircraft-idle-above-takeoff-thrust.yaml": (5, 75, "propulsion.idle_thrust: flight idle is a few per cent of the "
                                                       "takeoff thrust; expected at most 25 % of it (29.2 kN of 117 kN)"),
    "aircraft-rudder-rate-in-rad.yaml": (5, 121, "pilot.rudder_rate: a rudder rate is 1 to 1000 deg/s"),
    "aircraft-configuration-c-n-dr-positive.yaml": (5, 137, "configurations.flaps_15.aerodynamics.ground_run.C_n_dr: "
                                                            "must be <= 0"),
    "aircraft-vr-schedule-in-ms.yaml": (5, 130, "takeoff.rotation_speed.speed.0.1: a rotation speed is 40 to 250 "
                                               "KCAS (light twins rotate at about 70 kt, transports at 110-180 kt), "
                                               "found 270.2 KCAS (m/s written for kt, or a digit lost?)"),
    "aircraft-configuration-vr-digit-too-many.yaml": (5, 142, "configurations.flaps_15.takeoff.rotation_speed.speed.1.2"
                                                              ": a rotation speed is 40 to 250 KCAS"),
    "aircraft-thrust-table-cell-in-mn.yaml": (5, 57, "propulsion.thrust_table.thrust.0.2.2: an engine's thrust is at "
                                                     "most 600 kN (the largest turbofan, GE90-115B, gives 513 kN), "
                                                     "found 95,800 kN"),
    "aircraft-configuration-static-thrust-in-n.yaml": (5, 138, "configurations.flaps_15.propulsion.static_thrust: an "
                                                               "engine's thrust is at most 600 kN"),
    "rotation-speed-in-ms.yaml": (5, 7, "points.0.rotation_speed: a rotation speed is 40 to 250 KCAS"),
    "aircraft-configuration-installation-angle.yaml": (5, 143, "configurations.flaps_15.propulsion.installation_angle: "
                                                               "an angle is within +-90 deg, found 115 deg"),
    # locations
    "aircraft-vr-schedule-row.yaml": (7, 130, "takeoff.rotation_speed.speed.0: one speed per weight (4), found 3"),
    "aircraft-vr-schedule-unit.yaml": (7, 130, "takeoff.rotation_speed.speed.0.0: expected a speed"),
    "aircraft-thrust-table-row-short.yaml": (7, 57, "propulsion.thrust_table.thrust.0.2: one value per mach (5) in "
                                                    "thrust[pressure_altitude][temperature][mach], found 4"),
    "aircraft-configuration-base-name.yaml": (7, 135, "configurations.flaps_15: 'flaps_15' is the name of the base "
                                                      "configuration (base_configuration): rename one of them"),
    # pydantic's words ("Input should be a valid list", "... instance of PointSpec"): what to write, what was found
    "points-as-a-mapping.yaml": (10, 6, "points: expected a list ('- item' lines, or [a, b]), found a mapping"),
    "point-as-text.yaml": (10, 7, "points.0: expected a mapping ('key: value' lines, or {key: value}), found 'vmcg'"),
    "defaults-as-a-list.yaml": (10, 5, "defaults: expected a mapping ('key: value' lines, or {key: value}), found a list"),
    "kind-misspelt.yaml": (10, 7, "points.0.kind: expected 'vmcg', 'vmca' or 'vmcl', found 'vmcx'"),
    "label-as-a-number.yaml": (10, 7, "points.0.label: expected text, found the number 12: put it in quotes ('12')"),
    "title-as-a-list.yaml": (10, 3, "title: expected text, found a list"),
    "uncertainty-samples-as-text.yaml": (10, 9, "uncertainty.samples: expected a whole number, found 'many'"),
    "uncertainty-samples-fractional.yaml": (10, 9, "uncertainty.samples: expected a whole number, found 2.5"),
    "uncertainty-seed-negative.yaml": (10, 10, "uncertainty.seed: expected a value of at least 0, found -1"),
    "uncertainty-seed-true.yaml": (4, 10, "uncertainty.seed: expected a whole number, found true"),
    "uncertainty-inputs-as-a-list.yaml": (10, 11, "uncertainty.inputs: expected a mapping ('key: value' lines, or "
                                                 "{key: value}), found a list"),
    "aircraft-rolling-friction-as-a-list.yaml": (10, 33, "gear.rolling_friction: expected a number, found a list"),
    "aircraft-nose-wheel-misspelt.yaml": (10, 34, "gear.nose_wheel: expected 'fixed' or 'castoring', found 'fixd'"),
    "aircraft-file-is-a-list.yaml": (10, 2, ": expected a mapping ('key: value' lines, or {key: value}), found a list"),
}

#: pydantic's own wording, which no message shows: it names Python types and models the file never wrote.
PYDANTIC_WORDS = re.compile(r"Input should|Field required|validation error|errors\.pydantic\.dev|instance of")
#: The flown cuts' corpus (issue 23): campaign -> (class, the measured-run file the problem is in, its line
#: (CSV) or row (Parquet), what the message must say); the campaign names the file at its flight's line.
#: The files are ``tests/data/flights/cut-01.csv`` with one mistake (``flights/make_hostile_flights.py``).
FLIGHT_CASES = {
    "flights-over-the-cap.yaml": (2, None, 6, "flights: the campaign has 1,001 flights, more than the 1,000"),
    # wrong exit statuses: reduced anyway, a flight error row, exit 0
    "flight-three-samples.yaml": (3, "flights/three-samples.csv", 3, "has 0.02 s and 1 samples of record before it; "
                                  "expected at least 1 s and 5 samples"),
    "flight-cut-near-end.yaml": (3, "flights/cut-near-end.csv", 122, "has 0.17 s and 4 samples of record after it; "
                                 "expected at least 2 s"),
    "flight-times-in-ms.yaml": (3, "flights/times-in-ms.csv", 3, "the median sample interval is 50 s; expected 0.5 ms "
                                "to 0.25 s (a recorder samples a cut at 4 Hz to 2 kHz): times in ms under [s]?"),
    # silent misreadings
    "flight-engine-cut-glitch.yaml": (4, "flights/engine-cut-glitch.csv", 63, "engine_cut: the flag is 1 from the cut "
                                      "to the end of the record, found 0 after the 1 of line 62"),
    "flight-heading-deg-under-rad.yaml": (4, "flights/heading-deg-under-rad.csv", 135, "heading [rad]: the heading "
                                          "from the runway heading stays within +-20 deg on a cut, found 30.3 deg"),
    "flight-cas-ms-under-kt.yaml": (4, "flights/cas-ms-under-kt.csv", 122, "CAS [kt]: at the cut the CAS (59.6 kt) is "
                                    "a true airspeed of 59.6 kt at 0 m, ISA+0 K, where the ground speed (116.0 kt)"),
    "flight-cas-is-tas-at-8000ft.yaml": (4, "flights/cas-is-tas-at-8000ft.csv", 122, "the CAS (130.6 kt) is a true "
                                         "airspeed of 147.0 kt at 2438 m"),
    "flight-deviation-away.yaml": (4, "../flights/cut-01.csv", 181, "lateral_deviation [m]: the airplane deviated "
                                   "4.0 m right of its pre-cut track in the 3 s after the cut, away from the failed "
                                   "engine 'left'"),
    # plausibility
    "flight-heading-from-north.yaml": (5, "flights/heading-from-north.csv", 2, "found -105.6 deg"),
    "flight-engine-cut-not-a-flag.yaml": (5, "flights/engine-cut-not-a-flag.csv", 132, "engine_cut: a 0/1 flag, "
                                          "found 0.5"),
    # locations
    "flight-latin1-byte-line-150.yaml": (7, "flights/latin1-byte-line-150.csv", 150, "gps_quality: byte 0xe9 is "
                                         "not UTF-8: save the file as UTF-8"),
    "flight-blank-lines.yaml": (7, "flights/blank-lines.csv", 203, "lateral_deviation [m]: expected a number, found 'x'"),
}
#: Cases that take longer than the others (still no hang): file -> (class, line, what the message says).
SLOW_CASES = {
    # a thousand 100,000-value ranges would be read for an hour before their total is known: the
    # values are counted as they are read, and the reading stops at 100,000
    "axis-values-over-the-total.yaml": (2, 16, "matrices.9.weight: the matrices and afm tables give more than "
                                               "100,000 values in all"),
}


def test_every_corpus_file_has_a_case():
    assert sorted(p.name for p in HOSTILE.glob("*.yaml")) == sorted({**CASES, **SLOW_CASES, **FLIGHT_CASES})


@pytest.mark.parametrize("name", sorted(CASES, key=lambda n: (CASES[n][0], n)))
def test_hostile_file_exits_2_with_file_line_and_remedy(name, capsys):
    _check_case(name, CASES[name], 10.0, capsys)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(SLOW_CASES))
def test_slow_hostile_file_exits_2_with_file_line_and_remedy(name, capsys):
    _check_case(name, SLOW_CASES[name], 60.0, capsys)


@pytest.mark.parametrize("name", sorted(FLIGHT_CASES, key=lambda n: (FLIGHT_CASES[n][0], n)))
def test_hostile_flown_cut_exits_2_with_file_line_column_and_remedy(name, capsys):
    _, measured, line, says = FLIGHT_CASES[name]
    if measured is not None:  # the campaign names the file at the flight's line, then the file its problem
        _check_case(name, (0, line, says), 10.0, capsys, where=HOSTILE / measured, also=rf"{re.escape(name)}:7: ")
    else:
        _check_case(name, (0, line, says), 10.0, capsys)


def _check_case(name: str, case: tuple, seconds: float, capsys, where: Path | None = None, also: str = "") -> None:
    path = HOSTILE / name
    _, line, says = case
    before = {p: p.read_bytes() for p in (path, *(HOSTILE / "aircraft").glob("*.yaml"),
                                          *(HOSTILE / "flights").glob("*.csv"))}
    # CPU time, not wall time: a loaded machine stretches the wall clock, not the CPU a check spends (at most
    # 2 s, the first with its imports, 0.01 s after); an alias bomb or a runaway range would spend minutes.
    start = time.process_time()
    assert main(["check", str(path)]) == 2
    assert time.process_time() - start < seconds, "no hang"
    captured = capsys.readouterr()
    err = captured.err
    assert "Traceback" not in err + captured.out
    assert not PYDANTIC_WORDS.search(err), err
    if where is None:
        where = path if not name.startswith("aircraft-") else HOSTILE / "aircraft" / name.removeprefix("aircraft-")
    assert re.search(rf"^error: {re.escape(str(where))}:{line}: ", err, flags=re.M), err
    assert re.search(also, err), err
    assert says in err
    assert {p: p.read_bytes() for p in before} == before, "the input files are left as they were"


def test_an_error_line_quotes_a_long_value_by_its_start_and_end(capsys):
    """The engine name of 50,000 characters is quoted by its first and last 500 characters of the message."""
    assert main(["check", str(HOSTILE / "engine-name-of-50000-characters.yaml")]) == 2
    (line,) = [l for l in capsys.readouterr().err.splitlines() if l.startswith("error:")]
    assert len(line) < 2200 and line.endswith("z" * 20 + "'"), line[-100:]


@pytest.mark.parametrize("path", ["/dev/zero", str(HOSTILE)])
def test_a_path_that_is_not_a_regular_file_is_refused_without_reading_it(path, capsys):
    assert main(["check", path]) == 2
    assert "not a regular file" in capsys.readouterr().err


def test_numbers_people_write_still_read():
    from flighttest.units import to_si

    assert to_si("0.1 1/deg", "per_angle") == pytest.approx(5.729577951308232)
    assert to_si("1e-5 s^2/m^2", "per_speed_squared") == 1e-5
    assert to_si("54500 kg", "mass") == 54500.0 and to_si("54.5 t", "mass") == 54500.0
    assert to_si("10 K", "temperature_difference") == 10.0


@pytest.mark.parametrize("address", ["127.0.0.1:notaport", "127.0.0.1", "host:99999"])
def test_a_malformed_scheduler_address_is_a_usage_error(address, capsys):
    assert main(["run", str(HOSTILE / "comma-decimal.yaml"), "-o", "unused", "--scheduler", address]) == 2
    assert "expected a scheduler address such as '127.0.0.1:8786'" in capsys.readouterr().err


def test_the_report_names_a_damaged_stored_aircraft_file(tmp_path):
    from flighttest.report.provenance import aircraft as aircraft_section

    (tmp_path / "aircraft.yaml").write_text("a: [\n")
    section = aircraft_section(tmp_path)
    assert section["stored"] and section["rows"] == [] and "not valid YAML" in section["problem"]


def _big_campaign(tmp_path: Path, explicit: int, from_matrix: int = 0) -> Path:
    """A campaign of ``explicit`` points and one matrix of ``from_matrix`` points (weights 0.1 kg apart)."""
    aircraft = Path(__file__).resolve().parents[2] / "campaigns" / "aircraft" / "twinjet.yaml"
    lines = [f"format: flighttest-campaign/1\ntitle: big\naircraft: {aircraft}\ndefaults: {{failed_engine: right}}\n"]
    if explicit:
        lines.append("points:\n" + "".join(f"  - {{kind: vmcg, weight: {50000 + i / 10:.1f} kg}}\n" for i in range(explicit)))
    if from_matrix:
        stop = 60000 + (from_matrix - 1) / 10
        lines.append(f"matrices:\n  - {{kind: vmcg, weight: {{start: 60000 kg, stop: {stop:.1f} kg, step: 0.1 kg}}}}\n")
    path = tmp_path / f"big-{explicit}-{from_matrix}.yaml"
    path.write_text("".join(lines))
    return path


@pytest.mark.slow
@pytest.mark.parametrize("explicit, from_matrix", [(100_001, 0), (60_000, 40_001)])
def test_a_campaign_is_capped_at_100000_points_in_all(tmp_path, explicit, from_matrix, capsys):
    path = _big_campaign(tmp_path, explicit, from_matrix)
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"the campaign has {explicit + from_matrix:,} points ({explicit:,} explicit, {from_matrix:,} from matrices)" in err
    assert "more than the 100,000 a campaign may have" in err and re.search(rf"{re.escape(str(path))}:\d+: ", err)


@pytest.mark.slow
def test_loading_is_linear_in_the_number_of_points(tmp_path):
    """CPU time of 8,000 points against 2,000 (explicit and from a matrix): 4x when linear, 16x when
    quadratic; the bound 8x fails a quadratic loader without failing on a busy machine."""
    from flighttest.campaign import load_campaign

    def cpu(n):
        path = _big_campaign(tmp_path, n // 2, n // 2)
        load_campaign(path)  # warm the caches (units, pint) once
        start = time.process_time()
        assert len(load_campaign(path).points) == n
        return time.process_time() - start

    small, large = min(cpu(2000) for _ in range(2)), min(cpu(8000) for _ in range(2))
    assert large / small < 8.0, f"{small:.2f} s for 2,000 points, {large:.2f} s for 8,000"


def test_a_tri_jet_with_its_centre_engine_failed_is_not_applicable_for_vmca(tmp_path):
    """Nothing to control: not_applicable (as for V_MCG), not an error nor not_demonstrable; the
    outboard engine of the same airplane still has its V_MCA."""
    from flighttest.campaign import load_campaign
    from flighttest.runner.evaluate import evaluate_point

    path = tmp_path / "trijet.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: trijet\naircraft: {HOSTILE / 'aircraft' / 'trijet.yaml'}\n"
                    "points:\n  - {kind: vmca, weight: 500000 lb, failed_engine: centre}\n"
                    "  - {kind: vmca, weight: 500000 lb, failed_engine: right_outboard}\n")
    campaign = load_campaign(path)
    centre, outboard = (evaluate_point(campaign.aircraft, p) for p in campaign.points)
    assert centre.status == "not_applicable" and "plane of symmetry" in centre.vmca.reason
    assert outboard.status == "ok" and outboard.vmca.V_mca_cas > 50.0


#: The required channels of a measured-run file, and a sample of them (the caps are checked before the values).
_CUT_HEADER, _CUT_ROW = "time [s],lateral_deviation [m],cas [kt],heading [deg]\n", "0,0,0,0\n"


def _cut_campaign(tmp_path: Path, name: str) -> Path:
    path = tmp_path / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: big cut\naircraft: {HOSTILE.parents[2]}/campaigns/aircraft/"
                    f"twinjet.yaml\ndefaults: {{weight: 60 t, t_pd: 1 s, failed_engine: right}}\nflights:\n"
                    f"  - {{file: {name}, label: cut 1}}\n")
    return path


@pytest.mark.parametrize("kind, line, says", [
    ("sparse 2 GiB CSV", 1, "the file is 2,048 MiB; flighttest reads measured-run files of at most 256 MiB"),
    ("CSV of 1,000,001 samples", 1_000_002, "the file has more than 1,000,000 samples"),
    ("Parquet of 1,000,001 rows", 1_000_001, "the file has more than 1,000,000 samples"),
    ("CSV of 2,001 columns", 1, "the file has 2,001 columns, more than the 2,000"),
])
def test_a_measured_file_over_a_cap_is_refused_before_it_is_read(tmp_path, kind, line, says, capsys):
    """The caps are checked before the file is read whole: a sparse 2 GB CSV or a small Parquet file of
    millions of rows (a 530 kB Parquet of 20 M rows took 3 GB) ends in exit 2 within seconds of CPU."""
    name = "cut.parquet" if kind.startswith("Parquet") else "cut.csv"
    path = tmp_path / name
    if kind.startswith("sparse"):
        with open(path, "wb") as f:
            f.write(_CUT_HEADER.encode())
            f.truncate(2 * 2**30)
    elif kind.startswith("CSV of 1"):
        path.write_text(_CUT_HEADER + _CUT_ROW * 1_000_001)
    elif kind.startswith("Parquet"):
        import numpy as np
        import pandas as pd

        pd.DataFrame({h: np.zeros(1_000_001) for h in _CUT_HEADER.strip().split(",")}).to_parquet(path)
    else:
        path.write_text(_CUT_HEADER.strip() + "".join(f",x{i}" for i in range(1997)) + "\n" + _CUT_ROW)
    start = time.process_time()
    assert main(["check", str(_cut_campaign(tmp_path, name))]) == 2
    assert time.process_time() - start < 20.0
    err = capsys.readouterr().err
    assert "Traceback" not in err and re.search(rf"^error: {re.escape(str(path))}:{line}: ", err, flags=re.M), err
    assert says in err, err


def _flights_campaign(tmp_path: Path, files: list[str]) -> Path:
    """A campaign of one flown cut per name of ``files`` (each a copy of ``campaigns/flights/cut-01.csv``, 281 samples)."""
    cut = HOSTILE.parents[2] / "campaigns" / "flights" / "cut-01.csv"
    for name in set(files):
        (tmp_path / name).write_bytes(cut.read_bytes())
    path = tmp_path / "c.yaml"
    path.write_text(f"format: flighttest-campaign/1\ntitle: cuts\naircraft: {HOSTILE.parents[2]}/campaigns/aircraft/"
                    f"twinjet-example.yaml\ndefaults: {{weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}}\n"
                    "flights:\n" + "".join(f"  - {{file: {n}, wind_speed: 6 kt, wind_from: 60 deg}}\n" for n in files))
    return path


def test_the_samples_of_all_measured_files_are_capped_before_they_are_read(tmp_path, monkeypatch, capsys):
    """A thousand flights of a million samples each were read for hours (10 s a file): the campaign's
    files have at most MAX_SAMPLES_IN_ALL samples in all (here 600), a file named twice counted once;
    the file that goes over is refused at the line of the sample that does, before it is read further."""
    monkeypatch.setattr("flighttest.flight.table_file.MAX_SAMPLES_IN_ALL", 600)
    assert main(["check", str(_flights_campaign(tmp_path, ["a.csv", "a.csv", "b.csv"]))]) == 0
    capsys.readouterr()
    assert main(["check", str(_flights_campaign(tmp_path, ["a.csv", "a.csv", "b.csv", "c.csv"]))]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert (f"error: {tmp_path / 'c.csv'}:40: with this file the campaign's measured-run files have more than 600 "
            "samples in all (562 in the files before it)") in err, err


def test_a_file_named_by_many_flights_is_read_and_hashed_once(tmp_path, monkeypatch):
    """50 flights on one file of a million samples took 50 x 10 s; it is read and hashed once."""
    import flighttest.campaign.flight_section as flight_section
    from flighttest.campaign import load_campaign

    calls = []
    for name in ("read_measured", "file_sha256"):
        where = flight_section if name == "read_measured" else flight_section.identity
        original = getattr(where, name)
        monkeypatch.setattr(where, name, lambda *a, _f=original, _n=name, **k: calls.append(_n) or _f(*a, **k))
    campaign = load_campaign(_flights_campaign(tmp_path, ["a.csv"] * 50))
    assert len(campaign.flights) == 50 and sorted(calls) == ["file_sha256", "read_measured"]


@pytest.mark.parametrize("kind, says", [
    ("texts of 1 MiB in 4 rows", "the channels hold 16 MiB uncompressed; flighttest reads at most 2 MiB"),
    ("a text of 1 kB in every row, held once", "time [s]: a cell of 1,000 characters; expected a number (at most 100"),
])
def test_a_parquet_file_that_would_expand_in_memory_is_refused_before_it_is_read(tmp_path, kind, says, monkeypatch,
                                                                                   capsys):
    """A compressed Parquet file is small whatever it holds: 277 kB of 200 MB texts took 16 GB to read, a
    3 kB file of one 10 MB text in 100,000 rows (dictionary encoded) asked for 1 TB and ended in a
    traceback. The channels' uncompressed size (here capped at 2 MiB) and their texts' length are checked
    before the cells become Python objects."""
    import numpy as np
    import pyarrow as pa
    import pyarrow.parquet as pq

    monkeypatch.setattr("flighttest.flight.table_file.MAX_PARQUET_BYTES", 2 * 2**20)
    names = _CUT_HEADER.strip().split(",")
    if kind.startswith("texts"):
        table = pa.table({n: pa.array([str(i) * 2**20 for i in range(4)]) for n in names})
        options = {"use_dictionary": False}
    else:
        column = pa.DictionaryArray.from_arrays(pa.array(np.zeros(100_000, dtype=np.int32)), pa.array(["1" * 1000]))
        table, options = pa.table({n: column for n in names}), {"dictionary_pagesize_limit": 2**30}
    pq.write_table(table, tmp_path / "cut.parquet", compression="zstd", **options)
    assert (tmp_path / "cut.parquet").stat().st_size < 2**20
    assert main(["check", str(_cut_campaign(tmp_path, "cut.parquet"))]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and re.search(rf"^error: {re.escape(str(tmp_path / 'cut.parquet'))}:1: ", err,
                                                flags=re.M), err
    assert says in err, err


def test_a_long_cell_is_quoted_by_its_start(tmp_path, capsys):
    """A 5 MB text in a CSV cell was quoted whole: a 5 MB error line. Now its first 40 characters and its length."""
    (tmp_path / "cut.csv").write_text(_CUT_HEADER + "0,0,0,0\n0.1," + "x" * 10_000 + ",0,0\n")
    assert main(["check", str(_cut_campaign(tmp_path, "cut.csv"))]) == 2
    err = capsys.readouterr().err
    line = next(l for l in err.splitlines() if "cut.csv:3:" in l)
    assert line.endswith("expected a number, found '" + "x" * 39 + "... (10,000 characters)") and len(line) < 300, line
