"""The pilot of the sudden engine failure in the air, and his surfaces' lags (compiled).

Until t_pd after the cut the controls stay at the all-engines trim (25.149(d): the failure is
sudden; AC 25-7 has the pilot react after a recognition delay). Then (``AirPilot`` of the aircraft
file, :class:`flighttest.aircraft_technique.AirPilot`):

- rudder: stop the yaw, then hold the heading where it stopped: command delta_r = trim + (omega_h^2
  (e + I / T_i) + 2 zeta_h omega_h r) / N_dr, e = psi - psi_ref the heading error and I its integral.
  psi_ref is the heading at the reaction until the yaw toward the failed engine has stopped (r no
  longer toward it), then the heading there; at that switch T_i (psi - psi_ref) moves into I, so the
  command stays continuous (the pilot keeps the rudder that stopped the yaw, and does not turn back);
  N_dr = -C_n_dr q S b / I_z the yaw acceleration per radian of rudder; within full rudder (the limit, or
  the schedule at q, and never more than the pedal-force limit of 25.149(d) gives at q when
  ``controls.pedal_force`` is known: the pilot does not push harder than 150 lbf). Large yaw rates saturate it: the pilot's full rudder that stops the yaw. The
  integral stops while the command is saturated and psi drives it further (no wind-up);
- aileron: hold the bank toward the live engine, delta_a = trim + (omega_b^2 (e + J / T_i) - 2 zeta_b
  omega_b p) / L_da, e = phi_t - phi the bank error, J its integral (held as the rudder's while
  saturated), L_da = C_l_da q S b / I_x, within the aileron limit;
- speed and the climb: held (:mod:`flighttest.air.dynamic.model`); the live engines' thrust is never
  reduced (25.149(d)).

The roll check of 25.149(h)(3) (``params.roll_check``): from the settled engine-out flight, full aileron
toward the live engine at once, the rudder held at its steady deflection.

Signs: rudder positive trailing edge left (nose left), aileron positive rolling right, psi nose right,
phi right wing down. The surfaces follow the commands through first-order lags, solved exactly over
each step with the command held (:mod:`flighttest.air.dynamic.integrate`).
"""

from __future__ import annotations

from numba import njit

from ...ground.pilot import full_rudder

__all__ = ["rudder_command", "aileron_command"]


@njit(cache=True, inline="always")
def rudder_command(reacted, psi, r, integral, q, params, tables):
    """(rudder command [rad], d integral / dt [rad], saturated) of the pilot at heading error ``psi`` [rad],
    yaw rate ``r`` [rad/s], dynamic pressure ``q`` [Pa]."""
    if not reacted or params.roll_check:  # the roll check holds the rudder of the steady flight
        return params.rudder_trim, 0.0, False
    w, z = params.heading_frequency, params.heading_damping
    N_dr = -params.C_n_dr * q * params.wing_area * params.span / params.yaw_inertia
    if N_dr <= 0.0:
        return params.rudder_trim, 0.0, True
    wanted = params.rudder_trim + (w * w * (psi + integral / params.heading_integral_time) + 2.0 * z * w * r) / N_dr
    # full rudder: the limit (or schedule), and no more than the pedal-force limit gives at this q
    limit = min(full_rudder(q, params, tables),
                params.pedal_limited_rudder / q)
    command = min(max(wanted, -limit), limit)
    d_integral = psi
    if command != wanted and psi * wanted > 0.0:
        d_integral = 0.0  # saturated, and psi would push further: hold the integral
    return command, d_integral, command != wanted


@njit(cache=True, inline="always")
def aileron_command(reacted, phi, p, integral, q, params):
    """(aileron command [rad], d integral / dt [rad], saturated) of the pilot at bank ``phi``, roll rate ``p``,
    dynamic pressure ``q`` [Pa]."""
    if not reacted:
        return params.aileron_trim, 0.0, False
    if params.roll_check:  # full aileron toward the live engine (away from the failed one)
        return -params.failed_side * params.aileron_limit, 0.0, False
    w, z = params.bank_frequency, params.bank_damping
    L_da = params.C_l_da * q * params.wing_area * params.span / params.roll_inertia
    if L_da <= 0.0:
        return params.aileron_trim, 0.0, True
    error = params.bank_target - phi
    wanted = params.aileron_trim + (w * w * (error + integral / params.heading_integral_time) - 2.0 * z * w * p) / L_da
    command = min(max(wanted, -params.aileron_limit), params.aileron_limit)
    d_integral = error
    if command != wanted and error * wanted > 0.0:
        d_integral = 0.0
    return command, d_integral, command != wanted
