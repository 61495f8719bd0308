"""The all-engines run before the cut: the elevator the pilot holds and the crosswind trim, compiled.

Used by :mod:`flighttest.ground.integrate` (the state at the cut) and :mod:`flighttest.ground.simulate`.
"""

from __future__ import annotations

from numba import njit

from .model import N_STATE, Output, State, derivatives
from .pilot import BEFORE_REACTION

__all__ = ["steady_elevator", "crosswind_trim"]


@njit(cache=True, error_model="numpy")
def steady_elevator(state, params, tables, d_state, outputs):
    """The elevator the pilot holds at ``state`` before the cut (its command, settled) [rad]."""
    state[State.DELTA_E] = 0.0
    derivatives(0.0, state, BEFORE_REACTION, params, tables, d_state, outputs)
    return outputs[Output.ELEVATOR_COMMAND]


@njit(cache=True, error_model="numpy")
def _trim_residual(params, tables, V_k0, delta_r, psi, state, d_state, outputs):
    """Track and yaw accelerations (d chi/dt, dr/dt) on the centerline at ``V_k0`` with the rudder
    ``delta_r`` and heading ``psi`` held, all engines running, the elevator at its steady command."""
    for j in range(N_STATE):
        state[j] = 0.0
    state[State.V_K], state[State.PSI], state[State.DELTA_R] = V_k0, psi, delta_r
    state[State.DELTA_E] = steady_elevator(state, params, tables, d_state, outputs)
    derivatives(0.0, state, BEFORE_REACTION, params, tables, d_state, outputs)
    return d_state[State.CHI], d_state[State.R]


@njit(cache=True, error_model="numpy")
def crosswind_trim(params, tables, V_k0, state, d_state, outputs):
    """Rudder [rad] and heading [rad] that hold the all-engines run straight on the centerline (chi = 0,
    r = 0) at path speed ``V_k0`` [m/s]: Newton's method on :func:`_trim_residual`, forward-difference
    Jacobian, the 2 x 2 step by Cramer's rule. ``params`` with all engines running; work arrays given."""
    z0, z1 = 0.0, 0.0
    h = 1e-7
    for _ in range(20):
        f0, f1 = _trim_residual(params, tables, V_k0, z0, z1, state, d_state, outputs)
        a0, a1 = _trim_residual(params, tables, V_k0, z0 + h, z1, state, d_state, outputs)
        b0, b1 = _trim_residual(params, tables, V_k0, z0, z1 + h, state, d_state, outputs)
        j00, j10, j01, j11 = (a0 - f0) / h, (a1 - f1) / h, (b0 - f0) / h, (b1 - f1) / h
        det = j00 * j11 - j01 * j10
        s0 = (-f0 * j11 + f1 * j01) / det
        s1 = (-j00 * f1 + j10 * f0) / det
        z0 += s0
        z1 += s1
        if max(abs(s0), abs(s1)) < 1e-12:
            break
    return z0, z1
