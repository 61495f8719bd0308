"""The simulated V_MCA: the lowest calibrated airspeed at which a sudden failure is recovered (25.149(b)-(d)).

The search, made robust as the V_MCG search (:mod:`flighttest.ground.search`): a run passes only when
it is ``recovered`` (:mod:`flighttest.air.dynamic.simulate`). From ``V_top`` (the static V_MCA or the
stall speed, whichever is higher, plus :data:`TOP_MARGIN`; within the thrust data; raised by
:data:`TOP_MARGIN` up to :data:`TOP_RAISES` times while the failure is not recovered there: a long
reaction delay can put the simulated V_MCA far above the static one) the speed is scanned downward
in steps of ``scan_step`` to the first failure, and the interval between it and the last pass is
bisected to ``tolerance``. Every speed of the scan above the reported V_MCA was flown and
recovered: a failure just above V_MCA could hide only inside one scan step (0.5 m/s by default), and
the tests fly a fine grid above the reported V_MCA to check there is none. A failure at the highest ``V_top``
is ``not_demonstrable`` (control is not shown at any speed searched); recoveries all the way down to
the floor (:data:`FLOOR_FRACTION` of the lower of the static V_MCA and the stall speed) give an ``ok``
result with ``below_floor`` (V_MCA at or below it). The model holds the speed and has no stall:
a V_MCA below the 1-g stall speed is reported with ``below_stall`` (stall-limited in practice).

The pilot holds the bank of the static balance (the point's, or the one of 0 .. ``bank_limit`` that
gives the lowest static V_MCA), so the simulated V_MCA checks the static one at the same bank.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ...core.atmosphere import isa, tas_to_cas
from ...core.conditions import AirConditions
from ...core.constants import G0
from ...core.critical_engine import NO_MOMENT_REASON, engine_for_single_case, gives_asymmetric_moment
from ...core.results import AirEngineFailureRun, VmcaDynamicResult
from .parameters import build_air_model
from .simulate import run_air_model

if TYPE_CHECKING:
    from ...aircraft.model import Aircraft

__all__ = ["find_vmca_dynamic", "TOP_MARGIN", "TOP_RAISES", "FLOOR_FRACTION"]

TOP_MARGIN = 25.0  #: the scan starts this far above the static V_MCA or the stall speed [m/s]
#: times the start is raised by TOP_MARGIN while the failure is not recovered there [-] (the example twin
#: at 50 t, t_pd 3 s: not recovered at 81.7 m/s CAS, recovered from about 90 m/s)
TOP_RAISES = 3
FLOOR_FRACTION = 0.7  #: the scan ends at this fraction of the lower of the static V_MCA and V_S [-]


def find_vmca_dynamic(aircraft: Aircraft, conditions: AirConditions, *, tolerance: float = 0.1,
                      scan_step: float = 0.5, dt: float | None = None, static=None,
                      keep_histories: bool = False) -> VmcaDynamicResult:
    """The simulated V_MCA of one point.

    Parameters
    ----------
    aircraft : Aircraft
        With the simulated V_MCA's data (``aircraft.missing_for("vmca_dynamic")`` empty).
    conditions : AirConditions
        The point; ``t_pd`` [s] the pilot's delay; the criteria's limits.
    tolerance : float
        Width of the final bracket [m/s].
    scan_step : float
        Step of the downward scan [m/s].
    dt : float, optional
        Integration step [s]; default ``conditions.integration_step``.
    static : VmcaResult, optional
        The point's static V_MCA, if already computed (:func:`flighttest.air.vmca`).
    keep_histories : bool
        Keep the time history of every run of the search (for the Rerun log), not only the governing run's.

    Returns
    -------
    VmcaDynamicResult
        V_mca_dynamic (CAS [m/s]) with the governing run and its history, or ``not_demonstrable``
        with the reason; ``not_applicable`` for a centre engine.
    """
    from ..vmca import vmca

    engine = aircraft.engines[engine_for_single_case(aircraft.engines, conditions.failed_engine)]
    atm = isa(conditions.altitude, conditions.delta_isa)
    air = aircraft.configured(conditions.configuration).aerodynamics.air
    V_s = float(tas_to_cas(math.sqrt(2.0 * conditions.mass * G0 / (atm.density * aircraft.geometry.wing_area
                                                                   * air.C_L_max)), atm))
    if not gives_asymmetric_moment(engine):
        return VmcaDynamicResult("not_applicable", None, engine.name, conditions.t_pd, None, None, None, None, None,
                                 V_s, (), None, reason=NO_MOMENT_REASON.format(name=engine.name, lateral=engine.lateral),
                                 tolerance=tolerance)
    static = vmca(aircraft, conditions) if static is None else static
    bank = static.bank if static.bank is not None else conditions.bank_limit
    model = build_air_model(aircraft, conditions, bank)
    V_static = static.V_mca_cas
    V_top = max(V_static or 0.0, V_s) + TOP_MARGIN
    # (a hair inside the table's last speed: the round trip CAS -> TAS must not leave it)
    V_max = (float(tas_to_cas(model.thrust.max_speed, atm)) * (1.0 - 1e-9) if np.isfinite(model.thrust.max_speed)
             else math.inf)
    V_top = min(V_top, V_max)
    V_floor = FLOOR_FRACTION * min(V_static or V_s, V_s)
    runs: list[AirEngineFailureRun] = []

    def fly(V: float) -> AirEngineFailureRun:
        runs.append(run_air_model(model, V, conditions, keep_history=keep_histories, dt=dt))
        return runs[-1]

    def passes(run: AirEngineFailureRun) -> bool:
        return run.summary.outcome == "recovered"

    def result(status, lowest=None, reason="", below_floor=False) -> VmcaDynamicResult:
        if lowest is None or lowest.history is not None:  # with keep_histories the run has its history
            governing = lowest
        else:
            governing = run_air_model(model, lowest.summary.V_cas, conditions, keep_history=True, dt=dt)
        s = governing.summary if governing else None
        return VmcaDynamicResult(
            status, s.V_cas if s else None, model.failed_engine, conditions.t_pd, s.heading_change if s else None,
            s.peak_bank if s else None, s.peak_pedal_force if s else None, bank, V_static, V_s, tuple(runs), governing,
            reason=reason, tolerance=tolerance, below_floor=below_floor)

    top = fly(V_top)
    for _ in range(TOP_RAISES):
        if passes(top) or V_top >= V_max:
            break
        V_top = min(V_top + TOP_MARGIN, V_max)
        top = fly(V_top)
    if not passes(top):
        return result("not_demonstrable", reason=f"the failure is not recovered at the highest speed searched, "
                                                 f"{V_top:.2f} m/s CAS: {top.summary.reason}")
    lowest, failed = top, None
    k = 1
    while True:
        V = round(V_top - k * scan_step, 9)
        if V < V_floor:
            break
        run = fly(V)
        if not passes(run):
            failed = run
            break
        lowest, k = run, k + 1
    if failed is None:
        return result("ok", lowest, reason=f"recovered down to the lowest speed searched, {lowest.summary.V_cas:.2f} "
                                           "m/s CAS: V_MCA is at or below it", below_floor=True)
    lo, hi = failed.summary.V_cas, lowest.summary.V_cas
    while hi - lo > tolerance:
        run = fly(0.5 * (lo + hi))
        if passes(run):
            lowest, hi = run, run.summary.V_cas
        else:
            lo = run.summary.V_cas
    return result("ok", lowest)
