"""In-air minimum control speed V_MCA (CS/FAR 25.149(c)) by the static balance of Cavanaugh's VMCAv1.

    from flighttest import load_aircraft, AirConditions
    from flighttest.air import vmca, vmca_sweep, crossover_mass

    ac = load_aircraft("campaigns/aircraft/b747-100.yaml")
    cond = AirConditions(mass=272_155.0)      # 600,000 lb, 5 deg bank, sea level ISA
    result = vmca(ac, cond)                   # VmcaResult: branch, V_mca_tas [m/s], ...
    table = vmca_sweep(ac, masses, cond)      # pandas DataFrame, one row per mass
    m_x = crossover_mass(ac, cond)            # [kg] where rudder and aileron both reach their limits

Modules: ``equations`` (eqs 1-3 and their solution), ``branches`` (rudder- and aileron-limited
branches, the governing one), ``vmca`` (results of one weight, sweeps), ``crossover`` (the weight
where the branches meet).
"""

from .crossover import crossover_mass
from .vmca import vmca, vmca_sweep

__all__ = ["vmca", "vmca_sweep", "crossover_mass"]
