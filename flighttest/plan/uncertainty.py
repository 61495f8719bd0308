"""The ``uncertainty:`` section of a campaign: Monte Carlo samples and a one-at-a-time sensitivity
of V_MCG to uncertain conditions.

::

    uncertainty:
      samples: 500                 # Monte Carlo samples of each base point
      seed: 14                     # the same seed draws the same samples (numpy PCG64)
      points: [twin t_pd 1 s]      # base points by label; default every V_MCG point
      inputs:                      # any V_MCG condition key, and ``crosswind``
        t_pd: {distribution: normal, mean: 1 s, sd: 0.2 s, low: 0.5 s, high: 1.6 s}
        runway_friction_factor: {distribution: uniform, low: 0.7, high: 1.0}
        spool_down_time_constant: {distribution: triangular, low: 0.5 s, mode: 0.7 s, high: 1.2 s}
        crosswind: {distribution: normal, mean: 0 kt, sd: 4 kt, low: -10 kt, high: 10 kt}

Every distribution has bounds ``low`` and ``high`` (values with the key's units): ``uniform``
between them, ``triangular`` with its ``mode``, ``normal`` with ``mean`` and ``sd`` truncated at
them (drawn by the inverse normal CDF of a uniform number between the bounds' CDF values). A drawn
value replaces the base point's value of the key; ``crosswind`` (from the right positive, a speed)
sets ``wind_speed`` to its magnitude and ``wind_from`` to +-90 deg. Every sample and every bound
must be a valid value of its key (the bounds are checked when the campaign loads).

The values are drawn here, in the main process, before anything runs: input by input in the
file's order, ``samples`` values each, from ``numpy.random.default_rng(seed)``; sample ``j`` of
every base point uses the same values (common random numbers). Each sample is an ordinary
:class:`~flighttest.campaign.TestPoint` (source ``uncertainty.<b>.sample.<j>``, ``sample_of`` its
base point's conditions), resolved like a point of the file (a sampled weight takes its V_R from
the schedule), so local processes, Dask and ``--resume`` treat it as any point and the results do
not depend on the executor or ``--jobs``. The tornado points (``uncertainty.<b>.<key>.low|high``)
set one input at a bound, the others at the base point's values. A generated point whose
conditions equal another point's is that point. Statistics: :mod:`flighttest.plan.uncertainty_stats`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..campaign import identity
from ..campaign.expansion import Row
from ..campaign.fields import QUANTITIES
from ..campaign.points import TestPoint
from ..campaign.resolution import resolve
from ..core.condition_keys import kinds_of
from ..errors import Problem
from ..fileformat.quantities import QuantitySpec
from ..fileformat.yamlfile import line_of
from ..rundir.columns import conditions_record
from .uncertainty_spec import UncertaintySpec

if TYPE_CHECKING:
    import yaml

    from ..aircraft import Aircraft

__all__ = ["Uncertainty", "UncertainInput", "BasePoint", "make_uncertainty", "generated_points", "INPUT_KEYS"]

_CROSSWIND = QuantitySpec("speed", ge=-50.0, le=50.0, expected="a crosswind from -97 to 97 kt such as '5 kt'")
#: The keys a distribution may be given for: every quantity of a V_MCG point except the air
#: temperature (give ``delta_isa``), and ``crosswind``.
INPUT_KEYS: dict[str, QuantitySpec] = {
    **{k: s for k, s in QUANTITIES.items() if "vmcg" in kinds_of(k) and k != "temperature"},
    "crosswind": _CROSSWIND,
}
_PARAMETERS = {"normal": ("mean", "sd"), "uniform": (), "triangular": ("mode",)}


@dataclass(frozen=True)
class UncertainInput:
    """One uncertain input, SI: its distribution, bounds and drawn values."""

    key: str
    distribution: str
    low: float
    high: float
    parameters: dict[str, float]  #: ``mean`` and ``sd`` (normal) or ``mode`` (triangular)
    values: tuple[float, ...]  #: the drawn values, sample order


@dataclass(frozen=True)
class BasePoint:
    """A base point with the ids of its samples and of its tornado points."""

    point_id: str
    label: str
    sample_ids: tuple[str, ...]  #: sample order
    tornado: dict[str, tuple[str, str]]  #: input key -> (id at ``low``, id at ``high``)


@dataclass(frozen=True)
class Uncertainty:
    """The loaded section: the inputs and, per base point, the points generated for it."""

    samples: int
    seed: int
    inputs: tuple[UncertainInput, ...]
    bases: tuple[BasePoint, ...]

    def to_dict(self) -> dict:
        """Plain data for ``uncertainty.json`` in the run directory (SI, as in the point records)."""
        return {"samples": self.samples, "seed": self.seed,
                "inputs": [{"key": i.key, "distribution": i.distribution, "low": i.low, "high": i.high,
                            **i.parameters} for i in self.inputs],
                "bases": [{"point_id": b.point_id, "label": b.label, "sample_ids": list(b.sample_ids),
                           "tornado": {k: list(v) for k, v in b.tornado.items()}} for b in self.bases]}


def _draw(rng: np.random.Generator, distribution: str, low: float, high: float, p: dict[str, float],
          n: int) -> np.ndarray:
    """``n`` values of one distribution between ``low`` and ``high``."""
    if distribution == "uniform":
        return rng.uniform(low, high, n)
    if distribution == "triangular":
        return rng.triangular(low, p["mode"], high, n) if high > low else np.full(n, low)
    from scipy.special import ndtr, ndtri  # the normal CDF and its inverse

    a, b = ndtr((low - p["mean"]) / p["sd"]), ndtr((high - p["mean"]) / p["sd"])
    return np.clip(p["mean"] + p["sd"] * ndtri(rng.uniform(a, b, n)), low, high)


def _read_inputs(spec: UncertaintySpec, file: str, root) -> tuple[list[UncertainInput], list[Problem]]:
    """The inputs in file order, their values drawn, or the problems with them."""
    problems, inputs = [], []

    def problem(loc: tuple, message: str):
        problems.append(Problem(file, line_of(root, loc), ".".join(map(str, loc)), message))

    keys = list(spec.inputs)
    if "crosswind" in keys and {"wind_speed", "wind_from"} & set(keys):
        problem(("uncertainty", "inputs", "crosswind"), "give either crosswind or wind_speed/wind_from, not both")
    rng = np.random.default_rng(spec.seed)
    for key, dist in spec.inputs.items():
        loc = ("uncertainty", "inputs", key)
        key_spec = INPUT_KEYS.get(key)
        if key_spec is None:
            problem(loc, f"expected an uncertain V_MCG condition: one of {', '.join(INPUT_KEYS)}")
            continue
        names = ("low", "high") + _PARAMETERS[dist.distribution]
        values: dict[str, float] = {}
        for name in names:
            raw = getattr(dist, name)
            if raw is None:
                problem(loc, f"a {dist.distribution} distribution needs {', '.join(names)}; {name} is missing")
                continue
            reader = (QuantitySpec(key_spec.dimension, gt=0.0, bare_number=key_spec.bare_number,
                                   expected=f"a positive spread in the units of {key}") if name == "sd" else key_spec)
            try:
                values[name] = reader.parse(raw)
            except ValueError as exc:
                problem(loc + (name,), str(exc))
        extra = [n for n in ("mean", "sd", "mode") if n not in names and getattr(dist, n) is not None]
        if extra:
            problem(loc, f"a {dist.distribution} distribution takes {', '.join(names)}, not {', '.join(extra)}")
        if len(values) < len(names) or extra:
            continue
        low, high = values.pop("low"), values.pop("high")
        inside = values.get("mode", values.get("mean", low))
        if not low <= inside <= high:
            order = " <= ".join(("low", *names[2:3], "high"))
            problem(loc, f"expected {order}, found low {dist.low!r}, high {dist.high!r}"
                    + (f", {names[2]} {getattr(dist, names[2])!r}" if len(names) > 2 else ""))
            continue
        if dist.distribution == "uniform" and low == high:  # a constant, not an uncertain input
            problem(loc, f"a uniform distribution needs low < high, found low {dist.low!r}, high {dist.high!r}: "
                    f"give a fixed {key} in the point or defaults, or widen the bounds")
            continue
        drawn = _draw(rng, dist.distribution, low, high, values, spec.samples)
        inputs.append(UncertainInput(key, dist.distribution, low, high, values, tuple(float(v) for v in drawn)))
    return inputs, problems


def _as_conditions(values: dict[str, float]) -> dict[str, float]:
    """Input values as condition keys (``crosswind`` becomes wind speed and direction)."""
    out = dict(values)
    if "crosswind" in out:
        x = out.pop("crosswind")
        out["wind_speed"], out["wind_from"] = abs(x), math.copysign(math.pi / 2, x)
    return out


def generated_points(spec: UncertaintySpec | None, vmcg_points: int) -> int:
    """How many points the section ``spec`` adds at most to a campaign of ``vmcg_points`` V_MCG
    points: per base point its samples and two bounds per input (before a generated point equal to
    another merges with it)."""
    if spec is None:
        return 0
    bases = len(set(spec.points)) if spec.points is not None else vmcg_points
    return bases * (spec.samples + 2 * len(spec.inputs))


def make_uncertainty(spec: UncertaintySpec | None, points: list[TestPoint], rows: list[Row],
                     defaults: dict[str, Any], aircraft: Aircraft, file: str,
                     root: yaml.Node | None) -> tuple[Uncertainty | None, list[TestPoint], list[Problem]]:
    """The section ``spec`` over the campaign's ``points`` (``rows``: their rows, one each, in order).

    Returns
    -------
    (Uncertainty or None, list of TestPoint, list of Problem)
        The plan, the points to append to the campaign (new ids only, in base, sample, tornado
        order), and every problem.
    """
    if spec is None:
        return None, [], []
    inputs, problems = _read_inputs(spec, file, root)
    vmcg = [p for p in points if p.kind == "vmcg"]
    if spec.points is None:
        bases = vmcg
    else:
        by_label = {p.label: p for p in vmcg}
        missing = [name for name in spec.points if name not in by_label]
        if missing:
            problems.append(Problem(file, line_of(root, ("uncertainty", "points")), "uncertainty.points",
                                    f"no V_MCG point is labelled {', '.join(map(repr, missing))}"))
        bases = [by_label[name] for name in dict.fromkeys(spec.points) if name in by_label]
    if not bases and not problems:
        problems.append(Problem(file, line_of(root, ("uncertainty",)), "uncertainty",
                                "the campaign has no V_MCG point to apply the uncertainty to"))
    if problems:
        return None, [], problems

    aircraft_digest = identity.digest(aircraft.model_dump(mode="json"))
    known = {p.point_id: p for p in points}
    row_of = {p.point_id: row for p, row in zip(points, rows)}
    new: list[TestPoint] = []
    loc = ("uncertainty", "inputs")
    origins = {i.key: loc + (i.key,) for i in inputs} | {"wind_speed": loc + ("crosswind",),
                                                          "wind_from": loc + ("crosswind",)}

    def point(base: TestPoint, row: Row, values: dict[str, float], source: str, label: str) -> str | None:
        sampled = _as_conditions(values)
        sample_row = Row("vmcg", label, {**row.values, **sampled}, {**row.origins, **origins}, row.loc)
        conditions, found = resolve(sample_row, defaults, aircraft, file, root)
        if conditions is None:
            problems.extend(Problem(p.file, p.line, p.field, f"{source} ({label}): {p.message}") for p in found)
            return None
        record = conditions_record("vmcg", conditions)
        point_id = identity.point_id("vmcg", record)
        if point_id not in known:
            input_hash = identity.input_hash(point_id, {**record, "uncertainty_sample": True}, aircraft_digest)
            known[point_id] = TestPoint(point_id, label, "vmcg", conditions, input_hash, source,
                                        sample_of=base.conditions)
            new.append(known[point_id])
        return point_id

    plan_bases = []
    for b, base in enumerate(bases):
        row = row_of[base.point_id]
        sample_ids = [point(base, row, {i.key: i.values[j] for i in inputs}, f"uncertainty.{b}.sample.{j}",
                            f"{base.label} sample {j}") for j in range(spec.samples)]
        tornado = {i.key: tuple(point(base, row, {i.key: v}, f"uncertainty.{b}.{i.key}.{end}",
                                      f"{base.label} {i.key} {end}") for end, v in (("low", i.low), ("high", i.high)))
                   for i in inputs}
        if len(problems) > 20:
            break
        plan_bases.append(BasePoint(base.point_id, base.label, tuple(sample_ids), tornado))
    if problems:
        return None, [], list(dict.fromkeys(problems))[:20]
    return Uncertainty(spec.samples, spec.seed, tuple(inputs), tuple(plan_bases)), new, []
