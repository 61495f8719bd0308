"""The pilot of a V_MCG test (HUANG 2011 eqs 21-24) and the control-surface lags (Fig. 3), compiled.

Each law is chosen by its index in :class:`~flighttest.ground.parameters.GroundParameters`
(the words are :mod:`flighttest.core.technique`'s); no coefficient value selects a law. The pilot
flies in three phases (``phase``): 0 before his reaction at t_pd, 1 from t_pd to HUANG's t1, 2 from
t1 on ("the instant at which the pilot starts to control the aircraft in order to ensure the
aircraft run along the centerline when the path of the aircraft is returning to the centerline").
:mod:`flighttest.ground.integrate` finds t1: with ``track_centerline`` the first instant after the
rudder and aileron have settled at which neither the path, as the pilot sees it coming (half a
:func:`tire_time` ahead), nor the nose swings toward the failed engine; with ``hold_full_rudder``
the same once the failed engine has settled too, on the path itself.

- Rudder (eq. 21). Phase 0: held at its pre-failure value (zero, or the crosswind trim). Phase 1:
  full rudder away from the failed engine. Full rudder is the smallest of the rudder limit, the
  rudder schedule when given, and, with ``controls.pedal_force``, the deflection whose pedal force
  is the limit (25.149(e): 667 N) at the current dynamic pressure q:
  F_lim / (gradient q / q_ref). ``step`` (eq. 21 as printed): the command jumps to full rudder at
  t_pd. ``ramp``: it moves from its pre-failure value toward full rudder at ``rudder_rate`` from
  t_pd (Koolstra et al. 2019 use 1 rad/s). Phase 2 (``recovery_law``): ``hold_full_rudder`` keeps
  the phase-1 command (issue 12's law); ``track_centerline`` flies the airplane back to and along
  the centerline (:func:`centerline_rudder`), within full rudder. All pass the actuator lag.
- Aileron (eq. 22): ``wings_level``: zero until t_pd, then the deflection that keeps the wings
  level, i.e. that cancels the aerodynamic and thrust rolling moment, within its limit; also after
  t1 (25.149(e): lateral control only to keep the wings level). The model has no roll degree of
  freedom; the wheels carry what the aileron does not. ``neutral``: zero.
- Elevator (eq. 23). ``forward_stick``, the paper's "stick forward appropriately to maintain the
  nose wheel touch the ground slightly": delta_e1 while N_n > N_n,min and delta_e2 once
  N_n <= N_n,min, with delta_e1 = 0 (neutral) and delta_e2 the forward (trailing edge down)
  deflection that keeps N_n at N_n,min = ``takeoff.nose_wheel_load`` x the load on the wheels.
  Written as one continuous law, delta_e = max(0, :func:`nose_load_elevator`) within the limit:
  the switch is taken on the nose-wheel load the neutral elevator would give, because a switch on
  the instantaneous load chatters between the two branches at the integration step.
  ``unload_nose_wheel``: the deflection that brings the nose-wheel load to N_n,min, whichever way
  (aft stick on a nose-heavy airplane: on the HUANG example it holds the nose-up stop). ``fixed``:
  the elevator stays at its pre-failure value, the ``unload_nose_wheel`` deflection at the cut.
- Surfaces follow their commands through first-order lags, 1 / (T s + 1) (Fig. 3).

Signs: rudder positive trailing edge left, aileron positive rolling right, elevator positive
trailing edge down; ``params`` is the point's :class:`~flighttest.ground.parameters.GroundParameters`.
The commands are inlined into the equations of motion (see :mod:`flighttest.ground.forces`).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..core.technique import AILERON_LAWS, ELEVATOR_LAWS, RECOVERY_LAWS, RUDDER_INPUTS
from .packed import interpolate

__all__ = ["rudder_command", "rudder_target", "centerline_rudder", "tire_time", "aileron_command", "elevator_command",
           "nose_load_elevator", "full_rudder", "RAMP", "FIXED", "FORWARD_STICK", "UNLOAD_NOSE_WHEEL",
           "NEUTRAL_AILERON", "TRACK_CENTERLINE", "BEFORE_REACTION", "FULL_RUDDER", "RECOVERY"]

#: Law indices (compile-time constants of the laws below).
RAMP = RUDDER_INPUTS.index("ramp")
UNLOAD_NOSE_WHEEL = ELEVATOR_LAWS.index("unload_nose_wheel")
FIXED = ELEVATOR_LAWS.index("fixed")
FORWARD_STICK = ELEVATOR_LAWS.index("forward_stick")
NEUTRAL_AILERON = AILERON_LAWS.index("neutral")
TRACK_CENTERLINE = RECOVERY_LAWS.index("track_centerline")
#: The pilot's phases: before the reaction (t < t_pd), full rudder (t_pd <= t < t1), recovery (t >= t1).
#: NumPy integers, which numba types as int64 and not as literals: a literal phase at a call would compile
#: :func:`flighttest.ground.model.derivatives` once more for that value (issue 24).
BEFORE_REACTION, FULL_RUDDER, RECOVERY = np.int64(0), np.int64(1), np.int64(2)


@njit(cache=True, inline="always")
def tire_time(V_k, wheel_load, params, tables):
    """T_t = m V_k / (K(0) N) [s]: the time in which the tires turn the path to the heading.

    Linearised track equation of :mod:`flighttest.ground.model`: m V_k dchi/dt = -K(0) N beta_k + ...,
    beta_k = chi - psi, with ``wheel_load`` N [N] and K(0) the first K of the (runway-scaled) tire
    table [1/rad]; 0 without load on the wheels.
    """
    return params.mass * V_k / (tables.data[tables.tire + tables.n_tire] * wheel_load) if wheel_load > 0.0 else 0.0


@njit(cache=True, inline="always")
def full_rudder(q, params, tables):
    """Usable rudder, magnitude [rad], at dynamic pressure ``q`` [Pa]: the limit, the schedule, the pedal force.

    The schedule is ``tables.rudder_schedule`` (dynamic pressures [Pa], then limits [rad]; none:
    the limit), interpolated linearly and held beyond its ends. With a pedal-force relation the
    deflection is also at most the one whose force F = gradient |delta_r| q / q_ref is the limit
    F_lim: ``params.pedal_limited_rudder`` / q, that field being F_lim q_ref / gradient [rad Pa]
    (infinite without the relation).
    """
    limit = params.rudder_limit
    if tables.n_rudder_schedule > 0:
        limit = min(limit, interpolate(q, tables.data, tables.rudder_schedule, tables.n_rudder_schedule))
    if q > 0.0:  # (the air model's parameters carry the same field)
        limit = min(limit, params.pedal_limited_rudder / q)
    return limit


@njit(cache=True, inline="always")
def rudder_target(phase, q, params, tables):
    """Where the open-loop rudder command goes [rad] (eq. 21): the pre-failure rudder, or full rudder once reacted."""
    if phase == BEFORE_REACTION:
        return params.rudder_trim
    return params.rudder_sign * full_rudder(q, params, tables)


@njit(cache=True, inline="always")
def centerline_rudder(y_e, V_k, chi_p, r, qSb, N_other, full, params):
    """Rudder [rad] of the ``track_centerline`` pilot from t1 on, within +/- ``full`` [rad].

    A cascade of three loops, each a first-order time constant of :class:`GroundParameters`:

    - aim point: the pilot aims at the centerline ``aim_time`` T_a ahead, chi_c = -atan(y_e / (V_k T_a))
      (a deviation ``y_e`` [m] right of the centerline decays as exp(-t / T_a) once the path follows);
    - track: the yaw rate that turns the path to it, r_c = (chi_c - chi_p) / T_chi, on the track the
      path is turning to, chi_p = chi + T_t dchi/dt (:func:`flighttest.ground.model.derivatives`): the
      path follows the nose through the tires' sideslip in about T_t = m V_k / (K(0) N), N the load on
      the wheels, and the pilot sees where it is going;
    - yaw rate: the yaw acceleration that brings r to r_c, rdot_c = (r_c - r) / T_r, and the rudder that
      gives it, delta_r = (I_z rdot_c - N_other) / (q S b C_n_dr).

    ``chi_p`` that track [rad] and ``r`` the yaw rate [rad/s], ``qSb`` = q S b [N m],
    ``N_other`` the yawing moment of everything but the rudder [N m] (aerodynamics, thrust, wheels at
    the present state). The last step assumes a pilot who knows the rudder's power, as the
    ``wings_level`` aileron knows the aileron's; the pilot's limits are the rudder's.
    """
    power = qSb * params.C_n_dr
    if power == 0.0:
        return params.rudder_sign * full
    chi_c = -math.atan(y_e / (V_k * params.aim_time))
    r_c = (chi_c - chi_p) / params.track_time_constant
    rdot_c = (r_c - r) / params.yaw_rate_time_constant
    delta_r = (params.yaw_inertia * rdot_c - N_other) / power
    return min(max(delta_r, -full), full)


@njit(cache=True, inline="always")
def rudder_command(phase, t, q, y_e, V_k, chi_p, r, qSb, N_other, params, tables):
    """Rudder the pilot commands [rad] at ``t`` [s] after the cut in ``phase``, ``q`` [Pa].

    Phases 0-1, and phase 2 with ``hold_full_rudder``: ``step``: :func:`rudder_target`; ``ramp``:
    from the pre-failure rudder toward it at ``params.rudder_rate``, trim + rate (t - t_pd), until it
    gets there. Phase 2 with ``track_centerline``: :func:`centerline_rudder` (its arguments).
    """
    if phase == RECOVERY and params.recovery_law == TRACK_CENTERLINE:
        return centerline_rudder(y_e, V_k, chi_p, r, qSb, N_other,
                                 full_rudder(q, params, tables), params)
    target = rudder_target(phase, q, params, tables)
    if phase == BEFORE_REACTION or params.rudder_input != RAMP:
        return target
    travel = params.rudder_rate * (t - params.t_pd)
    trim = params.rudder_trim
    return min(trim + travel, target) if target >= trim else max(trim - travel, target)


@njit(cache=True, inline="always")
def aileron_command(reacted, qSb, L_other, params):
    """Aileron the pilot commands [rad] (eq. 22): cancel the rolling moment ``L_other`` [N m] (``wings_level``).

    ``qSb`` is q S b [N m]; the command is clipped to the aileron limit; ``neutral``: 0. A
    ``wings_level`` law needs C_l_da != 0 (:func:`flighttest.core.technique.technique_problems`).
    """
    if not reacted or params.aileron_law == NEUTRAL_AILERON or qSb <= 0.0:
        return 0.0
    da = -L_other / (qSb * params.C_l_da)
    return min(max(da, -params.aileron_limit), params.aileron_limit)


@njit(cache=True, inline="always")
def nose_load_elevator(wheel_load, M_applied_0, M_de, params):
    """The elevator [rad] that holds the nose-wheel load at ``nose_wheel_load`` x ``wheel_load`` (not clipped).

    ``wheel_load`` is the load on the wheels [N], ``M_applied_0`` the pitching moment with the
    elevator neutral [N m], ``M_de`` the pitching moment per radian of elevator [N m/rad]. From the
    pitch balance of :func:`flighttest.ground.forces.gear_loads`:
    M_app_0 + M_de delta_e = (x_m + h mu) N_total - (x_m + x_n) N_n. Zero where the elevator has
    no effect (M_de = 0, e.g. at zero airspeed; the laws that need it are refused with C_m_de = 0).
    """
    if M_de == 0.0:
        return 0.0
    N_n_target = params.nose_wheel_load * wheel_load
    needed = ((params.main_gear_arm + params.cg_height * params.rolling_friction) * wheel_load
              - (params.main_gear_arm + params.nose_gear_arm) * N_n_target)
    return (needed - M_applied_0) / M_de


@njit(cache=True, inline="always")
def elevator_command(wheel_load, M_applied_0, M_de, params):
    """Elevator the pilot commands [rad] (eq. 23) by ``params.elevator_law``, within the elevator limit.

    ``unload_nose_wheel``: :func:`nose_load_elevator`; ``fixed``: ``params.elevator_fixed``;
    ``forward_stick``: max(0, :func:`nose_load_elevator`) (module docstring).
    """
    if params.elevator_law == FIXED:
        return params.elevator_fixed
    de = nose_load_elevator(wheel_load, M_applied_0, M_de, params)
    if params.elevator_law == FORWARD_STICK:
        de = max(de, 0.0)
    return min(max(de, -params.elevator_limit), params.elevator_limit)
