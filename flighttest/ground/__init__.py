"""Ground minimum control speed V_MCG (CS/FAR 25.149(e)) after HUANG, WANG and JIA (2011).

- :func:`simulate_engine_failure`: one engine failure at a given speed, with its time history.
- :func:`find_vmcg`: the lowest engine-failure speed that keeps d_max within the limit.
- :func:`balance_vmcg`: the static balance-equation V_MCG and beta_k (the paper's Table 1).
"""

from .jitcache import cache_dir, source_keyed_cache

with source_keyed_cache():  # every compiled module is imported (decorated) here
    from . import forces, integrate, model, pilot, simulate  # noqa: F401
    from .balance import balance_vmcg
    from .search import find_vmcg
    from .simulate import simulate_engine_failure

__all__ = ["balance_vmcg", "find_vmcg", "simulate_engine_failure", "is_compiled"]


def is_compiled() -> bool:
    """Whether the compiled integration of these sources is in the cache (else the first run in a process
    compiles it, about 15 s of one core; later processes load it in about 1 s)."""
    return any(cache_dir().glob("**/integrate.integrate-*.nbi"))
