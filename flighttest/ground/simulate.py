"""One engine-failure run of the takeoff (HUANG 2011 sections 3-5 and step 4 of section 6).

From the engine-failure speed on the centerline, the aircraft-pilot model is integrated until the
path is parallel to the centerline again (d_max is reached there), liftoff at V_R, or a time
limit. Fixed-step classical Runge-Kutta (RK4), compiled with numba; the step grid is broken at
the pilot's reaction t_pd so that no step straddles the rudder and aileron command step (an RK
step across it makes an O(dt) error). The path-parallel and liftoff events are located inside the
last step by interpolation.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numba import njit

from ..atmosphere import cas_to_tas, tas_to_cas
from ..conditions import GroundConditions
from ..critical_engine import engine_for_single_case
from ..results import EngineFailureRun, RunSummary, TimeHistory
from .forces import airflow
from .model import A, N_STATE, S, derivatives
from .parameters import GroundModel, P, build_model

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["simulate_engine_failure", "run_model", "DT", "T_MAX"]

#: Default integration step [s]; halving it changes V_MCG by < 0.01 m/s (tests/unit/test_ground_numerics.py).
DT = 0.02
#: Longest run [s] after the cut.
T_MAX = 60.0

_ENDED_BY = ("parallel", "liftoff", "time_limit", "deviation_stop")


@njit(cache=True)
def _rk4_step(t, h, s, reacted, p, ey, elt, ts, tk, rq, rl, k1, k2, k3, k4, tmp, aux1, aux, out):
    # aux1 receives the outputs at (t, s), the start of the step.
    derivatives(t, s, reacted, p, ey, elt, ts, tk, rq, rl, k1, aux1)
    for j in range(N_STATE):
        tmp[j] = s[j] + 0.5 * h * k1[j]
    derivatives(t + 0.5 * h, tmp, reacted, p, ey, elt, ts, tk, rq, rl, k2, aux)
    for j in range(N_STATE):
        tmp[j] = s[j] + 0.5 * h * k2[j]
    derivatives(t + 0.5 * h, tmp, reacted, p, ey, elt, ts, tk, rq, rl, k3, aux)
    for j in range(N_STATE):
        tmp[j] = s[j] + h * k3[j]
    derivatives(t + h, tmp, reacted, p, ey, elt, ts, tk, rq, rl, k4, aux)
    for j in range(N_STATE):
        out[j] = s[j] + h * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]) / 6.0


@njit(cache=True)
def _gear_y(s, side, p):
    # Outermost main wheel (on the side of the failed engine) in runway axes.
    return s[S.Y] - p[P.XM] * math.sin(s[S.PSI]) + side * p[P.YM] * math.cos(s[S.PSI])


@njit(cache=True)
def _steady_elevator(s, p, ey, elt, ts, tk, rq, rl, ds, aux):
    """The elevator the pilot holds at state ``s`` before the cut (its command, settled) [rad]."""
    s[S.DE] = 0.0
    derivatives(0.0, s, False, p, ey, elt, ts, tk, rq, rl, ds, aux)
    return ds[S.DE] * p[P.TE]


@njit(cache=True)
def _record(hist_t, hist_s, hist_aux, n, t, s, aux):
    """Store time, state and outputs as row ``n`` of the history; return the next row."""
    hist_t[n] = t
    hist_s[n, :] = s
    hist_aux[n, :] = aux
    return n + 1


@njit(cache=True)
def _integrate(V0, psi0, t_pd, h, t_max, stop_dev, p, ey, elt, ts, tk, rq, rl, record, hist_t, hist_s, hist_aux):
    """Integrate one run. Returns (ended_by, d_max, t_dmax, x_dmax, d_gear, t_end, Va_end, n_rec)."""
    n_aux = A.THRUST + ey.shape[0]
    s = np.zeros(N_STATE)
    s[S.V] = V0
    s[S.PSI] = psi0
    s[S.DR] = p[P.DR0]
    new = np.zeros(N_STATE)
    k1, k2, k3, k4, tmp = np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE), np.zeros(N_STATE)
    aux, aux1 = np.zeros(n_aux), np.zeros(n_aux)
    s[S.DE] = _steady_elevator(s, p, ey, elt, ts, tk, rq, rl, k1, aux)
    fi = int(p[P.FAILED])
    side = 0.0 if fi < 0 else math.copysign(1.0, ey[fi])
    # Steps before the reaction, shortened to end exactly at t_pd (none when t_pd = 0).
    n1 = int(math.ceil(t_pd / h - 1e-9)) if t_pd > 0.0 else 0
    h1 = t_pd / n1 if n1 > 0 else h
    t = 0.0
    k = 0
    n_rec = 0
    d_max, t_dmax, x_dmax, d_gear = 0.0, 0.0, 0.0, abs(_gear_y(s, side, p)) if side != 0.0 else 0.0
    ended = 2
    while True:
        reacted = k >= n1
        step = h if reacted else h1
        if t + step > t_max:
            step = t_max - t
        if step <= 1e-12:
            ended = 2
            break
        _rk4_step(t, step, s, reacted, p, ey, elt, ts, tk, rq, rl, k1, k2, k3, k4, tmp, aux1, aux, new)
        if record:
            n_rec = _record(hist_t, hist_s, hist_aux, n_rec, t, s, aux1)
        t_new = t + step
        # Event 1: path parallel to the centerline again (side * chi from > 0 to <= 0).
        if side != 0.0 and side * s[S.CHI] > 0.0 and side * new[S.CHI] <= 0.0:
            theta = s[S.CHI] / (s[S.CHI] - new[S.CHI])
            # Cubic Hermite on y with dy/dt = V sin chi at both ends; linear on the rest.
            dy0 = s[S.V] * math.sin(s[S.CHI]) * step
            dy1 = new[S.V] * math.sin(new[S.CHI]) * step
            th2, th3 = theta * theta, theta * theta * theta
            y_ev = ((2 * th3 - 3 * th2 + 1) * s[S.Y] + (th3 - 2 * th2 + theta) * dy0
                    + (-2 * th3 + 3 * th2) * new[S.Y] + (th3 - th2) * dy1)
            for j in range(N_STATE):
                new[j] = s[j] + theta * (new[j] - s[j])
            new[S.Y] = y_ev
            t_new = t + theta * step
            ended = 0
        else:
            # Event 2: liftoff when the airspeed reaches V_R.
            Va0 = airflow(s[S.V], s[S.CHI], s[S.PSI], p)[0]
            Va1 = airflow(new[S.V], new[S.CHI], new[S.PSI], p)[0]
            if Va1 >= p[P.VR]:
                theta = (p[P.VR] - Va0) / (Va1 - Va0) if Va1 > Va0 else 1.0
                theta = min(max(theta, 0.0), 1.0)
                for j in range(N_STATE):
                    new[j] = s[j] + theta * (new[j] - s[j])
                t_new = t + theta * step
                ended = 1
        for j in range(N_STATE):
            s[j] = new[j]
        t = t_new
        k += 1
        dev = abs(s[S.Y])
        if dev > d_max:
            d_max, t_dmax, x_dmax = dev, t, s[S.X]
        if side != 0.0:
            d_gear = max(d_gear, abs(_gear_y(s, side, p)))
        if ended != 2:
            break
        if t >= t_max - 1e-12:
            ended = 2
            break
        if stop_dev > 0.0 and dev > stop_dev:
            ended = 3
            break
    derivatives(t, s, k >= n1, p, ey, elt, ts, tk, rq, rl, k1, aux)
    if record:
        n_rec = _record(hist_t, hist_s, hist_aux, n_rec, t, s, aux)
    return ended, d_max, t_dmax, x_dmax, d_gear, t, aux[A.VA], n_rec


def run_model(
    model: GroundModel,
    V_ef: float,
    *,
    dt: float = DT,
    t_max: float = T_MAX,
    deviation_limit: float = 9.0,
    deviation_at: str = "cg",
    stop_deviation: float = 0.0,
    keep_history: bool = False,
) -> EngineFailureRun:
    """Simulate one engine failure on a resolved :class:`GroundModel`.

    Parameters
    ----------
    V_ef : float
        Engine-failure speed, calibrated airspeed [m/s].
    dt : float
        Integration step [s].
    t_max : float
        Time limit after the cut [s].
    deviation_limit : float
        Limit that classifies the run as ``recovered`` or ``exceeded`` [m].
    deviation_at : {"cg", "main_gear"}
        Which deviation the limit applies to: the CG's, or the outermost main wheel's distance from
        the centerline (which includes the half track).
    stop_deviation : float
        Stop as soon as |y| exceeds this [m] (0: never); d_max is then a lower bound.
    keep_history : bool
        Record and return the time history.
    """
    atm = model.atmosphere
    tas = float(cas_to_tas(V_ef, atm))
    p = model.p
    # The airplane runs along the centerline into the wind: ground speed = TAS - headwind.
    V0 = tas + p[P.WX]
    if V0 < 1.0:
        raise ValueError(f"an engine failure at {V_ef:.2f} m/s CAS in this wind is a ground speed of {V0:.2f} m/s: "
                         "the takeoff-run model needs the airplane rolling (>= 1 m/s)")
    psi0 = 0.0
    if p[P.WY] != 0.0:
        p, psi0 = _crosswind_trim(model, V0)
    n_max = int(math.ceil(t_max / dt)) + int(math.ceil(model.t_pd / dt)) + 4 if keep_history else 0
    n_aux = A.THRUST + model.engine_y.shape[0]
    hist_t = np.zeros(n_max)
    hist_s = np.zeros((n_max, N_STATE))
    hist_aux = np.zeros((n_max, n_aux))
    ended, d_max, t_dmax, x_dmax, d_gear, t_end, Va_end, n = _integrate(
        V0, psi0, model.t_pd, dt, t_max, stop_deviation, p, model.engine_y, model.engine_lt, model.tire_slip,
        model.tire_K, model.rudder_q, model.rudder_limit, keep_history, hist_t, hist_s, hist_aux,
    )
    ended_by = _ENDED_BY[ended]
    if ended_by == "parallel":
        d = d_gear if deviation_at == "main_gear" else d_max
        outcome = "recovered" if d <= deviation_limit else "exceeded"
    elif ended_by == "deviation_stop":
        outcome = "exceeded"
    else:
        outcome = "not_parallel"
    summary = RunSummary(
        V_ef=float(V_ef), outcome=outcome, d_max=float(d_max), t_d_max=float(t_dmax), x_d_max=float(x_dmax),
        d_max_main_gear=float(d_gear), t_end=float(t_end), V_end=float(tas_to_cas(Va_end, atm)), ended_by=ended_by,
    )
    history = _history(model, hist_t[:n], hist_s[:n], hist_aux[:n]) if keep_history else None
    return EngineFailureRun(summary, history)


def _crosswind_trim(model: GroundModel, V0: float) -> tuple[np.ndarray, float]:
    """Rudder and heading that hold the all-engines run straight on the centerline in a crosswind.

    Before the cut the path is the centerline (25.149(e)); in a crosswind the pilot holds some
    rudder and the airplane a small heading offset, so that side force and yawing moment balance
    with chi = 0 and r = 0. Solved by Newton's method on the compiled derivatives; the pilot keeps
    that rudder until he reacts to the failure (eq. 21).

    Returns
    -------
    p, psi0
        The parameter vector with the trim rudder ``P.DR0`` [rad], and the heading [rad].
    """
    p = model.p.copy()
    p[P.FAILED] = -1.0
    ds, aux = np.zeros(N_STATE), np.zeros(A.THRUST + model.engine_y.shape[0])
    args = (model.engine_y, model.engine_lt, model.tire_slip, model.tire_K, model.rudder_q, model.rudder_limit)

    def residual(z):
        p[P.DR0] = z[0]
        s = np.zeros(N_STATE)
        s[S.V], s[S.PSI], s[S.DR] = V0, z[1], z[0]
        s[S.DE] = _steady_elevator(s, p, *args, ds, aux)
        derivatives(0.0, s, False, p, *args, ds, aux)
        return np.array([ds[S.CHI], ds[S.R]])

    z = np.zeros(2)
    for _ in range(20):
        f = residual(z)
        J = np.empty((2, 2))
        for j in range(2):
            dz = np.zeros(2)
            dz[j] = 1e-7
            J[:, j] = (residual(z + dz) - f) / 1e-7
        step = np.linalg.solve(J, -f)
        z += step
        if np.max(np.abs(step)) < 1e-12:
            break
    out = model.p.copy()
    out[P.DR0] = z[0]
    return out, float(z[1])


def _history(model: GroundModel, t, s, aux) -> TimeHistory:
    p = model.p
    fi = int(p[P.FAILED])
    side = 0.0 if fi < 0 else float(np.sign(model.engine_y[fi]))
    side = side or 1.0
    # one copy of each block (the integrator's buffers are longer than the run); fields are views of it
    t, s, aux = t.copy(), s.copy(), aux.copy()
    psi = s[:, S.PSI]
    return TimeHistory(
        t=t,
        x=s[:, S.X],
        y=s[:, S.Y],
        y_main_gear=s[:, S.Y] - p[P.XM] * np.sin(psi) + side * p[P.YM] * np.cos(psi),
        V=s[:, S.V],
        V_cas=np.asarray(tas_to_cas(aux[:, A.VA], model.atmosphere)),
        psi=psi,
        chi=s[:, S.CHI],
        beta_k=s[:, S.CHI] - psi,
        r=s[:, S.R],
        delta_r=s[:, S.DR],
        delta_a=s[:, S.DA],
        delta_e=s[:, S.DE],
        thrust=aux[:, A.THRUST:],
        N_main_left=aux[:, A.NL],
        N_main_right=aux[:, A.NR],
        N_nose=aux[:, A.NN],
        Fy_main_left=aux[:, A.FYL],
        Fy_main_right=aux[:, A.FYR],
        Fy_nose=aux[:, A.FYN],
        engine_names=model.engine_names,
    )


def simulate_engine_failure(
    aircraft: Aircraft,
    conditions: GroundConditions,
    V_ef: float,
    *,
    failed_engine: str | None = "default",
    keep_history: bool = True,
    dt: float = DT,
) -> EngineFailureRun:
    """Simulate the takeoff run after one engine fails at ``V_ef``.

    Parameters
    ----------
    aircraft : Aircraft
        Aircraft with ground-run data.
    conditions : GroundConditions
        The test point (weight, CG, t_pd, atmosphere, wind, options).
    V_ef : float
        Engine-failure speed, calibrated airspeed [m/s].
    failed_engine : str or None
        Engine that fails; ``"default"`` takes ``conditions.failed_engine`` (``critical`` there
        is :func:`flighttest.critical_engine.engine_for_single_case`, the right outboard engine);
        ``None`` keeps all engines running.
    keep_history : bool
        Return the time history with the summary.
    dt : float
        Integration step [s].

    Returns
    -------
    EngineFailureRun
        Summary (d_max [m], when and where, outcome) and the time history.
    """
    if failed_engine == "default":
        failed_engine = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)].name
    model = build_model(aircraft, conditions, failed_engine)
    return run_model(model, V_ef, dt=dt, deviation_limit=conditions.deviation_limit,
                     deviation_at=conditions.deviation_at, keep_history=keep_history)
