"""One sudden engine failure in the air at a given speed (25.149(b)-(d)), with the pilot in the loop.

The airplane flies trimmed, straight and wings level with all engines at the point's CAS; at t = 0 the
critical engine fails (fuel cut or idle: the ground model's spool-down laws); the controls stay at the
trim until t_pd; then the pilot of :mod:`flighttest.air.dynamic.pilot` stops the yaw, holds the
heading and a bank toward the live engine (the static balance's, at most ``bank_limit``) for
:data:`T_HOLD` seconds. Equations in :mod:`flighttest.air.dynamic.model`.

The run is recovered (25.149(b)-(d)) when the heading change stays within ``heading_limit`` (20 deg),
the bank within ``bank_safe_limit`` (45 deg, no dangerous attitude), the sideslip within the data, the
rudder pedal force within ``pedal_force_limit`` (150 lbf; when ``controls.pedal_force`` is given), and
straight flight is held at the end (:mod:`flighttest.air.dynamic.integrate`) without reducing the
live engines' thrust (never reduced). Each other ending is an outcome with its reason, not an error.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ...core.atmosphere import cas_to_tas
from ...core.conditions import AirConditions
from ...core.results import AirEngineFailureRun, AirRunSummary, AirTimeHistory
from .integrate import ENDED_BY, FAULTS, STEADY_WINDOW, integrate
from .model import N_STATE, Output, State, n_outputs
from .parameters import AirModel, build_air_model, steady_controls

if TYPE_CHECKING:
    from ...aircraft.model import Aircraft

__all__ = ["simulate_engine_failure_air", "run_air_model", "history_of", "settled_thrust", "T_HOLD"]

#: How long the pilot flies after his reaction [s]: long enough for the pilot's integrals (5 s) to settle
#: near V_MCA, where the rudder nearly saturates and the settling is slowest.
T_HOLD = 60.0


def run_air_model(model: AirModel, V_cas: float, conditions: AirConditions, *, keep_history: bool = False,
                  dt: float | None = None, t_hold: float = T_HOLD) -> AirEngineFailureRun:
    """One engine failure at calibrated airspeed ``V_cas`` [m/s] on a resolved :class:`AirModel`.

    Raises
    ------
    FloatingPointError
        When a state becomes non-finite (a numerical fault, not a departure: departures end the run
        as outcomes first).
    """
    dt = conditions.integration_step if dt is None else dt
    if not dt > 0.0:
        raise ValueError(f"the integration step must be positive, not {dt!r} s")
    if not V_cas > 0.0:
        raise ValueError(f"the speed must be positive, not {V_cas!r} m/s")
    model.thrust.check_speed(float(cas_to_tas(V_cas, model.atmosphere)), "the simulated V_MCA's speed")
    params, beta0 = model.at_speed(V_cas)
    t_pd = model.params.t_pd
    t_end = t_pd + t_hold
    n_max = int(math.ceil(t_end / dt)) + int(math.ceil(t_pd / dt)) + 4 if keep_history else 0
    hist_t, hist_state = np.zeros(n_max), np.zeros((n_max, N_STATE))
    hist_out = np.zeros((n_max, n_outputs(len(model.engine_names))))
    (ended, psi_max, t_psi, phi_max, beta_max, rudder_q, t_stop, t_unsteady, n, fault,
     t_fault) = integrate(beta0, 0.0, t_pd, dt, t_end, params, model.packed, keep_history, hist_t, hist_state, hist_out)
    if fault:
        raise FloatingPointError(f"the air integration faulted at t = {t_fault:.3f} s after an engine failure at "
                                 f"{V_cas:.2f} m/s CAS (step {dt:g} s): {FAULTS[fault]}")
    pf = model.pedal_force
    pedal = None if pf is None else float(pf.gradient * rudder_q / pf.dynamic_pressure)
    ended_by = ENDED_BY[ended]
    # straight flight: the run has settled, and the steady balance it settles into is within the controls
    # (a slow mode may still creep toward a saturated rudder at the end of the run)
    _, da_ss, dr_ss = steady_controls(model, params, settled_thrust(model, params, t_stop))
    q = 0.5 * params.air_density * params.V ** 2
    rudder_max = min(float(model.rudder_limit_at(q)), params.pedal_limited_rudder / q)
    holdable = abs(dr_ss) <= rudder_max and abs(da_ss) <= params.aileron_limit
    straight = ended_by == "time" and t_stop - t_unsteady >= STEADY_WINDOW - 1e-9 and holdable
    deg = math.degrees
    if ended_by == "sideslip":
        outcome, reason = "sideslip", f"the sideslip passed {deg(params.sideslip_limit):.1f} deg at {t_stop:.2f} s"
    elif ended_by == "attitude":
        outcome, reason = "attitude", (f"a dangerous attitude at {t_stop:.2f} s: bank {deg(phi_max):.1f} deg (limit "
                                       f"{deg(params.bank_safe_limit):.0f} deg) or a rate beyond 57 deg/s")
    elif ended_by == "heading":
        outcome, reason = "heading", (f"the heading changed more than {deg(params.heading_limit):.0f} deg "
                                      f"({t_stop:.2f} s after the cut)")
    elif pedal is not None and pedal > conditions.pedal_force_limit:
        outcome, reason = "pedal_force", f"the pedal force reached {pedal:.0f} N (limit {conditions.pedal_force_limit:.0f} N)"
    elif not holdable:
        outcome, reason = "not_straight", (f"straight flight at {deg(abs(params.bank_target)):.2f} deg of bank needs "
                                           f"{deg(abs(dr_ss)):.2f} deg of rudder (full {deg(rudder_max):.2f}) and "
                                           f"{deg(abs(da_ss)):.2f} deg of aileron (full {deg(params.aileron_limit):.2f})")
    elif not straight:
        outcome, reason = "not_straight", (f"straight flight at {deg(abs(params.bank_target)):.2f} deg of bank not held "
                                           f"at the end: control saturated or still moving {t_stop - t_unsteady:.1f} s "
                                           "before the end")
    else:
        outcome, reason = "recovered", ""
    summary = AirRunSummary(
        V_cas=float(V_cas), outcome=outcome, reason=reason, heading_change=float(psi_max), t_heading_change=float(t_psi),
        peak_bank=float(phi_max), peak_sideslip=float(beta_max), peak_pedal_force=pedal, t_end=float(t_stop),
        ended_by=ended_by, straight=bool(straight), bank_target=params.bank_target, pitch_attitude=params.theta,
        alpha=params.alpha)
    history = history_of(model, V_cas, params, hist_t[:n], hist_state[:n], hist_out[:n]) if keep_history else None
    return AirEngineFailureRun(summary, history)


def settled_thrust(model: AirModel, params, t: float) -> np.ndarray:
    """Thrust of each engine [N] at ``t`` [s] after the cut (the failed one's spool-down), in Python."""
    from ...ground.forces import engine_thrust  # the compiled law itself, called from Python

    q = 0.5 * params.air_density * params.V ** 2
    return np.array([engine_thrust(i, t, params.V, q, params, model.packed) for i in range(len(model.engine_names))])


def history_of(model: AirModel, V_cas: float, params, t, state, out) -> AirTimeHistory:
    """The recorded rows as an :class:`~flighttest.results.AirTimeHistory`."""
    t, state, out = t.copy(), state.copy(), out.copy()
    pf = model.pedal_force
    q = out[:, Output.Q]
    pedal = (np.full(t.shape, np.nan) if pf is None
             else pf.gradient * np.abs(state[:, State.DELTA_R]) * q / pf.dynamic_pressure)
    return AirTimeHistory(
        t=t, V_cas=np.full(t.shape, float(V_cas)), beta=state[:, State.BETA], p=state[:, State.P], r=state[:, State.R],
        phi=state[:, State.PHI], psi=state[:, State.PSI], theta=np.full(t.shape, params.theta),
        delta_r=state[:, State.DELTA_R], delta_a=state[:, State.DELTA_A], delta_e=np.full(t.shape, np.nan),
        rudder_command=out[:, Output.RUDDER_COMMAND], aileron_command=out[:, Output.AILERON_COMMAND],
        pedal_force=pedal, thrust=out[:, Output.THRUST:], engine_names=model.engine_names)


def simulate_engine_failure_air(aircraft: Aircraft, conditions: AirConditions, V_cas: float, *,
                                bank_target: float | None = None, keep_history: bool = True,
                                dt: float | None = None) -> AirEngineFailureRun:
    """Simulate a sudden engine failure in the air at ``V_cas`` [m/s CAS], the pilot in the loop.

    Parameters
    ----------
    aircraft : Aircraft
        With the simulated V_MCA's data (``aircraft.missing_for("vmca_dynamic")`` empty).
    conditions : AirConditions
        The point (mass, air, failed engine, t_pd, engine failure, limits, integration step).
    V_cas : float
        Speed of the failure, held, calibrated airspeed [m/s].
    bank_target : float, optional
        Bank the pilot holds toward the live engine, magnitude [rad]; default: the static balance's
        (:func:`flighttest.air.vmca`; the point's ``bank``, or the bank of 0 .. ``bank_limit`` that gives the
        lowest V_MCA), ``bank_limit`` when the balance has none.
    keep_history : bool
        Return the time history.
    dt : float, optional
        Integration step [s]; default ``conditions.integration_step``.
    """
    if bank_target is None:
        from ..vmca import vmca
        static = vmca(aircraft, conditions)
        bank_target = static.bank if static.bank is not None else conditions.bank_limit
    model = build_air_model(aircraft, conditions, bank_target)
    return run_air_model(model, V_cas, conditions, keep_history=keep_history, dt=dt)
