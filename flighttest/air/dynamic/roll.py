"""The roll check of V_MCL (CS/FAR 25.149(h)(3)): roll 20 deg away from the inoperative engine within 5 s.

25.149(h)(3): at V_MCL "it must be possible ... to roll the airplane from an initial condition of steady
flight through an angle of 20 degrees in the direction necessary to initiate a turn away from the
inoperative engine(s), in not more than 5 seconds". The run (:mod:`flighttest.air.dynamic.model`, the
approach or landing configuration of the point, go-around thrust on the live engines) starts in the
settled engine-out straight flight at the speed and the pilot's bank (the static balance:
:func:`~flighttest.air.dynamic.parameters.steady_controls`, the failed engine at its end state); at
t = 0 the pilot applies full aileron toward the live engine and holds the rudder of the steady flight.
The time to roll 20 deg from the initial bank is measured (linear interpolation between steps).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.conditions import AirConditions
from ...core.results import AirTimeHistory
from .integrate import integrate
from .model import N_STATE, n_outputs
from .parameters import AirModel, steady_controls
from .simulate import history_of, settled_thrust

__all__ = ["RollCheck", "roll_check", "ROLL_ANGLE", "ROLL_TIME", "SETTLED_TIME"]

ROLL_ANGLE = math.radians(20.0)  #: 25.149(h)(3) [rad]
ROLL_TIME = 5.0  #: 25.149(h)(3) [s]
SETTLED_TIME = 1000.0  #: time since the cut of the steady engine-out flight (spool-down over) [s]


@dataclass(frozen=True)
class RollCheck:
    """The roll of 25.149(h)(3) at one speed."""

    V_cas: float  #: [m/s]
    time_to_20: float | None  #: time to roll 20 deg away from the inoperative engine [s]; None: not within the run
    meets: bool  #: within 5 s
    steady_within_limits: bool  #: the initial steady flight exists within the control limits
    history: AirTimeHistory | None


def roll_check(model: AirModel, V_cas: float, conditions: AirConditions, *, keep_history: bool = True,
               t_run: float = 2.0 * ROLL_TIME) -> RollCheck:
    """The roll check at calibrated airspeed ``V_cas`` [m/s] on a resolved model (its bank: the pilot's)."""
    dt = conditions.integration_step
    params, _ = model.at_speed(V_cas)
    params = params._replace(failure_time=SETTLED_TIME, roll_check=True, t_pd=0.0, heading_limit=math.inf,
                             bank_safe_limit=0.5 * math.pi)
    thrust = settled_thrust(model, params, params.failure_time)  # the settled engine-out thrust
    beta0, da0, dr0 = steady_controls(model, params, thrust)
    q = 0.5 * params.air_density * params.V ** 2
    within = (abs(dr0) <= min(float(model.rudder_limit_at(q)), params.pedal_limited_rudder / q)
              and abs(da0) <= params.aileron_limit)
    params = params._replace(rudder_trim=dr0, aileron_trim=da0)
    n_max = int(math.ceil(t_run / dt)) + 4
    hist_t, hist_state = np.zeros(n_max), np.zeros((n_max, N_STATE))
    hist_out = np.zeros((n_max, n_outputs(len(model.engine_names))))
    result = integrate(beta0, params.bank_target, 0.0, dt, t_run, params, model.packed, True, hist_t, hist_state,
                       hist_out)
    n, fault = result[8], result[9]
    if fault:
        raise FloatingPointError(f"the roll-check integration faulted at {V_cas:.2f} m/s CAS")
    history = history_of(model, V_cas, params, hist_t[:n], hist_state[:n], hist_out[:n])
    rolled = model.params.failed_side * (params.bank_target - history.phi)  # away from the failed engine, >= 0
    k = np.flatnonzero(rolled >= ROLL_ANGLE)
    t20 = None
    if k.size and within:
        i = int(k[0])
        t20 = float(history.t[i]) if i == 0 else float(np.interp(ROLL_ANGLE, rolled[i - 1:i + 1], history.t[i - 1:i + 1]))
    return RollCheck(float(V_cas), t20, t20 is not None and t20 <= ROLL_TIME, bool(within),
                     history if keep_history else None)
