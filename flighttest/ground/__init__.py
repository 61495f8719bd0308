"""Ground minimum control speed V_MCG (CS/FAR 25.149(e)) after HUANG, WANG and JIA (2011).

- :func:`simulate_engine_failure`: one engine failure at a given speed, with its time history.
- :func:`find_vmcg`: the lowest engine-failure speed that keeps d_max within the limit.
- :func:`balance_vmcg`: the static balance-equation V_MCG and beta_k (the paper's Table 1).
"""

from .jitcache import source_keyed_cache

with source_keyed_cache():  # every compiled module is imported (decorated) here
    from . import forces, integrate, model, pilot, simulate  # noqa: F401
    from .balance import balance_vmcg
    from .search import find_vmcg
    from .simulate import simulate_engine_failure

__all__ = ["balance_vmcg", "find_vmcg", "simulate_engine_failure"]
