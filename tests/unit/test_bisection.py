"""The search's last bisection in fewer runs (:mod:`flighttest.ground.bisection`): plain bisection's
answer to the bit."""

from types import SimpleNamespace

import numpy as np
import pytest

from flighttest.ground.bisection import halves, lowest_pass

LIMIT = 9.0


def _run(V, d):
    return SimpleNamespace(summary=SimpleNamespace(V_ef=V, d=d))


def _search(d_of, lo, hi, tolerance=0.1, shape=True):
    """lowest_pass on the deviation ``d_of(V)`` [m] (pass: within LIMIT); returns (answer, speeds run)."""
    runs = [_run(lo, d_of(lo)), _run(hi, d_of(hi)), _run(hi + 2.0, d_of(hi + 2.0))]
    start = len(runs)

    def simulate(V):
        runs.append(_run(V, d_of(V)))
        return runs[-1]

    best = lowest_pass(lo, runs[1], halves(tolerance), simulate, lambda r: r.summary.d <= LIMIT,
                       (lambda r: r.summary.d - LIMIT) if shape else (lambda r: None), runs)
    return best.summary.V_ef, [r.summary.V_ef for r in runs[start:]]


def _plain(d_of, lo, hi, tolerance=0.1):
    """The search's loop before: one run per halving."""
    n = 0
    while hi - lo > tolerance:
        mid, n = 0.5 * (lo + hi), n + 1
        if d_of(mid) <= LIMIT:
            hi = mid
        else:
            lo = mid
    return hi, n


def _deviation(root, slope=0.75, curvature=0.11):
    """A d_max(V_EF) like the HUANG example's: falling and convex, LIMIT at ``root``."""
    return lambda V: LIMIT - slope * (V - root) + curvature * (V - root) ** 2


@pytest.mark.parametrize("seed", range(5))
def test_the_answer_is_plain_bisections_to_the_bit_in_fewer_runs(seed):
    rng = np.random.default_rng(seed)
    total_plain = total = 0
    for _ in range(200):
        lo = float(np.round(rng.uniform(30.0, 60.0), 2))
        root = lo + float(rng.uniform(0.001, 1.999))
        slope = float(rng.uniform(0.3, 1.5))  # monotone over the bracket: |curvature| < slope / 4
        d_of = _deviation(root, slope=slope, curvature=float(rng.uniform(-0.24, 0.24)) * slope)
        answer, speeds = _search(d_of, lo, lo + 2.0)
        expected, n = _plain(d_of, lo, lo + 2.0)
        assert answer == expected  # the same float
        assert len(set(speeds)) == len(speeds)
        total_plain, total = total_plain + n, total + len(speeds)
    assert total <= 0.7 * total_plain  # five halvings from 2 m/s to 0.1 m/s: about three runs instead


def test_the_huang_example_takes_three_runs_instead_of_five():
    # the scan's failure at 38.67 m/s (d_max 10.55 m) and passes at 40.67 (8.12) and 42.67 (6.56)
    points = {38.67: 10.55, 40.67: 8.12, 42.67: 6.56}
    d_of = lambda V: points.get(V, 9.0 - 0.72 * (V - 39.83) + 0.11 * (V - 39.83) ** 2)  # noqa: E731
    answer, speeds = _search(d_of, 38.67, 40.67)
    assert answer == _plain(d_of, 38.67, 40.67)[0] == 39.8575
    assert len(speeds) == 3


def test_without_a_deviation_to_interpolate_it_is_plain_bisection_run_by_run():
    d_of = _deviation(39.83)
    answer, speeds = _search(d_of, 38.67, 40.67, shape=False)
    expected, n = _plain(d_of, 38.67, 40.67)
    assert answer == expected and len(speeds) == n


def test_a_failure_above_a_pass_falls_back_to_run_by_run_and_ends_on_a_run_pair():
    # passes from 39.2 up except a hole at 39.6-39.7: not monotone
    d_of = lambda V: 10.0 if V < 39.2 or 39.6 <= V < 39.7 else 8.0  # noqa: E731
    answer, speeds = _search(d_of, 38.67, 40.67)
    assert d_of(answer) <= LIMIT
    below = max(V for V in speeds + [38.67] if V < answer)
    assert d_of(below) > LIMIT and answer - below <= 0.1  # a failure run within the tolerance below
