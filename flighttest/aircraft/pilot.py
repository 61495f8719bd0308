"""Parts of the aircraft file for the V_MCG test technique (issue 12): the pilot's laws, the failed
engine's spool-down table and the rudder pedal force. Documented as the rest of the format
(:mod:`flighttest.aircraft`, units and signs there); ``docs/method.md`` says how each is used.
"""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from ..core.technique import (AILERON_LAWS, AIR_PILOT_DEFAULTS, DEFAULT_LAWS, ELEVATOR_LAWS, RECOVERY_GAINS,
                              RECOVERY_LAWS, RUDDER_INPUTS, elevator_law_word)
from ..fileformat.quantities import quantity

__all__ = ["SpoolDown", "PedalForce", "Pilot", "AirPilot"]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)  # as flighttest.aircraft's


class SpoolDown(_Model):
    """The failed engine's thrust transient against time since the cut (generalises HUANG 2011 eq. 25).

    ``thrust_fraction`` is the fraction of the transient still remaining,
    (T(t) - T_end) / (T_i0 - T_end), with T_i0 the engine's available thrust and T_end its end state
    (windmilling drag for a fuel cut, idle thrust for a throttle chop), both at the current airspeed and
    density: 1 at the cut, falling to 0, interpolated linearly and held at 0 after the table.
    ``thrust_fraction = exp(-t / T_p)`` is the time-constant law.
    """

    time: list[quantity("time", ge=0)]  #: time since the cut, ascending from 0 [s]
    thrust_fraction: list[Annotated[float, Field(ge=0, le=1)]]  #: remaining fraction at each time [-]

    @model_validator(mode="after")
    def _check(self):
        if len(self.time) != len(self.thrust_fraction) or len(self.time) < 2:
            raise ValueError("time and thrust_fraction need the same length, at least two")
        if self.time[0] != 0.0 or np.any(np.diff(self.time) <= 0):
            raise ValueError("time must start at 0 s and be strictly increasing")
        if self.thrust_fraction[0] != 1.0 or self.thrust_fraction[-1] != 0.0:
            raise ValueError("thrust_fraction must start at 1 (the cut) and end at 0 (settled)")
        if np.any(np.diff(self.thrust_fraction) > 0):
            raise ValueError("thrust_fraction must not increase (the transient only decays)")
        return self


class PedalForce(_Model):
    """Rudder pedal force, hinge-moment like: F_p = gradient |delta_r| q / dynamic_pressure.

    The force of an unboosted rudder follows its hinge moment, ~ q delta_r; a boosted rudder's feel
    system is often scheduled the same way. 25.149(e) limits it to 667 N (150 lbf).
    """

    gradient: quantity("force_per_angle", gt=0)  #: pedal force per rudder at ``dynamic_pressure`` [N/rad]
    dynamic_pressure: quantity("pressure", gt=0)  #: dynamic pressure at which ``gradient`` holds [Pa]

    def force(self, q, delta_r):
        """Pedal force [N] at dynamic pressure ``q`` [Pa] and rudder ``delta_r`` [rad] (floats or arrays)."""
        return self.gradient * np.abs(delta_r) * np.asarray(q) / self.dynamic_pressure


class AirPilot(_Model):
    """The pilot of the sudden engine failure in the air (simulated V_MCA, :mod:`flighttest.air.dynamic.pilot`).

    After the reaction delay the pilot stops the yaw and then holds the heading where it stopped with
    the rudder, and holds the bank toward the live engine with the aileron, each as a second-order loop that he
    adapts to the airplane's control power (McRuer's crossover model: the human operator adjusts his
    gain so that the loop crosses over at his preferred frequency, McRuer & Krendel, AGARDograph 188,
    1974): rudder = (omega_h^2 (e + integral(e) / T_i) + 2 zeta_h omega_h r) / N_dr, e the heading error,
    and aileron = (omega_b^2 (b + integral(b) / T_i) - 2 zeta_b omega_b p) / L_da, b the bank error,
    each within its limit (:mod:`flighttest.air.dynamic.pilot`), with
    N_dr and L_da the yaw and roll acceleration of a radian of rudder and aileron at the airspeed.
    Defaults: the bank loop at 2 rad/s and the heading loop at 1 rad/s (pilots close attitude loops
    at 2-4 rad/s and an outer heading loop at about half the inner loop's frequency, McRuer &
    Krendel 1974), both damped 0.7; the integral (the pilot trimming out the heading error) at 5 s.
    """

    heading_frequency: quantity("angular_rate", gt=0) = AIR_PILOT_DEFAULTS["heading_frequency"]  #: omega_h [rad/s]
    heading_damping: Annotated[float, Field(gt=0, le=2)] = AIR_PILOT_DEFAULTS["heading_damping"]  #: zeta_h [-]
    heading_integral_time: quantity("time", gt=0) = AIR_PILOT_DEFAULTS["heading_integral_time"]  #: T_i of both loops [s]
    bank_frequency: quantity("angular_rate", gt=0) = AIR_PILOT_DEFAULTS["bank_frequency"]  #: omega_b [rad/s]
    bank_damping: Annotated[float, Field(gt=0, le=2)] = AIR_PILOT_DEFAULTS["bank_damping"]  #: zeta_b [-]


class Pilot(_Model):
    """The pilot technique of the V_MCG test (HUANG 2011 eqs 21-23); a campaign point may override each law.

    Absent: full rudder as a step at t_pd, the aileron keeping the wings level, the elevator by
    ``forward_stick`` (``fixed`` when ``C_m_de`` is 0), and from HUANG's t1 on the closed-loop
    ``track_centerline`` recovery with the gains below (:mod:`flighttest.core.technique`,
    :mod:`flighttest.ground.pilot`, ``docs/method.md``, "The pilot after the return to parallel").

    The recovery gains are time constants of the cascade aim point -> track -> yaw rate -> rudder
    (:func:`flighttest.ground.pilot.centerline_rudder`). Defaults: the yaw-rate loop 0.5 s, a
    crossover near 2 rad/s, within the 1-3 rad/s of a pilot's inner loop in the crossover model
    (McRuer and Jex 1967); the track loop 0.8 s, with a lead of 1.0 s, about the time m V / (K N) in
    which the tires turn the path to the heading at 40-60 m/s on the example airplanes; the aim point
    4 s ahead (160-280 m at those speeds). Chosen on a grid (aim 3-6 s, track 0.7-1.2 s, yaw rate
    0.4-0.6 s) over the example airplanes and both JSBSim transports, t_pd 0-2 s, dry and wet
    (friction factor 0.3) runways, calm and 25 kt crosswinds from either side, rudder lags 1 ms, 10 ms
    and the file's, each run continued to V_R from V_MCG + 1, 5, 10 and 20 kt: the only set of the grid
    with no run beyond 9 m on either side (worst 8.85 m toward the failed engine, 7.2 m toward the live
    one, at most 6.7 m added after completed recovery). The faster 0.7 s / 0.4 s loops of issue 20's
    first pass oscillate on a wet runway, where the tires turn the path three times slower (the twin
    jet drifts back 9.4 m toward the failed engine after recovery); slower loops (1.0 s / 0.6 s) let a
    fast rudder overshoot the centerline by up to 12 m after a large deviation (JSBSim A320, t_pd 1.5 s;
    25 kt); the loops nest (each slower than the one inside it), which the file is checked for.
    """

    rudder_input: Literal[RUDDER_INPUTS] = DEFAULT_LAWS["rudder_input"]  #: ``step`` or ``ramp`` (at ``rudder_rate``)
    rudder_rate: quantity("angular_rate", gt=0) | None = DEFAULT_LAWS["rudder_rate"]  #: of the ramp command [rad/s]
    #: ``forward_stick``, ``unload_nose_wheel`` (``hold_nose_load`` reads as it) or ``fixed``; None: the default
    elevator_law: Annotated[Literal[ELEVATOR_LAWS] | None, BeforeValidator(elevator_law_word)] = None
    aileron_law: Literal[AILERON_LAWS] = DEFAULT_LAWS["aileron_law"]  #: ``wings_level`` or ``neutral``
    #: ``track_centerline`` or ``hold_full_rudder``
    recovery_law: Literal[RECOVERY_LAWS] = DEFAULT_LAWS["recovery_law"]
    #: the pilot aims at the point of the centerline this far ahead in time (distance V_k x aim_time) [s]
    aim_time: quantity("time", gt=0) = RECOVERY_GAINS["aim_time"]
    #: the path turns toward the aimed track with it [s]
    track_time_constant: quantity("time", gt=0) = RECOVERY_GAINS["track_time_constant"]
    #: the yaw rate follows its command with it [s]
    yaw_rate_time_constant: quantity("time", gt=0) = RECOVERY_GAINS["yaw_rate_time_constant"]
    air: AirPilot = AirPilot()  #: the pilot of the sudden failure in the air (simulated V_MCA)

    @model_validator(mode="after")
    def _check(self):
        if self.rudder_input == "ramp" and self.rudder_rate is None:
            raise ValueError("rudder_input ramp needs rudder_rate, such as '60 deg/s'")
        if not self.yaw_rate_time_constant < self.track_time_constant < self.aim_time:
            raise ValueError("the recovery loops nest: yaw_rate_time_constant < track_time_constant < aim_time")
        return self
