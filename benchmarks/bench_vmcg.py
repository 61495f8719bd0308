"""Benchmark: one V_MCG search (example aircraft, t_pd = 1.5 s, tolerance 0.1 m/s).

Ours: :func:`flighttest.ground.search.search_model` (compiled fixed-step RK4, events inside the
step). Baseline, same process, same model and the same engine-failure speeds as the search tried:
scipy ``solve_ivp`` (RK45, rtol 1e-6) on a straightforward right-hand side — the model's
equations as plain Python (``derivatives.py_func``), with the path-parallel and liftoff events as
solve_ivp events. Its force and pilot functions stay compiled, called through numba's dispatcher
(about 4 us a call with the named-tuple parameters, 0.3 us with the flat parameter array of
before), so compare ``vmcg_search_ms`` across versions rather than the ratio. Prints medians; the
last line is::

    vmcg_search_ms=<median> baseline_ms=<median> ratio=<baseline/ours>

Run: ``python benchmarks/bench_vmcg.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from flighttest import GroundConditions, load_aircraft
from flighttest.atmosphere import cas_to_tas
from flighttest.ground.model import N_STATE, State, derivatives, n_outputs
from flighttest.ground.parameters import build_model
from flighttest.ground.search import search_model

AIRCRAFT = Path(__file__).resolve().parents[1] / "campaigns" / "aircraft" / "huang2011-4eng.yaml"


def baseline_run(model, V_ef: float) -> float:
    """d_max [m] of one run by solve_ivp on the plain right-hand side."""
    params = model.params
    rhs_py = derivatives.py_func
    outputs = np.zeros(n_outputs(len(model.engine_names)))

    def rhs(t, s, reacted):
        ds = np.zeros(N_STATE)
        rhs_py(t, s, reacted, params, model.tables, ds, outputs)
        return ds

    def parallel(t, s, reacted):
        return s[State.CHI] if t > 0.05 else 1.0

    parallel.terminal, parallel.direction = True, -1.0

    def liftoff(t, s, reacted):
        return s[State.V_K] - params.rotation_speed_tas

    liftoff.terminal, liftoff.direction = True, 1.0
    s0 = np.zeros(N_STATE)
    s0[State.V_K] = float(cas_to_tas(V_ef, model.atmosphere))
    first = solve_ivp(rhs, (0.0, model.t_pd), s0, args=(False,), rtol=1e-6, atol=1e-8)
    second = solve_ivp(rhs, (model.t_pd, 60.0), first.y[:, -1], args=(True,), rtol=1e-6, atol=1e-8,
                       events=(parallel, liftoff))
    return float(max(np.max(np.abs(first.y[State.Y_E])), np.max(np.abs(second.y[State.Y_E]))))


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args(argv)
    aircraft = load_aircraft(AIRCRAFT)
    cond = GroundConditions(mass=54_000.0, cg=0.25, t_pd=1.5, failed_engine="right_outboard")
    model = build_model(aircraft, cond, "right_outboard")
    result = search_model(model, cond)  # compile / load the numba cache first
    speeds = [run.summary.V_ef for run in result.runs]

    ours = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        search_model(model, cond)
        ours.append(time.perf_counter() - t0)
    base = []
    for _ in range(max(3, args.repeat // 10)):
        t0 = time.perf_counter()
        for V in speeds:
            baseline_run(model, V)
        base.append(time.perf_counter() - t0)
    ours_ms, base_ms = 1e3 * statistics.median(ours), 1e3 * statistics.median(base)
    print(f"V_MCG = {result.V_mcg:.2f} m/s from {len(speeds)} runs")
    print(f"vmcg_search_ms={ours_ms:.2f} baseline_ms={base_ms:.1f} ratio={base_ms / ours_ms:.1f}")


if __name__ == "__main__":
    main()
