"""Air minimum control speed V_MCA by the static balance of Cavanaugh's VMCAv1.

Source: M. A. Cavanaugh, *VMCAv1.m User's Manual*, Virginia Tech, 2004 ("Cavanaugh 2004"), eqs 1-3
and the program listing of its Appendix A (lines 39-164).

With one engine failed, the airplane flies straight at constant heading with a bank angle phi
toward the live engine. Side force, yawing moment and rolling moment balance (eqs 1-3)::

    C_Y_beta beta + C_Y_da da + C_Y_dr dr + 2 W sin(phi) / (rho S) u            = 0   (1)
    C_n_beta beta + C_n_da da + C_n_dr dr + 2 T l / (rho S b) u + C_D,eng l / b = 0   (2)
    C_l_beta beta + C_l_da da + C_l_dr dr                                         = 0   (3)

with u = 1/V^2 (V true airspeed). With one control surface at its limit the system is linear in
the three unknowns beta, the other (free) surface and u. Two branches:

- ``rudder_limited``: rudder at its limit, aileron free (light weights);
- ``aileron_limited``: aileron at its limit, rudder free (heavy weights, where the sideslip the
  bank produces needs more aileron than there is).

The governing V_MCA at a weight is the lowest speed of a branch whose free surface stays within
its limit. Both surfaces are deflected against the failure, as in the listing: for a right-engine
failure rudder positive (trailing edge left), aileron negative (roll left), bank negative (left
wing down, toward the live engine); a left-engine failure is the mirror image.

Sign conventions are those of :mod:`flighttest.aircraft`: beta positive nose left (velocity to the
right of the nose), rudder positive trailing edge left, aileron positive rolling right, bank
positive right wing down, lateral positions positive right. The thrust arm ``l`` is the signed
lateral position of the failed engine: the live engine mirroring it (thrust T at ``-l``) and the
windmilling drag of the failed one (at ``l``) both yaw the nose toward the failed engine,
``N = T l + D l`` (eq 2). The layout is assumed symmetric (the mirror engine exists).

Units: SI throughout, derivatives per radian (the aircraft file converts "1/deg" exactly with
pi/180). The listing uses 57.3 deg/rad for the bank angle, 1.15 mph/kt (exact: 1.150779) and
rho = 0.002377 slug/ft^3; its knots are therefore 0.068 % high and its bank sine 0.007 % low,
which is why this module differs from it by about 0.07 % (see the validation test).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

from ..atmosphere import Atmosphere, isa, tas_to_cas, tas_to_eas
from ..conditions import AirConditions
from ..constants import G0, RHO0_ISA
from ..critical_engine import engine_for_single_case
from ..results import VmcaResult
from ..units import KNOT, POUND

if TYPE_CHECKING:
    from ..aircraft import Aircraft

__all__ = ["vmca", "vmca_sweep", "crossover_mass"]

RUDDER_LIMITED = "rudder_limited"
AILERON_LIMITED = "aileron_limited"

#: Relative tolerance on a free surface reaching its limit (rounding at the crossover weight).
_LIMIT_RTOL = 1e-12
#: Convergence of the speed iteration when thrust or the rudder limit depend on speed [-].
_SPEED_RTOL = 1e-13
_MAX_ITERATIONS = 100


@dataclass(frozen=True)
class _Balance:
    """Everything of eqs 1-3 that does not depend on weight, in SI, for one failed engine."""

    failed_engine: str
    rho: float  #: air density [kg/m^3]
    atmosphere: Atmosphere
    S: float  #: wing area [m^2]
    b: float  #: span [m]
    arm: float  #: signed lateral position of the failed engine, right positive [m]
    sin_phi: float  #: sine of the bank angle, right wing down positive [-]
    C_D_eng: float  #: windmilling drag coefficient of the failed engine [-]
    C_L_max: float  #: [-]
    Y: tuple[float, float, float]  #: C_Y per (beta, aileron, rudder) [1/rad]
    n: tuple[float, float, float]  #: C_n per (beta, aileron, rudder) [1/rad]
    l: tuple[float, float, float]  #: C_l per (beta, aileron, rudder) [1/rad]
    rudder_sign: float  #: +1 when the rudder counters the failure with positive deflection
    aileron_limit: float  #: magnitude [rad]
    rudder_limit: Callable  #: magnitude [rad] against dynamic pressure [Pa]
    thrust: Callable  #: asymmetric thrust [N] against true airspeed [m/s]
    speed_dependent: bool  #: thrust or rudder limit change with speed (iterate)


def _balance(aircraft: Aircraft, conditions: AirConditions) -> _Balance:
    missing = aircraft.missing_for("vmca")
    if missing:
        raise ValueError(f"aircraft {aircraft.name!r} lacks {', '.join(missing)} for V_MCA")
    if not 0.0 <= conditions.bank < np.pi / 2:
        raise ValueError(f"bank must be a magnitude in [0, 90) deg toward the live engine, found {conditions.bank} rad")
    if conditions.thrust is not None and not conditions.thrust >= 0.0:
        raise ValueError(f"asymmetric thrust must be >= 0 N, found {conditions.thrust}")
    try:
        index = engine_for_single_case(aircraft.engines, conditions.failed_engine)
    except KeyError as exc:
        raise ValueError(str(exc).strip("'\"")) from None
    arm = aircraft.engines[index].lateral
    if arm == 0.0:
        raise ValueError(f"engine {aircraft.engines[index].name!r} is on the plane of symmetry: no asymmetric thrust")
    side = np.sign(arm)  # +1 right engine failed
    air = aircraft.aerodynamics.air
    prop = aircraft.propulsion
    atm = isa(conditions.altitude, conditions.delta_isa)
    sigma = atm.density / RHO0_ISA
    S = aircraft.geometry.wing_area
    controls = aircraft.controls
    if conditions.thrust is None:
        def thrust(V):
            return prop.available_thrust(V, sigma)
        thrust_varies = prop.speed_lapse != 0.0 or prop.speed_lapse_2 != 0.0
    else:
        def thrust(V):
            return np.full_like(V, conditions.thrust, dtype=float)
        thrust_varies = False
    return _Balance(
        failed_engine=aircraft.engines[index].name,
        rho=atm.density,
        atmosphere=atm,
        S=S,
        b=aircraft.geometry.span,
        arm=arm,
        sin_phi=float(np.sin(-side * conditions.bank)),  # bank toward the live engine
        C_D_eng=prop.windmill_coefficient(S),  # Cavanaugh 2004, eq. 6; VMCAv1.m line 40
        C_L_max=air.C_L_max,
        Y=(air.C_Y_beta, air.C_Y_da, air.C_Y_dr),
        n=(air.C_n_beta, air.C_n_da, air.C_n_dr),
        l=(air.C_l_beta, air.C_l_da, air.C_l_dr),
        rudder_sign=float(side),
        aileron_limit=controls.aileron_limit,
        rudder_limit=controls.rudder_limit_at,
        thrust=thrust,
        speed_dependent=thrust_varies or controls.rudder_schedule is not None,
    )


def _solve(bal: _Balance, W, T, fixed, branch: str):
    """Solve eqs 1-3 for (beta, free surface, u = 1/V^2) by Cramer's rule, vectorised.

    Parameters
    ----------
    bal : _Balance
        The weight-independent terms.
    W : numpy.ndarray
        Weight [N].
    T : numpy.ndarray
        Asymmetric thrust [N].
    fixed : numpy.ndarray
        Deflection of the surface held at its limit, signed [rad].
    branch : str
        ``rudder_limited`` (rudder fixed, aileron free) or ``aileron_limited``.

    Returns
    -------
    beta, free, u : numpy.ndarray
        Sideslip [rad], free surface [rad] and 1/V^2 [s^2/m^2]; not finite where the system is
        singular.
    """
    # columns (beta, free surface, u); the fixed surface goes to the right-hand side
    free, fix = (1, 2) if branch == RUDDER_LIMITED else (2, 1)
    Yb, Ys, Yf = bal.Y[0], bal.Y[free], bal.Y[fix]
    nb, ns, nf = bal.n[0], bal.n[free], bal.n[fix]
    lb, ls, lf = bal.l[0], bal.l[free], bal.l[fix]
    # Cavanaugh 2004, eq. 1; VMCAv1.m lines 48-51, 65: weight term 2 W sin(phi) / (rho S)
    w = 2.0 * W * bal.sin_phi / (bal.rho * bal.S)
    r1 = -Yf * fixed
    # Cavanaugh 2004, eq. 2; VMCAv1.m lines 52-55, 66: thrust term 2 T l / (rho S b), windmilling
    # drag C_D,eng l / b (the listing carries it as a fourth unknown fixed at 1, lines 41-44, 68)
    t = 2.0 * T * bal.arm / (bal.rho * bal.S * bal.b)
    r2 = -nf * fixed - bal.C_D_eng * bal.arm / bal.b
    # Cavanaugh 2004, eq. 3; VMCAv1.m lines 56-59, 67
    r3 = -lf * fixed
    # Cramer's rule (VMCAv1.m line 73, "Kramer's rule"), expanded along the u column, the only
    # one that depends on weight and thrust
    with np.errstate(divide="ignore", invalid="ignore"):
        det = w * (nb * ls - ns * lb) - t * (Yb * ls - Ys * lb)
        det_beta = w * (r2 * ls - ns * r3) - t * (r1 * ls - Ys * r3)
        det_free = w * (nb * r3 - r2 * lb) - t * (Yb * r3 - r1 * lb)
        det_u = Yb * (ns * r3 - r2 * ls) - Ys * (nb * r3 - r2 * lb) + r1 * (nb * ls - ns * lb)
        return det_beta / det, det_free / det, det_u / det


def _fixed_deflection(bal: _Balance, branch: str, V):
    """Signed deflection [rad] of the surface held at its limit at true airspeed ``V`` [m/s]."""
    if branch == RUDDER_LIMITED:
        return bal.rudder_sign * bal.rudder_limit(0.5 * bal.rho * V**2)
    return -bal.rudder_sign * bal.aileron_limit


def _speed_of(u):
    """True airspeed [m/s] from u = 1/V^2, NaN (internal only) where no real speed exists."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.isfinite(u) & (u > 0.0), 1.0 / np.sqrt(np.where(u > 0.0, u, 1.0)), np.nan)


def _iterate_speed(step, n: int, iterate: bool):
    """Fixed point V = step(V) from V = 0, elementwise; returns (V, converged).

    Thrust and a scheduled rudder limit depend on speed; the balance gives the speed. With neither
    depending on speed one step is exact.
    """
    V = step(np.zeros(n))
    if not iterate:
        return V, np.ones(n, dtype=bool)
    for _ in range(_MAX_ITERATIONS):
        V_next = step(np.nan_to_num(V))
        done = (np.abs(V_next - V) <= _SPEED_RTOL * np.abs(V_next)) | ~np.isfinite(V_next)
        V = V_next
        if done.all():
            return V, np.ones(n, dtype=bool)
    return V, done


@dataclass(frozen=True)
class _Branch:
    """One branch at every weight (internal arrays, NaN where no real speed)."""

    name: str
    V: np.ndarray  #: true airspeed [m/s]
    T: np.ndarray  #: thrust [N]
    beta: np.ndarray  #: [rad]
    delta_r: np.ndarray  #: [rad]
    delta_a: np.ndarray  #: [rad]
    free_limit: np.ndarray  #: limit magnitude of the free surface at V [rad]
    converged: np.ndarray  #: the speed iteration converged

    @property
    def free(self):
        return self.delta_a if self.name == RUDDER_LIMITED else self.delta_r

    @property
    def real(self):
        """The equations give a real speed."""
        return np.isfinite(self.V) & self.converged

    @property
    def valid(self):
        """Real speed and free surface within its limit."""
        with np.errstate(invalid="ignore"):
            within = np.abs(self.free) <= self.free_limit * (1.0 + _LIMIT_RTOL)
        return self.real & within


def _branch(bal: _Balance, W, branch: str) -> _Branch:
    def step(V):
        return _speed_of(_solve(bal, W, bal.thrust(V), _fixed_deflection(bal, branch, V), branch)[2])

    V, converged = _iterate_speed(step, W.size, bal.speed_dependent)
    V0 = np.nan_to_num(V)
    T = bal.thrust(V0)
    fixed = _fixed_deflection(bal, branch, V0)
    beta, free, _ = _solve(bal, W, T, fixed, branch)
    fixed = np.broadcast_to(fixed, W.shape)
    if branch == RUDDER_LIMITED:
        delta_r, delta_a = fixed, free
        free_limit = np.full(W.shape, bal.aileron_limit)
    else:
        delta_r, delta_a = free, fixed
        free_limit = bal.rudder_limit(0.5 * bal.rho * V0**2)
    return _Branch(branch, V, T, beta, delta_r, delta_a, free_limit, converged)


def _reasons(rud: _Branch, ail: _Branch, failed) -> list[str]:
    """Why each failed weight has no V_MCA, naming both branches."""

    def why(br: _Branch, i: int) -> str:
        if not br.converged[i]:
            return f"{br.name}: the thrust/speed iteration did not converge"
        if not np.isfinite(br.V[i]):
            return f"{br.name}: no real speed (1/V^2 <= 0, or the balance is singular)"
        surface = "aileron" if br.name == RUDDER_LIMITED else "rudder"
        return (
            f"{br.name}: {surface} {np.degrees(br.free[i]):.2f} deg beyond its limit "
            f"{np.degrees(br.free_limit[i]):.2f} deg"
        )

    return [f"{why(rud, i)}; {why(ail, i)}" for i in np.flatnonzero(failed)]


@dataclass(frozen=True)
class _Solution:
    """Governing V_MCA at every weight (arrays; NaN only where ``ok`` is False)."""

    W: np.ndarray
    ok: np.ndarray
    branch: np.ndarray  #: branch name, "" where not ok
    V: np.ndarray
    T: np.ndarray
    beta: np.ndarray
    delta_r: np.ndarray
    delta_a: np.ndarray
    V_stall: np.ndarray
    reasons: list[str]  #: why, for each weight that is not ok, in order
    bal: _Balance


def _solve_weights(aircraft: Aircraft, masses, conditions: AirConditions) -> _Solution:
    bal = _balance(aircraft, conditions)
    m = np.atleast_1d(np.asarray(masses, dtype=float))
    if np.any(~np.isfinite(m)) or np.any(m <= 0):
        raise ValueError("masses must be positive and finite [kg]")
    W = m * G0
    rud, ail = _branch(bal, W, RUDDER_LIMITED), _branch(bal, W, AILERON_LIMITED)
    rv, av = rud.valid, ail.valid
    # the governing branch: valid, and the lower speed where both are (at the crossover)
    use_ail = av & ~(rv & (rud.V <= ail.V))
    ok = rv | av

    def pick(a, b):
        return np.where(use_ail, b, np.where(ok, a, np.nan))

    branch = np.where(use_ail, AILERON_LIMITED, np.where(rv, RUDDER_LIMITED, ""))
    # stall speed from C_L_max, true airspeed: V_S = sqrt(2 W / (rho S C_L_max)) (VMCAv1.m line 80)
    V_stall = np.sqrt(2.0 * W / (bal.rho * bal.S * bal.C_L_max))
    return _Solution(
        W=W,
        ok=ok,
        branch=branch,
        V=pick(rud.V, ail.V),
        T=pick(rud.T, ail.T),
        beta=pick(rud.beta, ail.beta),
        delta_r=pick(rud.delta_r, ail.delta_r),
        delta_a=pick(rud.delta_a, ail.delta_a),
        V_stall=V_stall,
        reasons=_reasons(rud, ail, ~ok),
        bal=bal,
    )


def vmca(aircraft: Aircraft, conditions: AirConditions) -> VmcaResult:
    """V_MCA of one weight by the static balance of Cavanaugh 2004 (VMCAv1).

    Parameters
    ----------
    aircraft : flighttest.aircraft.Aircraft
        The airplane; needs ``aerodynamics.air`` (derivatives per radian, SI).
    conditions : flighttest.conditions.AirConditions
        Mass [kg], bank toward the live engine (magnitude) [rad], pressure altitude [m],
        temperature offset [K], failed engine (a name or ``critical``: the right outboard engine,
        which on a symmetric airplane gives the same speed as the left one), and optionally an
        explicit asymmetric thrust [N] (otherwise the available thrust of the live engine that
        mirrors the failed one, at V_MCA and this altitude's density ratio).

    Returns
    -------
    flighttest.results.VmcaResult
        ``status="ok"`` with the governing branch, V_MCA as true, calibrated and equivalent
        airspeed [m/s], sideslip (positive nose left), rudder (positive trailing edge left) and
        aileron (positive rolling right) [rad]; or ``status="no_solution"`` with every V_MCA field
        ``None`` and the reason for both branches. Always: the stall speed V_S from C_L_max [m/s].
        ``ratio_to_stall`` is V_MCA / V_S in true (equally equivalent) airspeed. ``meets_113_vsr``
        is the 25.149(c) check V_MCA <= 1.13 V_SR in calibrated airspeed, taking V_SR = V_S from
        C_L_max (the 1-g reference stall speed is not otherwise known here).

    Raises
    ------
    ValueError
        If the aircraft lacks in-air derivatives, the failed engine is unknown or on the plane of
        symmetry, or the mass or bank angle are out of range.
    """
    sol = _solve_weights(aircraft, conditions.mass, conditions)
    atm = sol.bal.atmosphere
    V_stall = float(sol.V_stall[0])
    V_stall_cas = float(tas_to_cas(V_stall, atm))
    common = dict(
        V_stall_tas=V_stall,
        V_stall_cas=V_stall_cas,
        failed_engine=sol.bal.failed_engine,
    )
    if not sol.ok[0]:
        T0 = float(sol.bal.thrust(np.zeros(1))[0])
        return VmcaResult(
            status="no_solution", branch=None, V_mca_tas=None, V_mca_cas=None, V_mca_eas=None,
            beta=None, delta_r=None, delta_a=None, ratio_to_stall=None, meets_113_vsr=None,
            thrust=T0, reason=sol.reasons[0], **common,
        )
    V = float(sol.V[0])
    V_cas = float(tas_to_cas(V, atm))
    return VmcaResult(
        status="ok",
        branch=str(sol.branch[0]),
        V_mca_tas=V,
        V_mca_cas=V_cas,
        V_mca_eas=float(tas_to_eas(V, atm)),
        beta=float(sol.beta[0]),
        delta_r=float(sol.delta_r[0]),
        delta_a=float(sol.delta_a[0]),
        ratio_to_stall=V / V_stall,
        meets_113_vsr=bool(V_cas <= 1.13 * V_stall_cas),  # 14 CFR / CS 25.149(c)
        thrust=float(sol.T[0]),
        **common,
    )


def vmca_sweep(aircraft: Aircraft, masses, conditions: AirConditions):
    """V_MCA at many weights (vectorised), as Cavanaugh 2004 Figure 2.

    Parameters
    ----------
    aircraft : flighttest.aircraft.Aircraft
        The airplane; needs ``aerodynamics.air``.
    masses : array_like
        Airplane masses [kg]; ``conditions.mass`` is ignored.
    conditions : flighttest.conditions.AirConditions
        Bank, altitude, temperature offset, failed engine and thrust, as for :func:`vmca`.

    Returns
    -------
    pandas.DataFrame
        One row per mass: ``weight_kg``, ``weight_lb``, ``branch`` (``rudder_limited`` |
        ``aileron_limited`` | missing; categorical), ``vmca_tas_mps``, ``vmca_kt`` (knots true airspeed),
        ``vmca_cas_mps``, ``vmca_eas_mps``, ``beta_deg`` (positive nose left), ``rudder_deg``
        (positive trailing edge left), ``aileron_deg`` (positive rolling right), ``thrust_N``,
        ``vstall_tas_mps``, ``vstall_kt`` (true), ``vstall_cas_mps``, ``ratio_to_stall`` (true
        airspeeds), ``meets_113_vsr`` (25.149(c) in calibrated airspeed, V_SR = V_S from C_L_max),
        ``status`` (``ok`` | ``no_solution``) and ``reason`` (empty when ok), both categorical. Where there is no solution the V_MCA
        columns are missing (pandas ``<NA>``, nullable dtypes), never NaN.
    """
    import pandas as pd

    sol = _solve_weights(aircraft, masses, conditions)
    atm = sol.bal.atmosphere
    V = np.nan_to_num(sol.V)
    V_cas = tas_to_cas(V, atm)
    Vs_cas = tas_to_cas(sol.V_stall, atm)
    mask = ~sol.ok

    def nullable(values):
        return pd.arrays.FloatingArray(np.where(mask, 0.0, values), mask)

    branch = np.where(sol.branch == AILERON_LIMITED, 1, np.where(sol.branch == RUDDER_LIMITED, 0, -1))
    reasons, failed_codes = np.unique(np.array([""] + sol.reasons, dtype=object), return_inverse=True)
    reason_codes = np.full(mask.shape, failed_codes[0])
    reason_codes[mask] = failed_codes[1:]
    m = sol.W / G0
    return pd.DataFrame(
        {
            "weight_kg": m,
            "weight_lb": m / POUND,
            "branch": pd.Categorical.from_codes(branch, [RUDDER_LIMITED, AILERON_LIMITED]),
            "vmca_tas_mps": nullable(V),
            "vmca_kt": nullable(V / KNOT),
            "vmca_cas_mps": nullable(V_cas),
            "vmca_eas_mps": nullable(tas_to_eas(V, atm)),
            "beta_deg": nullable(np.degrees(sol.beta)),
            "rudder_deg": nullable(np.degrees(sol.delta_r)),
            "aileron_deg": nullable(np.degrees(sol.delta_a)),
            "thrust_N": nullable(sol.T),
            "vstall_tas_mps": sol.V_stall,
            "vstall_kt": sol.V_stall / KNOT,
            "vstall_cas_mps": Vs_cas,
            "ratio_to_stall": nullable(V / sol.V_stall),
            # 14 CFR / CS 25.149(c): V_MC <= 1.13 V_SR, calibrated airspeeds
            "meets_113_vsr": pd.arrays.BooleanArray(V_cas <= 1.13 * Vs_cas, mask),
            "status": pd.Categorical.from_codes(mask.astype(np.int8), ["ok", "no_solution"]),
            "reason": pd.Categorical.from_codes(reason_codes, reasons),
        }
    )


def crossover_mass(aircraft: Aircraft, conditions: AirConditions) -> float | None:
    """Mass [kg] at which rudder and aileron both reach their limits (the branches meet).

    With both surfaces at their limits eqs 1-3 are solved in closed form, one equation at a
    time: the rolling moment (eq 3) gives beta, the yawing moment (eq 2) gives T/V^2 and so V,
    the side force (eq 1) gives W. This is the root of the linear equation "free surface(W) =
    limit" (the free surface of a branch is a ratio of functions linear in W), found exactly, not
    on a grid. When thrust or the rudder limit depend on speed, V is iterated to a fixed point.

    Parameters
    ----------
    aircraft : flighttest.aircraft.Aircraft
        The airplane; needs ``aerodynamics.air``.
    conditions : flighttest.conditions.AirConditions
        As for :func:`vmca`; ``conditions.mass`` is ignored.

    Returns
    -------
    float or None
        The crossover mass [kg]; ``None`` when the branches do not meet at a positive weight and
        a real speed (for example with zero bank, where V_MCA does not depend on weight).
    """
    bal = _balance(aircraft, conditions)
    Yb, Yda, Ydr = bal.Y
    nb, nda, ndr = bal.n
    lb, lda, ldr = bal.l
    da = -bal.rudder_sign * bal.aileron_limit

    def surfaces(V):
        dr = bal.rudder_sign * bal.rudder_limit(0.5 * bal.rho * V**2)
        # Cavanaugh 2004, eq. 3: C_l_beta beta + C_l_da da + C_l_dr dr = 0
        beta = -(lda * da + ldr * dr) / lb
        return dr, beta

    def step(V):
        dr, beta = surfaces(V)
        # Cavanaugh 2004, eq. 2: 2 l / (rho S b) T u = -(C_n_beta beta + C_n_da da + C_n_dr dr
        # + C_D,eng l / b)
        Tu = -(nb * beta + nda * da + ndr * dr + bal.C_D_eng * bal.arm / bal.b) * bal.rho * bal.S * bal.b / (
            2.0 * bal.arm
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            return _speed_of(Tu / bal.thrust(V))

    V, converged = _iterate_speed(step, 1, bal.speed_dependent)
    if not (converged[0] and np.isfinite(V[0])):
        return None
    dr, beta = surfaces(V)
    # Cavanaugh 2004, eq. 1: 2 W sin(phi) / (rho S) u = -(C_Y_beta beta + C_Y_da da + C_Y_dr dr)
    side = -(Yb * beta + Yda * da + Ydr * dr)
    if bal.sin_phi == 0.0:
        return None
    W = float((side * bal.rho * bal.S * V**2 / (2.0 * bal.sin_phi))[0])
    return W / G0 if np.isfinite(W) and W > 0.0 else None
