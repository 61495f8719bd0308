"""Benchmark: one V_MCG search (example aircraft, t_pd = 1.5 s, tolerance 0.1 m/s).

Ours: :func:`flighttest.ground.search.search_model` (compiled fixed-step RK4 with exact surface
lags, events inside the step, runs to completed recovery). Baseline, the best general alternative
in the same process: scipy ``solve_ivp`` (RK45, rtol 1e-6, atol 1e-8) on the *compiled*
right-hand side, the model's :func:`~flighttest.ground.model.derivatives` inside a numba function
that holds the point's parameters as compile-time constants (so each call costs one dispatch, no
named-tuple unboxing), integrating the same engine-failure speeds over the same time spans as the
search's runs (the pilot's reaction as a break, liftoff as a terminal event). A second figure,
``plain_python_ms``, is the same with the right-hand side as plain Python (``derivatives.py_func``,
its force and pilot functions called through numba's dispatcher). Prints medians; the last line is::

    vmcg_search_ms=<median> baseline_ms=<median> ratio=<baseline/ours> ns_per_step=<search / steps> runs=<per search>

``ns_per_step`` is the search's median time over its RK4 steps (the rows of its runs' histories less
one each: a step cut at an event inside it counts once), Python per run included.

Run: ``python benchmarks/bench_vmcg.py [--repeat N]`` (one core: ``taskset -c 0 python ...``).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
from numba import njit
from scipy.integrate import solve_ivp

from flighttest import GroundConditions, load_aircraft
from flighttest.core.atmosphere import cas_to_tas
from flighttest.ground.model import N_STATE, Output, State, derivatives, n_outputs
from flighttest.ground.parameters import build_model
from flighttest.ground.search import search_model
from flighttest.ground.simulate import run_model

AIRCRAFT = Path(__file__).resolve().parents[1] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"


def compiled_rhs(model):
    """The model's right-hand side as one compiled function of (t, state, reacted)."""
    params, tables = model.params, model.packed
    n_out = n_outputs(len(model.engine_names))

    @njit
    def rhs(t, s, reacted):
        ds, out = np.zeros(N_STATE), np.zeros(n_out)
        derivatives(t, s, reacted, params, tables, ds, out)
        return ds

    return rhs


def plain_rhs(model):
    """The model's right-hand side in plain Python (its kernels through numba's dispatcher)."""
    params, tables, rhs_py = model.params, model.packed, derivatives.py_func
    out = np.zeros(n_outputs(len(model.engine_names)))

    def rhs(t, s, reacted):
        ds = np.zeros(N_STATE)
        rhs_py(t, s, reacted, params, tables, ds, out)
        return ds

    return rhs


def baseline_run(model, rhs, V_ef: float, t_end: float) -> float:
    """d_max [m] of one run by solve_ivp from the cut to ``t_end`` [s] (or liftoff)."""
    params = model.params

    def liftoff(t, s, reacted):
        return s[State.V_K] - params.rotation_speed_tas

    liftoff.terminal, liftoff.direction = True, 1.0
    s0 = np.zeros(N_STATE)
    s0[State.V_K] = float(cas_to_tas(V_ef, model.atmosphere))
    out = np.zeros(n_outputs(len(model.engine_names)))
    derivatives(0.0, s0, False, params, model.packed, np.zeros(N_STATE), out)
    s0[State.DELTA_E] = out[Output.ELEVATOR_COMMAND]
    y_max = 0.0
    t0, s = 0.0, s0
    if model.t_pd > 0.0:
        first = solve_ivp(rhs, (0.0, min(model.t_pd, t_end)), s0, args=(False,), rtol=1e-6, atol=1e-8)
        y_max, t0, s = float(np.max(first.y[State.Y_E])), first.t[-1], first.y[:, -1]
    if t_end > t0:
        second = solve_ivp(rhs, (t0, t_end), s, args=(True,), rtol=1e-6, atol=1e-8, events=(liftoff,))
        y_max = max(y_max, float(np.max(second.y[State.Y_E])))
    return y_max


def _median_ms(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e3 * statistics.median(times)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args(argv)
    aircraft = load_aircraft(AIRCRAFT)
    cond = GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard")
    model = build_model(aircraft, cond, "right_outboard")
    result = search_model(model, cond)  # compile / load the numba cache first
    spans = [(run.summary.V_ef, run.summary.t_end) for run in result.runs]
    limit, stop = cond.deviation_limit, 2.0 * cond.deviation_limit
    steps = sum(len(run_model(model, V, deviation_limit=limit, stop_deviation=stop, keep_history=True).history.t) - 1
                for V, _ in spans)
    fast, slow = compiled_rhs(model), plain_rhs(model)
    for V, t_end in spans[:1]:
        baseline_run(model, fast, V, t_end)  # compile the baseline's right-hand side

    ours_ms = _median_ms(lambda: search_model(model, cond), args.repeat)
    base_ms = _median_ms(lambda: [baseline_run(model, fast, V, t) for V, t in spans], max(3, args.repeat // 5))
    plain_ms = _median_ms(lambda: [baseline_run(model, slow, V, t) for V, t in spans], 3)
    print(f"V_MCG = {result.V_mcg:.2f} m/s from {len(spans)} runs")
    print(f"plain_python_ms={plain_ms:.1f} (solve_ivp on the plain-Python right-hand side)")
    print(f"vmcg_search_ms={ours_ms:.2f} baseline_ms={base_ms:.1f} ratio={base_ms / ours_ms:.1f} "
          f"ns_per_step={1e6 * ours_ms / steps:.0f} runs={len(spans)}")


if __name__ == "__main__":
    main()
