"""The physics of one test point: the evaluator the runner calls in its workers.

The runner receives an evaluator, a function ``evaluate(aircraft, point) -> Evaluation``.
:func:`evaluate_point` is the real one: V_MCG by the aircraft-pilot simulation and the balance
method (``flighttest.ground``), V_MCA by the static balance (``flighttest.air``). Tests give the
runner other evaluators. (The one piece of physics the runner calls itself is the V_MCA crossover
mass it stores with each sweep's points, :mod:`flighttest.runner.batches`.)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from .aircraft import Aircraft
from .air import vmca
from .campaign import TestPoint
from .critical_engine import engine_for_single_case, gives_asymmetric_moment
from .ground import balance_vmcg, find_vmcg
from .results import BalanceResult, VmcaResult, VmcgResult

__all__ = ["Evaluation", "evaluate_point"]


@dataclass(frozen=True)
class Evaluation:
    """What the physics found for one point."""

    #: ``ok``; ``not_demonstrable`` (V_MCG: no controllable engine-failure speed before V_R;
    #: V_MCA: no balance); ``not_applicable`` (V_MCG and V_MCA: the failed engine gives no
    #: asymmetric moment, a centre engine; not an error)
    status: Literal["ok", "not_demonstrable", "not_applicable"]
    vmcg: VmcgResult | None = None  #: for vmcg points
    balance: BalanceResult | None = None  #: balance-method V_MCG, for vmcg points
    vmca: VmcaResult | None = None  #: for vmca points

    def history_frame(self):
        """The governing engine-failure run as a table (``TimeHistory.to_frame()``), or None."""
        if self.vmcg is None or self.vmcg.governing is None or self.vmcg.governing.history is None:
            return None
        return self.vmcg.governing.history.to_frame()

    @property
    def result(self) -> VmcgResult | VmcaResult:
        """The main result (what the Rerun log draws)."""
        return self.vmcg if self.vmcg is not None else self.vmca


def evaluate_point(aircraft: Aircraft, point: TestPoint, *, keep_histories: bool = False) -> Evaluation:
    """V_MCG (search and balance) or V_MCA of one test point.

    Parameters
    ----------
    aircraft : Aircraft
        The airplane, SI.
    point : TestPoint
        The point; ``point.conditions`` is a ``GroundConditions`` (vmcg) or ``AirConditions`` (vmca).
    keep_histories : bool
        Keep the time history of every run of a V_MCG search (for the Rerun log), not only the
        governing run's.

    Returns
    -------
    Evaluation
        Exceptions from the physics propagate: the runner records them as ``status: error``.
    """
    if point.kind == "vmcg":
        vmcg = find_vmcg(aircraft, point.conditions, keep_histories=keep_histories)
        if vmcg.status == "not_applicable":
            return Evaluation("not_applicable", vmcg=vmcg)
        balance = balance_vmcg(aircraft, point.conditions)
        return Evaluation("ok" if vmcg.status == "ok" else "not_demonstrable", vmcg=vmcg, balance=balance)
    engine = aircraft.engines[engine_for_single_case(aircraft.engines, point.conditions.failed_engine)]
    if not gives_asymmetric_moment(engine):  # a centre engine: nothing to control (as for V_MCG)
        nan = float("nan")
        return Evaluation("not_applicable", vmca=VmcaResult(
            "not_applicable", None, None, None, None, None, None, None, nan, nan, None, None, engine.name, 0.0,
            reason=f"engine {engine.name!r} is on the plane of symmetry: its failure gives no asymmetric thrust "
                   "moment, so V_MCA does not apply"))
    result = vmca(aircraft, point.conditions)
    return Evaluation("ok" if result.status == "ok" else "not_demonstrable", vmca=result)
