"""flighttest: plan and report minimum-control-speed tests of transport airplanes (CS/FAR 25.149).

Python API (SI units: m, kg, s, N, rad; speeds are calibrated airspeeds unless named otherwise)::

    from flighttest import load_aircraft, GroundConditions
    from flighttest.ground import simulate_engine_failure, find_vmcg, balance_vmcg

    ac = load_aircraft("campaigns/aircraft/huang2011-4eng.yaml")
    cond = GroundConditions(mass=54_000, cg=0.25, t_pd=1.5, failed_engine="right_outboard")
    result = find_vmcg(ac, cond)          # VmcgResult: V_mcg [m/s], search log, governing run
    balance = balance_vmcg(ac, cond)      # BalanceResult: V_mcg [m/s], beta_k [rad]

    campaign = load_campaign("campaigns/huang2011-table1.yaml")
    outcome = run_campaign(campaign, "runs/table1")   # stores points/, results.csv, manifest.json
"""

__version__ = "0.1.0"

from .aircraft import Aircraft, load_aircraft  # noqa: E402
from .campaign import Campaign, load_campaign  # noqa: E402
from .conditions import AirConditions, GroundConditions  # noqa: E402
from .errors import InputError  # noqa: E402
from .runner import run_campaign  # noqa: E402

__all__ = ["Aircraft", "AirConditions", "Campaign", "GroundConditions", "InputError", "load_aircraft",
           "load_campaign", "run_campaign", "__version__"]
