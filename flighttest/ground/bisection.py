"""The V_MCG search's bisections (its last one, and its scan's after a jump), in fewer runs and with plain
bisection's answer to the bit.

Bisection between a failing speed ``lo`` and a passing speed ``hi`` halves the bracket until it is no
wider than the tolerance and returns its passing end: one run per halving, five from the search's
2 m/s scan step to 0.1 m/s. The speeds it can try are fixed by ``lo``, ``hi`` and the tolerance
(the midpoints, in floating point, of every path it can take), and under the search's assumption
that the outcome is monotone in the speed within the bracket (a pass at V passes at every higher
speed), a midpoint's outcome is known without a run once a pass at or below it, or a failure at or
above it, is known. Its answer is then fixed by two runs: the adjacent pair of its final bracket
that straddles the limit crossing.

:func:`lowest_pass` runs that pair first. It interpolates where the caller's margin (the search's:
1 / limit - 1 / d_max, negative within the limit) crosses zero through the runs known so far,
quadratic through the bracket's two ends and the nearest third run with a margin, else linear,
follows the bisection with the outcomes known and the predicted ones, and runs the unknown end of
the predicted final bracket (the passing end first). After :data:`_PREDICTED` such runs the next is
bisection's own next midpoint, so a poor prediction costs at most about four times bisection's
runs. The answer is bisection's replayed on the outcomes known, and both ends of its final bracket
are run (a pass, and a failure within the tolerance below): the same speed, to the bit, as
bisection run by run whenever the outcome is monotone. Runs that contradict monotony (a failure
above a pass) end the prediction: bisection then goes on run by run, reusing the runs made at its
midpoints. The same function bisects the search's scan grid (by index) where a jump of the scan
lands on a failure (:mod:`flighttest.ground.search`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

from ..core.results import EngineFailureRun

__all__ = ["lowest_pass", "halves"]

#: Predicted runs in a row before one of bisection's own midpoints: the straddling pair, and one more for
#: a prediction a grid cell (0.0625 m/s from a 2 m/s bracket) off; the runs next to it then pin it.
_PREDICTED = 3


def lowest_pass(lo: float, hi: EngineFailureRun, split: Callable[[float, float], float | None],
                simulate: Callable[[float], EngineFailureRun], passes: Callable[[EngineFailureRun], bool],
                excess: Callable[[EngineFailureRun], float | None], runs: list[EngineFailureRun]) -> EngineFailureRun:
    """The lowest passing run of the bisection of ``[lo, hi]``.

    Parameters
    ----------
    lo : float
        A failing engine-failure speed [m/s].
    hi : EngineFailureRun
        A passing run above ``lo``.
    split : callable
        The bisection's midpoint of a bracket (lo, hi) [m/s], None when it is narrow enough:
        :func:`halves` (the speeds) or the scan's grid (its indices).
    simulate : callable
        Runs one engine-failure speed and appends the run to ``runs``.
    passes : callable
        Whether a run demonstrates control.
    excess : callable
        The run's margin, negative within the limit and zero at it, or None when the run gives
        none to interpolate (a failure of another kind).
    runs : list
        The runs so far (its entries inside the bracket decide outcomes; the nearest with a margin
        shape the interpolation), appended to by ``simulate``.
    """
    V_hi = hi.summary.V_ef
    predicted = 0  # predicted runs since bisection's own last midpoint
    while True:
        known = {r.summary.V_ef: r for r in runs if lo <= r.summary.V_ef <= V_hi}
        low_pass = min(U for U, r in known.items() if passes(r))
        high_fail = max(U for U, r in known.items() if not passes(r))
        monotone = high_fail < low_pass

        def outcome(V: float) -> bool | None:
            """V's outcome where the runs decide it (monotone: from the lowest pass up and the highest failure
            down; else only a run at V), else None."""
            if not monotone:
                return passes(known[V]) if V in known else None
            return True if V >= low_pass else False if V <= high_fail else None

        path = _replay(lo, V_hi, split, outcome)
        if path.unknown is None:
            # the answer stands on runs at both ends of the final bracket: a pass, and a failure below it
            missing = [V for V in (path.hi, path.lo) if V not in known]
            if not missing:
                return known[path.hi]
            simulate(missing[0])
            continue
        root = _crossing(known, runs, excess) if monotone and predicted < _PREDICTED else None
        if root is None:
            V, predicted = path.unknown, 0  # bisection's next midpoint
        else:
            end = _replay(lo, V_hi, split, lambda V: V >= root if outcome(V) is None else outcome(V))
            V, predicted = (end.hi if outcome(end.hi) is None else end.lo), predicted + 1
        simulate(V)


class _Path(NamedTuple):
    """Where a replayed bisection stopped: its bracket, and the first midpoint without an outcome (or None)."""

    lo: float
    hi: float
    unknown: float | None


def halves(tolerance: float) -> Callable[[float, float], float | None]:
    """Bisection's split of a speed bracket until it is no wider than ``tolerance`` [m/s] (the search's arithmetic)."""
    return lambda lo, hi: 0.5 * (lo + hi) if hi - lo > tolerance else None


def _replay(lo: float, hi: float, split: Callable[[float, float], float | None],
            outcome: Callable[[float], bool | None]) -> _Path:
    """Bisection of [lo fail, hi pass] on ``outcome``, stopped at a None."""
    while (mid := split(lo, hi)) is not None:
        passed = outcome(mid)
        if passed is None:
            return _Path(lo, hi, mid)
        if passed:
            hi = mid
        else:
            lo = mid
    return _Path(lo, hi, None)


def _crossing(known: dict[float, EngineFailureRun], runs: list[EngineFailureRun],
              excess: Callable[[EngineFailureRun], float | None]) -> float | None:
    """The speed [m/s] where the interpolated margin crosses zero inside the known bracket, or None.

    The bracket's ends are the highest known failure with a margin and the lowest known pass; the
    third point of the quadratic is the nearest other run with a margin (from the scan).
    """
    points = {r.summary.V_ef: excess(r) for r in runs}
    points = {V: e for V, e in points.items() if e is not None and math.isfinite(e)}
    fails = [V for V in known if V in points and points[V] > 0.0]
    passes = [V for V in known if V in points and points[V] <= 0.0]
    if not fails or not passes or max(fails) >= min(passes):
        return None
    a, b = max(fails), min(passes)
    others = sorted((V for V in points if V not in (a, b)), key=lambda V: min(abs(V - a), abs(V - b)))
    root = _quadratic_root(a, b, others[0], points) if others else None
    if root is None:  # secant through the two ends
        root = a + (b - a) * points[a] / (points[a] - points[b])
    return root if a < root < b else None


def _quadratic_root(a: float, b: float, c: float, y: dict[float, float]) -> float | None:
    """The root in (a, b) of the parabola through (a, y_a), (b, y_b), (c, y_c), or None (Newton's form)."""
    ya, yb, yc = y[a], y[b], y[c]
    f_ab = (yb - ya) / (b - a)
    f_abc = ((yc - yb) / (c - b) - f_ab) / (c - a)
    # y(V) = ya + (V - a) (f_ab + f_abc (V - b)) = f_abc u^2 + (f_ab - f_abc (b - a)) u + ya with u = V - a
    p, q = f_abc, f_ab - f_abc * (b - a)
    if p == 0.0:
        return None if q == 0.0 else a - ya / q
    disc = q * q - 4.0 * p * ya
    if disc < 0.0:
        return None
    for u in ((-q - math.sqrt(disc)) / (2.0 * p), (-q + math.sqrt(disc)) / (2.0 * p)):
        if 0.0 < u < b - a:
            return a + u
    return None
