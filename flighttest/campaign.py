"""The campaign file: a test matrix of V_MCG and V_MCA points, validated and expanded.

A campaign file is YAML with ``format: flighttest-campaign/1``::

    format: flighttest-campaign/1
    title: Table 1 of Huang 2011
    aircraft: aircraft/huang2011-4eng.yaml     # relative to this file
    defaults:                                   # apply to every point they fit
      weight: 54 t
      failed_engine: right_outboard
    points:                                     # explicit test points
      - kind: vmcg
        t_pd: 1.5 s
    matrices:                                   # cartesian products
      - kind: vmcg
        label: build-up
        weight: ["40 t", "47 t", "54 t"]        # a list ...
        t_pd: {start: 1 s, stop: 2.5 s, step: 0.5 s}   # ... or a range (stop included)
        altitude: 0 ft                          # a single value

Every quantity is a string with units, converted once to SI here (:mod:`flighttest.units`).
Keys a point may carry (:data:`CONDITION_KINDS` says which kinds use which key):

==================  ==========================================================================
``weight``          airplane mass ("54 t", "640000 lb"); required (in the point or defaults)
``cg``              CG in % MAC ("25 %"); default: the aircraft's ``aerodynamics.reference_cg``
``altitude``        pressure altitude ("0 ft"); default 0
``temperature``     outside air temperature ("15 degC"), or ``delta_isa`` ("10 delta_degC")
``failed_engine``   an engine name of the aircraft file, or ``critical`` (default)
``t_pd``            pilot recognition and reaction delay ("1.5 s"); default 1.5 s   [vmcg]
``wind_speed``      wind speed ("5 kt"); default 0                                   [vmcg]
``wind_from``       direction the wind blows from, from the runway heading, right
                    positive ("90 deg": from the right); default 0 (headwind)         [vmcg]
``rolling_friction``  rolling friction coefficient (0.02); default: the aircraft's    [vmcg]
``nose_wheel``      ``fixed`` or ``castoring``; default: the aircraft's               [vmcg]
``rotation_speed``  V_R, CAS ("120 kt"); default: the aircraft's                      [vmcg]
``deviation_limit`` largest lateral deviation allowed ("9 m", "30 ft"); default 9 m   [vmcg]
``deviation_at``    ``cg`` or ``main_gear``: where the deviation is measured          [vmcg]
``bank``            bank angle toward the live engine ("5 deg"); default 5 deg        [vmca]
``thrust``          asymmetric thrust ("200 kN"); default: from the propulsion data    [vmca]
==================  ==========================================================================

An explicit V_MCG point may also carry ``reference: {source, vmcg, vmcg_balance, beta_k_balance}``:
published values ("34.0 m/s" or ``not_demonstrable``, "42.2 m/s", "4.3 deg") that the report
shows beside the results. They are not conditions and change neither the id nor the hash.

A point gets a readable ``label`` (its own, or built from the values that vary) and a stable
``point_id``: its kind and a short hash of its resolved SI conditions, so the same conditions give
the same id in every campaign and every run. Its ``input_hash`` adds the aircraft data and the
flighttest version: a stored result is reused on ``--resume`` only when that hash matches.

Mistakes are collected and raised together as one :class:`~flighttest.errors.InputError`, each with
the file, line and field.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import itertools
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, create_model

from . import __version__
from .aircraft import Aircraft, load_aircraft
from .atmosphere import isa
from .columns import conditions_record
from .conditions import AirConditions, GroundConditions
from .constants import DEVIATION_LIMIT
from .errors import InputError, Problem
from .quantities import QuantitySpec
from .units import DIMENSIONS, UnitError, registry, to_si
from .yamlfile import line_of, load_yaml, problems_from_validation

__all__ = ["Campaign", "TestPoint", "CONDITION_KINDS", "load_campaign", "expand_range"]

FORMAT = "flighttest-campaign/1"
#: Largest number of points one matrix (or one range) may expand to.
MAX_POINTS = 100_000
#: Default pilot delay [s] and V_MCA bank angle [rad] when the campaign gives none.
DEFAULT_T_PD = 1.5
DEFAULT_BANK = math.radians(5.0)


# --- quantities -------------------------------------------------------------------------------


def _one_value(spec: QuantitySpec, value: Any) -> Any:
    """Refuse a list or a mapping where one value belongs."""
    if isinstance(value, (list, dict)):
        found = "a list" if isinstance(value, list) else "a mapping"
        raise ValueError(f"expected {spec.expected}, found {found} (lists and ranges belong in matrices)")
    return value


def _scalar(spec: QuantitySpec):
    """The field of one quantity value (a point, the defaults, a reference)."""
    return Annotated[spec.field(), BeforeValidator(functools.partial(_one_value, spec))]


def _choice(*values: str):
    return Literal[values]


#: The quantity type of every condition key: (dimension, bounds), or the allowed words.
_CONDITION_SPECS: dict[str, Any] = {
    "weight": QuantitySpec("mass", gt=0.0, expected="a positive mass such as '54 t'"),
    "cg": QuantitySpec("ratio", ge=0.0, le=1.0, expected="a CG between 0 % and 100 % MAC such as '25 %'"),
    "altitude": QuantitySpec("length", ge=-2000.0, le=15000.0,
                             expected="a pressure altitude from -2000 m to 15000 m such as '0 ft'"),
    "temperature": QuantitySpec("temperature", ge=183.15, le=333.15,
                                expected="an air temperature from -90 degC to 60 degC such as '15 degC'"),
    "delta_isa": QuantitySpec("temperature_difference", ge=-80.0, le=60.0,
                              expected="an ISA deviation from -80 to 60 delta_degC such as '10 delta_degC'"),
    "t_pd": QuantitySpec("time", ge=0.0, le=20.0, expected="a delay from 0 s to 20 s such as '1.5 s'"),
    "wind_speed": QuantitySpec("speed", ge=0.0, le=50.0, expected="a wind speed from 0 to 97 kt such as '5 kt'"),
    "wind_from": QuantitySpec("angle", ge=-2 * math.pi, le=2 * math.pi,
                              expected="a wind direction from -360 deg to 360 deg such as '90 deg'"),
    # a plain number; every other quantity needs units ("25 %" for cg)
    "rolling_friction": QuantitySpec("ratio", ge=0.0, le=0.2, bare_number=True,
                                     expected="a rolling friction coefficient from 0 to 0.2 such as 0.02"),
    "rotation_speed": QuantitySpec("speed", gt=0.0, expected="a positive rotation speed such as '120 kt'"),
    "deviation_limit": QuantitySpec("length", gt=0.0, expected="a positive deviation limit such as '9 m' or '30 ft'"),
    "bank": QuantitySpec("angle", ge=0.0, le=math.radians(30.0),
                         expected="a bank angle toward the live engine from 0 deg to 30 deg such as '5 deg'"),
    "thrust": QuantitySpec("force", gt=0.0, expected="a positive asymmetric thrust such as '200 kN'"),
    "failed_engine": Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]*$")],
    "nose_wheel": _choice("fixed", "castoring"),
    "deviation_at": _choice("cg", "main_gear"),
}

#: Which point kinds use which condition key.
CONDITION_KINDS: dict[str, frozenset[str]] = {
    **{k: frozenset({"vmcg", "vmca"}) for k in ("weight", "altitude", "temperature", "delta_isa", "failed_engine")},
    **{k: frozenset({"vmcg"}) for k in ("cg", "t_pd", "wind_speed", "wind_from", "rolling_friction",
                                         "nose_wheel", "rotation_speed", "deviation_limit", "deviation_at")},
    **{k: frozenset({"vmca"}) for k in ("bank", "thrust")},
}


def _scalar_type(name: str):
    spec = _CONDITION_SPECS[name]
    return _scalar(spec) if isinstance(spec, QuantitySpec) else spec


def expand_range(spec: Any, dimension: str, *, units_required: bool = True) -> list[str]:
    """The values of a matrix range ``{start, stop, step}`` (stop included), as strings with units.

    The values are written in the unit of ``start`` (``{start: "440000 lb", stop: "640000 lb",
    step: "2000 lb"}`` gives ``"440000 lb", "442000 lb", ..., "640000 lb"``), so a range and the same
    values listed by hand give the same points.

    Raises
    ------
    ValueError
        If a key is missing or unknown, the dimensions differ, the step is not positive, stop is
        below start, or the range has more than :data:`MAX_POINTS` values.
    """
    if not isinstance(spec, dict):
        raise ValueError(f"expected a range {{start, stop, step}}, found {spec!r}")
    keys = set(spec)
    if keys != {"start", "stop", "step"}:
        missing, unknown = {"start", "stop", "step"} - keys, keys - {"start", "stop", "step"}
        parts = ([f"missing {', '.join(sorted(missing))}"] if missing else []) + (
            [f"unknown {', '.join(sorted(map(str, unknown)))}"] if unknown else [])
        raise ValueError(f"a range needs exactly start, stop and step: {'; '.join(parts)}")
    si = {}
    for key in ("start", "stop", "step"):
        if units_required and not isinstance(spec[key], str):
            raise ValueError(f"range {key}: expected a value with units, found {spec[key]!r}")
        step_dimension = "temperature_difference" if dimension == "temperature" else dimension
        try:
            si[key] = to_si(spec[key], step_dimension if key == "step" else dimension)
        except UnitError as exc:
            raise ValueError(f"range {key}: {exc}") from None
    if not si["step"] > 0:
        raise ValueError(f"range step must be positive, found {spec['step']!r}")
    if si["stop"] < si["start"]:
        raise ValueError(f"range stop {spec['stop']!r} is below start {spec['start']!r}")
    n = int(math.floor((si["stop"] - si["start"]) / si["step"] + 1e-9)) + 1
    if n > MAX_POINTS:
        raise ValueError(f"the range has {n} values, more than {MAX_POINTS}")
    # write the values in the unit of start, as the user would list them
    ureg = registry()
    si_unit = DIMENSIONS[dimension][0] or "dimensionless"
    unit_text = _unit_text(spec["start"])
    values = []
    for i in range(n):
        x = si["start"] + i * si["step"]
        if not unit_text:
            values.append(f"{x:.12g}")
        else:
            magnitude = ureg.Quantity(x, si_unit).to(ureg.Quantity(1.0, unit_text.replace("^", "**")).units).magnitude
            values.append(f"{magnitude:.12g} {unit_text}")
    return values


def _unit_text(value: Any) -> str:
    """The unit as the user wrote it: ``"440000 lb"`` -> ``"lb"``; a bare number -> ``""``."""
    match = re.match(r"\s*[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?\s*(.*?)\s*$", str(value))
    return match.group(1) if match else ""


def _axis(name: str):
    """Matrix axis: one value, a list, or a range; stored as a list of (text, SI value)."""
    spec = _CONDITION_SPECS[name]

    def parse(value):
        if isinstance(spec, QuantitySpec):
            if isinstance(value, dict):
                raws: list = expand_range(value, spec.dimension, units_required=not spec.bare_number)
            else:
                raws = value if isinstance(value, list) else [value]
            if not raws:
                raise ValueError("an empty list: give at least one value")
            out, bad = [], []
            for i, raw in enumerate(raws):
                try:
                    out.append((str(raw), spec.parse(_one_value(spec, raw))))
                except ValueError as exc:
                    bad.append(f"item {i}: {exc}" if isinstance(value, list) else str(exc))
            if bad:
                raise ValueError("; ".join(bad))
            return out
        raws = value if isinstance(value, list) else [value]
        if not raws:
            raise ValueError("an empty list: give at least one value")
        return [(r, r) for r in raws]

    if isinstance(spec, QuantitySpec):
        return Annotated[list[tuple[str, float]], BeforeValidator(parse)]
    return Annotated[list[tuple[str, spec]], BeforeValidator(parse)]


# --- file models ------------------------------------------------------------------------------


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


_Conditions = create_model(
    "Conditions", __base__=_Model, **{name: (_scalar_type(name) | None, None) for name in _CONDITION_SPECS}
)
_Kind = Literal["vmcg", "vmca"]


_SPEED = QuantitySpec("speed", gt=0.0, expected="a positive speed such as '34.0 m/s', or not_demonstrable")
_Speed = _scalar(_SPEED)
#: A published V_MCG: a speed, or the word ``not_demonstrable``.
_SpeedOrNone = Annotated[float | str, BeforeValidator(
    lambda v: v if v == "not_demonstrable" else _SPEED.parse(_one_value(_SPEED, v)))]
_Sideslip = _scalar(QuantitySpec("angle", ge=0.0, le=math.pi / 2, expected="a sideslip magnitude such as '4.3 deg'"))


class Reference(_Model):
    """Published values of a V_MCG point, shown beside the results in the report (the physics
    never sees them; they are not part of the point's id or input hash)."""

    source: Annotated[str, Field(min_length=1)]  #: citation, e.g. "HUANG 2011, Table 1"
    vmcg: _SpeedOrNone | None = None  #: dynamic V_MCG, CAS [m/s], or ``not_demonstrable``
    vmcg_balance: _Speed | None = None  #: balance-method V_MCG, CAS [m/s]
    beta_k_balance: _Sideslip | None = None  #: |beta_k| at the balance [rad]

    def record(self) -> dict[str, Any]:
        """Plain data with the unit in each name (speeds m/s, angle deg)."""
        return {
            "source": self.source,
            "vmcg_mps": self.vmcg if isinstance(self.vmcg, float) else None,
            "vmcg_not_demonstrable": self.vmcg == "not_demonstrable",
            "vmcg_balance_mps": self.vmcg_balance,
            "beta_k_balance_deg": math.degrees(self.beta_k_balance) if self.beta_k_balance is not None else None,
        }


class PointSpec(_Conditions):
    """One explicit test point as written in the file (SI floats after validation)."""

    kind: _Kind
    label: str | None = None
    reference: Reference | None = None  #: published values to compare with (vmcg points)


_MatrixAxes = create_model(
    "MatrixAxes", __base__=_Model, **{name: (_axis(name) | None, None) for name in _CONDITION_SPECS}
)


class MatrixSpec(_MatrixAxes):
    """A matrix: every key a value, a list or a range; expanded as a cartesian product."""

    kind: _Kind
    label: str | None = None


class CampaignFile(_Model):
    """The campaign file as written."""

    format: Literal["flighttest-campaign/1"]
    title: Annotated[str, Field(min_length=1)]
    description: str = ""
    aircraft: Annotated[str, Field(min_length=1)]
    defaults: _Conditions = _Conditions()
    points: list[PointSpec] = []
    matrices: list[MatrixSpec] = []


# --- the loaded campaign ----------------------------------------------------------------------


@dataclass(frozen=True)
class TestPoint:
    """One test point, resolved and in SI, ready for the physics."""

    __test__ = False  # not a pytest test class

    point_id: str  #: kind and a short hash of the conditions, e.g. ``vmcg-3f9a0c21d7``
    label: str  #: readable description, e.g. ``table1 t_pd 1.5 s``
    kind: Literal["vmcg", "vmca"]
    conditions: GroundConditions | AirConditions  #: what the physics receives
    input_hash: str  #: sha256 of the conditions, the aircraft data and the flighttest version
    source: str  #: where in the file the point comes from, e.g. ``matrices.0`` or ``points.3``
    reference: dict[str, Any] | None = None  #: published values (``Reference.record()``), if given

    def conditions_record(self) -> dict[str, Any]:
        """The conditions with the unit in each name (SI, except angles in deg and CG in % MAC)."""
        return conditions_record(self.kind, self.conditions)


@dataclass(frozen=True)
class Campaign:
    """A loaded campaign: its points in file order, the aircraft, and hashes of both files."""

    path: Path  #: the campaign file
    title: str
    description: str
    aircraft_path: Path  #: the aircraft file (resolved against the campaign's folder)
    aircraft: Aircraft
    points: tuple[TestPoint, ...]
    campaign_sha256: str  #: of the campaign file's bytes
    aircraft_sha256: str  #: of the aircraft file's bytes


def _digest(obj: Any) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def _canonical(value: Any) -> Any:
    """Floats rounded to 12 significant digits (ids must not depend on the last bit)."""
    if isinstance(value, float):
        return 0.0 if abs(value) < 1e-9 else float(f"{value:.12g}")
    return value


def _file_sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def load_campaign(path: str | Path) -> Campaign:
    """Load, validate and expand a campaign file.

    Parameters
    ----------
    path : str or Path
        The campaign YAML file.

    Returns
    -------
    Campaign
        The points in file order: explicit points first, then each matrix in row-major order.

    Raises
    ------
    flighttest.errors.InputError
        Listing every problem found, each with file, line and field.
    """
    file = str(path)
    path = Path(path)
    try:
        data, root, text = load_yaml(path)
    except InputError as exc:  # whole-file problems (empty, unreadable) still name a line
        raise InputError([dataclasses.replace(p, line=p.line or 1) for p in exc.problems]) from None
    problems = list(_tags(text, file))
    if problems:
        raise InputError(problems)
    if not isinstance(data, dict):
        raise InputError.single(
            file, f"expected a mapping starting with 'format: {FORMAT}', found {type(data).__name__} {data!r:.60}", line=1
        )

    aircraft, aircraft_path, aircraft_problems = _load_aircraft(data.get("aircraft"), path, file, root)
    try:
        spec = CampaignFile.model_validate(data)
    except ValidationError as exc:
        raise InputError([_yaml11_hint(p) for p in problems_from_validation(exc, file, root)]
                         + aircraft_problems) from None
    if aircraft_problems:
        raise InputError(aircraft_problems)
    if not spec.points and not spec.matrices:
        raise InputError.single(file, "the campaign has no points: give 'points' or 'matrices'", line=line_of(root, ()))

    aircraft_sha256 = _file_sha256(aircraft_path)
    aircraft_digest = _digest(aircraft.model_dump(mode="json"))
    points, problems = _expand(spec, data, root, file, aircraft, aircraft_digest)
    if problems:
        raise InputError(problems)
    return Campaign(
        path=path,
        title=spec.title,
        description=spec.description,
        aircraft_path=aircraft_path,
        aircraft=aircraft,
        points=tuple(points),
        campaign_sha256=_file_sha256(path),
        aircraft_sha256=aircraft_sha256,
    )


def _yaml11_hint(problem: Problem) -> Problem:
    """YAML 1.1 reads ``no``, ``yes``, ``on``, ``off`` as booleans: say so where that bites."""
    if problem.message.endswith(("found False", "found True")):
        return dataclasses.replace(problem, message=problem.message + " (YAML reads yes/no/on/off as true/false: quote the word)")
    return problem


def _tags(text: str, file: str):
    """Every explicit YAML tag (``!!python/...``, ``!!binary``, ``!custom``): none are allowed."""
    try:
        for token in yaml.scan(text, Loader=yaml.SafeLoader):
            if isinstance(token, yaml.TagToken):
                handle, suffix = token.value
                yield Problem(file, token.start_mark.line + 1, "",
                              f"YAML tags are not allowed, found {(handle or '') + suffix!r}")
    except yaml.YAMLError:  # load_yaml has accepted the text already
        return


def _load_aircraft(value: Any, path: Path, file: str, root) -> tuple[Aircraft | None, Path | None, list[Problem]]:
    if not isinstance(value, str) or not value:
        return None, None, []  # reported by the model validation
    aircraft_path = (path.parent / value) if not Path(value).is_absolute() else Path(value)
    line = line_of(root, ("aircraft",))
    if not aircraft_path.is_file():
        return None, None, [Problem(file, line, "aircraft", f"aircraft file not found: {str(aircraft_path)!r}")]
    try:
        return load_aircraft(aircraft_path), aircraft_path, []
    except InputError as exc:
        return None, None, [Problem(file, line, "aircraft", f"the aircraft file {str(aircraft_path)!r} has "
                                    f"{len(exc.problems)} problem(s), listed below")] + exc.problems


def _expand(spec: CampaignFile, data: dict, root, file: str, aircraft: Aircraft, aircraft_digest: str):
    """All points of the campaign, resolved against the defaults and the aircraft."""
    problems: list[Problem] = []
    defaults = {k: v for k, v in spec.defaults.model_dump().items() if v is not None}
    default_origin = {k: ("defaults", k) for k in defaults}
    rows: list[tuple[str, str, dict, dict, tuple]] = []  # kind, label, values, origins, source loc
    references: dict[tuple, dict] = {}  # source loc -> Reference.record()

    for i, point in enumerate(spec.points):
        given = {k: v for k, v in point.model_dump(exclude={"kind", "label", "reference"}).items() if v is not None}
        raw = data["points"][i]
        label = point.label or _auto_label(point.kind, [(k, raw[k]) for k in given])
        rows.append((point.kind, label, given, {k: ("points", i, k) for k in given}, ("points", i)))
        if point.reference is not None:
            if point.kind != "vmcg":
                problems.append(Problem(file, line_of(root, ("points", i, "reference")), f"points.{i}.reference",
                                        "published reference values apply to vmcg points only"))
            references[("points", i)] = point.reference.record()

    for j, matrix in enumerate(spec.matrices):
        axes = {k: v for k, v in matrix.model_dump(exclude={"kind", "label"}).items() if v is not None}
        size = math.prod(len(v) for v in axes.values())
        if size > MAX_POINTS:
            problems.append(Problem(file, line_of(root, ("matrices", j)), f"matrices.{j}",
                                    f"the matrix expands to {size} points, more than {MAX_POINTS}"))
            continue
        names = [k for k in data["matrices"][j] if k in axes]  # file order: labels read as written
        varying = [k for k in names if len(axes[k]) > 1]
        prefix = matrix.label or f"matrix {j}"
        for combo in itertools.product(*(axes[k] for k in names)):
            values = {k: si for k, (_, si) in zip(names, combo)}
            texts = dict(zip(names, (text for text, _ in combo)))
            label = " ".join([prefix] + [f"{k} {texts[k]}" for k in varying])
            rows.append((matrix.kind, label, values, {k: ("matrices", j, k) for k in names}, ("matrices", j)))

    seen: dict[str, str] = {}
    points = []
    for kind, label, given, origins, loc in rows:
        source = ".".join(map(str, loc))
        wrong = [k for k in given if kind not in CONDITION_KINDS[k]]
        for k in wrong:
            other = next(iter(CONDITION_KINDS[k]))
            problems.append(Problem(file, line_of(root, origins[k]), ".".join(map(str, origins[k])),
                                    f"{k} applies to {other} points only, found it in a {kind} point"))
        if wrong:
            continue
        values = {k: v for k, v in defaults.items() if kind in CONDITION_KINDS[k]}
        where = {k: default_origin[k] for k in values}
        if "temperature" in given or "delta_isa" in given:  # the point's own temperature wins
            for k in ("temperature", "delta_isa"):
                values.pop(k, None)
        values.update(given)
        where.update(origins)
        point, point_problems = _resolve(kind, values, where, loc, aircraft, file, root)
        problems.extend(point_problems)
        if point is None:
            continue
        record = conditions_record(kind, point)
        point_id = f"{kind}-" + _digest({"kind": kind, **{k: _canonical(v) for k, v in record.items()}})[:10]
        if point_id in seen:
            problems.append(Problem(file, line_of(root, loc), source,
                                    f"duplicate point: same conditions as {seen[point_id]} (id {point_id})"))
            continue
        seen[point_id] = source
        input_hash = _digest({"point_id": point_id, "conditions": {k: _canonical(v) for k, v in record.items()},
                              "aircraft": aircraft_digest, "flighttest": __version__})
        points.append(TestPoint(point_id, label, kind, point, input_hash, source, references.get(loc)))
    return points, _unique(problems)


def _unique(problems: list[Problem]) -> list[Problem]:
    """Problems in order, each once (a bad default shows up in every point it reaches)."""
    return list(dict.fromkeys(problems))


def _auto_label(kind: str, items: list[tuple[str, Any]]) -> str:
    return " ".join([kind] + [f"{k} {v}" for k, v in items])


def _resolve(kind: str, values: dict, where: dict, loc: tuple, aircraft: Aircraft, file: str, root):
    """The physics conditions of one point, or the problems that prevent them."""
    problems = []
    point_line = line_of(root, loc)

    def problem(key: str | None, message: str):
        origin = where.get(key, loc) if key else loc
        problems.append(Problem(file, line_of(root, origin) or point_line, ".".join(map(str, origin)), message))

    missing = aircraft.missing_for(kind)
    if missing:
        problem(None, f"{kind} points need aircraft data the aircraft file lacks: {', '.join(missing)}")
    if "weight" not in values:
        problem(None, "weight: required field is missing (give it in the point or in defaults)")
    if "temperature" in values and "delta_isa" in values:
        problem("delta_isa", "give temperature or delta_isa, not both")
    engine = values.get("failed_engine", "critical")
    names = [e.name for e in aircraft.engines]
    if engine != "critical" and engine not in names:
        problem("failed_engine", f"expected 'critical' or an engine of the aircraft ({', '.join(names)}), found {engine!r}")
    if problems:
        return None, problems

    altitude = values.get("altitude", 0.0)
    if "temperature" in values:
        delta_isa = values["temperature"] - float(isa(altitude).temperature)
        if not -80.0 <= delta_isa <= 60.0:
            problem("temperature", f"the temperature is {delta_isa:+.1f} K from ISA at this altitude; expected -80 to +60 K")
            return None, problems
    else:
        delta_isa = values.get("delta_isa", 0.0)
    common = dict(mass=values["weight"], altitude=altitude, delta_isa=delta_isa, failed_engine=engine)
    if kind == "vmca":
        return AirConditions(bank=values.get("bank", DEFAULT_BANK), thrust=values.get("thrust"), **common), []
    return GroundConditions(
        cg=values.get("cg", aircraft.aerodynamics.reference_cg),
        t_pd=values.get("t_pd", DEFAULT_T_PD),
        wind_speed=values.get("wind_speed", 0.0),
        wind_from=values.get("wind_from", 0.0),
        rolling_friction=values.get("rolling_friction", aircraft.gear.rolling_friction),
        nose_wheel=values.get("nose_wheel", aircraft.gear.nose_wheel),
        rotation_speed=values.get("rotation_speed", aircraft.takeoff.rotation_speed),
        deviation_limit=values.get("deviation_limit", DEVIATION_LIMIT),
        deviation_at=values.get("deviation_at", "cg"),
        **common,
    ), []
