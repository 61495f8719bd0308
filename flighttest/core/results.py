"""Results of the physics, as frozen dataclasses with units in their field docs.

These are the contract between the physics (``ground/``, ``air/``) and everything that stores,
logs or reports them (``store``, ``rerunlog``, ``report``). Speeds are calibrated airspeeds unless
a name says otherwise; angles are radians; SI throughout.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Literal

import numpy as np

__all__ = [
    "TimeHistory",
    "RunSummary",
    "EngineFailureRun",
    "BalanceResult",
    "RunPeaks",
    "VmcgResult",
    "VmcaResult",
    "AirOutcome",
    "AirTimeHistory",
    "AirRunSummary",
    "AirEngineFailureRun",
    "VmcaDynamicResult",
    "VmclResult",
]

#: How an engine-failure run ended.
#: ``recovered``: recovery to a direction parallel to the centerline completed (before or at V_R,
#: :mod:`flighttest.ground.simulate`) with the deviation on both sides within the limit;
#: ``exceeded``: the deviation on either side passed the limit before recovery was completed (the
#: run may stop there: d_max is then a lower bound);
#: ``departed``: the airplane left the runway, the tire data or a safe yaw rate before recovery was
#: completed (``RunSummary.departure`` says which);
#: ``not_parallel``: liftoff (V_R) or the time limit came before recovery was completed.
Outcome = Literal["recovered", "exceeded", "departed", "not_parallel"]


@dataclass(frozen=True)
class TimeHistory:
    """Time history of one engine-failure run, one row per integration step.

    All arrays have the length of ``t`` except ``thrust`` (``len(t) x n_engines``).
    """

    t: np.ndarray  #: time since the engine cut [s]
    x: np.ndarray  #: distance along the runway from the cut [m]
    y: np.ndarray  #: lateral deviation of the CG from the centerline, right positive [m]
    y_main_gear: np.ndarray  #: lateral position of the outermost main gear (failed side) [m]
    V: np.ndarray  #: ground speed V_k [m/s]
    V_cas: np.ndarray  #: calibrated airspeed [m/s]
    psi: np.ndarray  #: heading from the runway direction, nose right positive [rad]
    chi: np.ndarray  #: track angle from the runway direction, right positive [rad]
    beta_k: np.ndarray  #: path sideslip chi - psi [rad]
    r: np.ndarray  #: yaw rate, nose right positive [rad/s]
    delta_r: np.ndarray  #: rudder, trailing edge left positive [rad]
    delta_a: np.ndarray  #: aileron, roll right positive [rad]
    delta_e: np.ndarray  #: elevator, trailing edge down positive [rad]
    thrust: np.ndarray  #: thrust of each engine [N] (negative: windmilling drag)
    N_main_left: np.ndarray  #: normal load, left main gear [N]
    N_main_right: np.ndarray  #: normal load, right main gear [N]
    N_nose: np.ndarray  #: normal load, nose gear [N]
    Fy_main_left: np.ndarray  #: tire side force, left main gear, body y [N]
    Fy_main_right: np.ndarray  #: tire side force, right main gear, body y [N]
    Fy_nose: np.ndarray  #: tire side force, nose gear, body y [N]
    engine_names: tuple[str, ...]  #: names of the columns of ``thrust``

    def to_frame(self):
        """The history as a pandas DataFrame with SI unit suffixes in the column names."""
        import pandas as pd

        cols = {}
        units = {"t": "s", "x": "m", "y": "m", "y_main_gear": "m", "V": "mps", "V_cas": "mps",
                 "psi": "rad", "chi": "rad", "beta_k": "rad", "r": "radps", "delta_r": "rad",
                 "delta_a": "rad", "delta_e": "rad"}
        for f in fields(self):
            if f.name in ("thrust", "engine_names"):
                continue
            unit = units.get(f.name, "N")
            cols[f"{f.name}_{unit}"] = getattr(self, f.name)
        for j, name in enumerate(self.engine_names):
            cols[f"thrust_{name}_N"] = self.thrust[:, j]
        return pd.DataFrame(cols)


@dataclass(frozen=True)
class RunSummary:
    """Summary of one engine-failure run."""

    V_ef: float  #: engine-failure speed, calibrated airspeed [m/s]
    outcome: Outcome
    d_max: float  #: largest |lateral deviation| of the CG until recovery to parallel is completed [m]
    t_d_max: float  #: time of d_max after the cut [s]
    x_d_max: float  #: distance along the runway at d_max [m]
    d_max_main_gear: float  #: largest |deviation| of the outermost main gear [m]
    t_end: float  #: time at which the run ended [s]
    V_end: float  #: calibrated airspeed at the end [m/s]
    #: where the integration stopped: ``parallel`` is completed recovery (``end="parallel"``); ``departed``:
    #: a departure (``departure``), before or (``end="rotation"``) after completed recovery
    ended_by: Literal["parallel", "liftoff", "time_limit", "deviation_stop", "departed"]
    t_parallel: float | None = None  #: first return of the path to parallel after the cut [s] (None: none)
    t_recovered: float | None = None  #: recovery to parallel completed [s] (None: not before the run ended)
    #: largest deviation of the CG toward the failed engine over the run as integrated [m] (with
    #: ``end="rotation"``: up to V_R or a departure, after the recovery too)
    toward_failed_max: float | None = None
    toward_failed_max_main_gear: float | None = None  #: the same for the outermost main wheel [m]
    # --- issue 20: both sides of the centerline, the pilot's t1, departures, pedal force ---
    d_max_live: float | None = None  #: largest deviation of the CG toward the live engine up to completed recovery [m]
    d_max_live_main_gear: float | None = None  #: the same for the outermost main wheel on the live side [m]
    #: the side whose deviation up to completed recovery came nearest the limit: ``failed`` or ``live``
    governing_side: Literal["failed", "live"] | None = None
    toward_live_max: float | None = None  #: largest deviation of the CG toward the live engine over the run [m]
    toward_live_max_main_gear: float | None = None  #: the same for the outermost main wheel on the live side [m]
    t_takeover: float | None = None  #: HUANG's t1, the pilot's recovery law from then on [s] (None: not reached)
    departure: str = ""  #: why the run departed, in words (empty: it did not)
    t_departure: float | None = None  #: when [s]
    #: largest pedal force of the rudder command up to completed recovery [N] (``controls.pedal_force``;
    #: None when the aircraft file gives none)
    peak_pedal_force: float | None = None

    def to_dict(self) -> dict:
        """The fields as a dict (every one a scalar: no deep copy, as ``asdict`` would make)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass(frozen=True)
class EngineFailureRun:
    """One simulated engine failure: its summary and, when kept, its time history."""

    summary: RunSummary
    history: TimeHistory | None = None


@dataclass(frozen=True)
class BalanceResult:
    """Static balance-equation V_MCG (HUANG 2011 section 7, ref [4])."""

    method: Literal["aero_thrust", "with_tires"]  #: which forces enter the balance
    status: Literal["ok", "no_solution"]
    V_mcg: float | None  #: lowest speed with side force and yaw moment balanced, CAS [m/s]
    beta_k: float | None  #: path sideslip at that balance [rad]
    delta_r: float  #: rudder used (full, away from the failed engine) [rad]
    reason: str = ""

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class RunPeaks:
    """What a test team plans with, from the governing run at V_MCG, over the run as integrated: from
    the cut to completed recovery (or the liftoff that ends it). Magnitudes; SI, angles rad."""

    #: V1(MCG): V_EF plus the speed gained with the engine out during the 25.107(a)(2) recognition interval
    #: (``GroundConditions.v1_recognition_time``), i.e. the airspeed then, CAS [m/s]
    V1_mcg: float
    rudder: float  #: largest |delta_r| [rad]
    heading: float  #: largest |psi|, heading change from the runway direction [rad]
    yaw_rate: float  #: largest |r| [rad/s]
    beta_k: float  #: largest |beta_k|, path sideslip [rad]
    min_nose_wheel_load: float  #: smallest nose-gear normal load [N]
    #: largest rudder pedal force [N] by ``controls.pedal_force`` (of the pilot's command); None when the
    #: aircraft file gives none
    pedal_force: float | None = None
    #: the pedal-force limit applied to the rudder at every instant [N]; None without ``controls.pedal_force``
    pedal_force_limit: float | None = None
    v1_recognition_time: float | None = None  #: the interval V1_mcg adds to V_EF [s]

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class VmcgResult:
    """V_MCG of one test point by the dynamic aircraft-pilot simulation."""

    #: ``not_applicable``: the failed engine gives no asymmetric moment (on the plane of symmetry)
    status: Literal["ok", "not_demonstrable", "not_applicable"]
    V_mcg: float | None  #: lowest engine-failure speed that demonstrates control, CAS [m/s]
    failed_engine: str  #: the engine that failed (the critical one when asked for)
    deviation_limit: float  #: the limit used [m]
    d_max: float | None  #: d_max of the run at V_mcg [m]
    #: smallest criterion d_max (the larger side's) of the search's runs that came back parallel [m] (inf if
    #: none): of the runs made, so a scan's jump can step over a smaller one above V_MCG
    best_d_max: float
    window: tuple[float, float] | None  #: controllable engine-failure speeds found, CAS [m/s]
    runs: tuple[EngineFailureRun, ...]  #: every run of the search, in the order tried
    governing: EngineFailureRun | None  #: the run at V_mcg (with its history)
    reason: str = ""  #: why control was not demonstrable, in words
    tolerance: float = 0.1  #: speed tolerance of the search [m/s]
    peaks: RunPeaks | None = None  #: peaks of the governing run (``ok`` results)

    @property
    def below_floor(self) -> bool:
        """Whether an ``ok`` result is controllable down to the lowest speed searched: no run below
        its V_mcg failed, so V_mcg is an upper bound (the report reads "at or below")."""
        return self.status == "ok" and not any(
            r.summary.V_ef < self.V_mcg and r.summary.outcome != "recovered" for r in self.runs)

    def to_dict(self) -> dict:
        """Plain data for JSON (no time histories)."""
        return {
            "status": self.status,
            "V_mcg": self.V_mcg,
            "below_floor": self.below_floor,
            "failed_engine": self.failed_engine,
            "deviation_limit": self.deviation_limit,
            "d_max": self.d_max,
            "best_d_max": self.best_d_max if np.isfinite(self.best_d_max) else None,
            "window": list(self.window) if self.window else None,
            "reason": self.reason,
            "tolerance": self.tolerance,
            "runs": [run.summary.to_dict() for run in self.runs],
            "governing": self.governing.summary.to_dict() if self.governing else None,
            "peaks": self.peaks.to_dict() if self.peaks else None,
        }


@dataclass(frozen=True)
class VmcaResult:
    """V_MCA of one weight by the static balance (Cavanaugh VMCAv1)."""

    #: ``beyond_data``: a balance exists only with a sideslip beyond the data's (``aerodynamics.air.
    #: sideslip_limit``); its values are given, but the model cannot vouch for them
    status: Literal["ok", "no_solution", "beyond_data", "not_applicable"]
    branch: Literal["rudder_limited", "aileron_limited"] | None
    V_mca_tas: float | None  #: true airspeed [m/s]
    V_mca_cas: float | None  #: calibrated airspeed [m/s]
    V_mca_eas: float | None  #: equivalent airspeed [m/s]
    beta: float | None  #: sideslip [rad]
    delta_r: float | None  #: rudder [rad]
    delta_a: float | None  #: aileron [rad]
    V_stall_tas: float  #: stall speed from C_L_max, true airspeed [m/s]
    V_stall_cas: float  #: stall speed, calibrated airspeed [m/s]
    ratio_to_stall: float | None  #: V_MCA / V_S [-]
    meets_113_vsr: bool | None  #: V_MCA <= 1.13 V_SR (25.149(c)), calibrated airspeeds
    failed_engine: str
    thrust: float  #: asymmetric thrust used [N]
    reason: str = ""
    #: bank of the solution toward the live engine, magnitude [rad]: the point's, or the one of 0 .. bank_limit
    #: that gives the lowest V_MCA (25.149(b)); None where not applicable
    bank: float | None = None
    pitch_attitude: float | None = None  #: theta of the balance's steady climb [rad] (0: level flight)
    V_sr_cas: float | None = None  #: the V_SR of the 1.13 V_SR check, calibrated airspeed [m/s]
    #: mass at which that V_SR is taken [kg]: ``mass.max_takeoff_mass`` at sea level ISA (25.149(c)(4)),
    #: or the point's own mass and air when the aircraft file gives no maximum takeoff mass
    V_sr_mass: float | None = None
    #: V_MCL-2 (25.149(g)): the second inoperative engine, resolved from ``second_failed_engine``; None: one engine out
    second_failed_engine: str | None = None

    def to_dict(self) -> dict:
        return asdict(self)


#: How an engine failure in the air ended (:mod:`flighttest.air.dynamic.simulate`).
#: ``recovered``: every criterion of 25.149(b)-(d) met; ``heading``: the heading changed more than
#: the limit (20 deg); ``attitude``: the bank went beyond the dangerous-attitude bound (45 deg) or the
#: rates beyond any recovery; ``sideslip``: the sideslip left the data's range (a departure);
#: ``pedal_force``: the rudder needed more than the pedal-force limit (150 lbf); ``not_straight``:
#: straight flight at the pilot's bank (at most 5 deg) was not held at the end (control exhausted).
AirOutcome = Literal["recovered", "heading", "attitude", "sideslip", "pedal_force", "not_straight"]


#: Unit suffix of each AirTimeHistory column in its frame (the rest are angles, ``rad``).
_AIR_UNITS = {"t": "s", "V_cas": "mps", "p": "radps", "r": "radps", "pedal_force": "N"}


@dataclass(frozen=True)
class AirTimeHistory:
    """Time history of one engine failure in the air, one row per integration step (Rerun-ready arrays).

    All arrays have the length of ``t`` except ``thrust`` (``len(t) x n_engines``). Body axes x forward,
    y right, z down.
    """

    t: np.ndarray  #: time since the engine cut [s]
    V_cas: np.ndarray  #: calibrated airspeed (held) [m/s]
    beta: np.ndarray  #: sideslip, air from the right positive [rad]
    p: np.ndarray  #: roll rate, right wing down positive [rad/s]
    r: np.ndarray  #: yaw rate, nose right positive [rad/s]
    phi: np.ndarray  #: bank, right wing down positive [rad]
    psi: np.ndarray  #: heading change since the cut, nose right positive [rad]
    theta: np.ndarray  #: pitch attitude (held) [rad]
    delta_r: np.ndarray  #: rudder, trailing edge left positive [rad]
    delta_a: np.ndarray  #: aileron, rolling right positive [rad]
    delta_e: np.ndarray  #: elevator [rad]: NaN, the speed is held without an elevator model
    rudder_command: np.ndarray  #: the pilot's rudder command [rad]
    aileron_command: np.ndarray  #: the pilot's aileron command [rad]
    pedal_force: np.ndarray  #: rudder pedal force [N] (NaN when the aircraft gives no pedal-force relation)
    thrust: np.ndarray  #: thrust of each engine [N] (negative: windmilling drag)
    engine_names: tuple[str, ...]  #: names of the columns of ``thrust``

    def to_frame(self):
        """The history as a pandas DataFrame with SI unit suffixes in the column names."""
        import pandas as pd

        units = _AIR_UNITS
        cols = {f"{f.name}_{units.get(f.name, 'rad')}": getattr(self, f.name) for f in fields(self)
                if f.name not in ("thrust", "engine_names")}
        for j, name in enumerate(self.engine_names):
            cols[f"thrust_{name}_N"] = self.thrust[:, j]
        return pd.DataFrame(cols)

    @classmethod
    def from_frame(cls, frame) -> "AirTimeHistory":
        """The history :meth:`to_frame` wrote (e.g. a V_MCL roll run read back from ``histories/``)."""
        units = _AIR_UNITS
        names = [f.name for f in fields(cls) if f.name not in ("thrust", "engine_names")]
        thrust = [c for c in frame.columns if c.startswith("thrust_") and c.endswith("_N")]
        return cls(**{n: frame[f"{n}_{units.get(n, 'rad')}"].to_numpy(float) for n in names},
                   thrust=frame[thrust].to_numpy(float).reshape(len(frame), len(thrust)),
                   engine_names=tuple(c[len("thrust_"):-len("_N")] for c in thrust))


@dataclass(frozen=True)
class AirRunSummary:
    """Summary of one engine failure in the air; angles are magnitudes unless signed in their doc."""

    V_cas: float  #: speed of the failure (held), calibrated airspeed [m/s]
    outcome: AirOutcome
    reason: str  #: the outcome in words
    heading_change: float  #: largest |psi| after the cut [rad]
    t_heading_change: float  #: its time after the cut [s]
    peak_bank: float  #: largest |phi| [rad]
    peak_sideslip: float  #: largest |beta| [rad]
    peak_pedal_force: float | None  #: largest rudder pedal force [N]; None when not known
    t_end: float  #: time the run ended [s]
    ended_by: Literal["time", "sideslip", "attitude", "heading"]
    straight: bool  #: straight flight at the pilot's bank held at the end (25.149(b))
    bank_target: float  #: bank the pilot held, signed, right wing down positive [rad]
    pitch_attitude: float  #: theta of the climb (held) [rad]
    alpha: float  #: angle of attack (held) [rad]

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class AirEngineFailureRun:
    """One simulated engine failure in the air: its summary and, when kept, its time history."""

    summary: AirRunSummary
    history: AirTimeHistory | None = None


@dataclass(frozen=True)
class VmcaDynamicResult:
    """The simulated V_MCA of one point: the lowest CAS at which a sudden failure is recovered (25.149(b)-(d))."""

    #: ``ok``; ``not_demonstrable`` (no speed searched recovers); ``not_applicable`` (a centre engine)
    status: Literal["ok", "not_demonstrable", "not_applicable"]
    V_mca_dynamic: float | None  #: calibrated airspeed [m/s]
    failed_engine: str
    t_pd: float  #: reaction delay [s]
    heading_change: float | None  #: largest heading change of the run at V_mca_dynamic [rad]
    peak_bank: float | None  #: largest |bank| of that run [rad]
    peak_pedal_force: float | None  #: largest pedal force of that run [N] (None: not known)
    static_bank: float | None  #: bank of the static balance, the pilot's target, magnitude [rad]
    V_mca_static: float | None  #: the static balance's V_MCA at that bank, CAS [m/s]
    V_stall_cas: float  #: 1-g stall speed from C_L_max at the point, CAS [m/s]
    runs: tuple[AirEngineFailureRun, ...]  #: every run of the search, in the order tried
    governing: AirEngineFailureRun | None  #: the run at V_mca_dynamic, with its history
    reason: str = ""
    tolerance: float = 0.1  #: speed tolerance of the search [m/s]
    #: every run recovered down to the lowest speed searched: V_mca_dynamic is that speed, an upper bound
    below_floor: bool = False

    @property
    def below_stall(self) -> bool:
        """V_mca_dynamic is below the 1-g stall speed: V_MCA is then stall-limited in practice."""
        return self.V_mca_dynamic is not None and self.V_mca_dynamic < self.V_stall_cas

    def to_dict(self) -> dict:
        """Plain data for JSON (no time histories)."""
        out = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("runs", "governing")}
        out["below_stall"] = self.below_stall
        out["runs"] = [r.summary.to_dict() for r in self.runs]
        out["governing"] = self.governing.summary.to_dict() if self.governing else None
        return out


@dataclass(frozen=True)
class VmclResult:
    """V_MCL of one point (25.149(f)-(h)): the static balance in the approach/landing configuration and the
    roll check of (h)(3)."""

    #: ``not_applicable``: the failed engine gives no asymmetric moment (a centre engine; set by the runner)
    status: Literal["ok", "no_solution", "roll_limited_beyond", "not_applicable"]
    V_mcl: float | None  #: calibrated airspeed [m/s]
    static: VmcaResult  #: the static balance in the point's configuration (its bank, branch, ...)
    time_to_roll_20: float | None  #: at V_mcl: time to roll 20 deg away from the inoperative engine [s]
    roll_limited: bool | None  #: V_mcl is raised above the static balance by the roll check
    roll_history: AirTimeHistory | None  #: the roll run at V_mcl (at the static speed when none passes)
    reason: str = ""

    def to_dict(self) -> dict:
        """Plain data for JSON (no time history); ``static`` as ``VmcaResult.to_dict()``."""
        return {"status": self.status, "V_mcl": self.V_mcl, "static": self.static.to_dict(),
                "time_to_roll_20": self.time_to_roll_20, "roll_limited": self.roll_limited, "reason": self.reason}
