"""An independent peer of flighttest's V_MCG: JSBSim's own engine cut on the ground (issue 12, item 10).

JSBSim (PyPI ``jsbsim``, the ``peer`` extra) flies its shipped transport models with six degrees
of freedom, gear struts on springs and its own engine model. This tool runs the V_MCG test on
such a model with the pilot technique of flighttest (``docs/method.md``, ``docs/validation.md``):

- a stabilised takeoff roll at full throttle on the centreline, runway heading north, sea level
  ISA, no wind, takeoff flaps, no brakes, nose-wheel steering off (``fcs/steer-cmd-norm`` = 0:
  the nose wheel stays along the body axis, flighttest's ``nose_wheel: fixed``);
- at V_EF (CAS) a fuel cut of the critical engine (``propulsion/cutoff_cmd``);
- after t_pd full rudder away from it, through a first-order actuator lag ``rudder_time_constant``
  (JSBSim's FCS moves its surfaces without lag; the lag is applied here on the command so that
  both simulations have the same actuator);
- after t_pd the wings held level by aileron (a stiff proportional-derivative law on bank and roll
  rate: JSBSim has a roll degree of freedom on the struts, flighttest has none and cancels the
  rolling moment exactly);
- the elevator held at its pre-cut value, neutral (the airplane cannot lift off below V_R: at the
  ground attitude its lift is far below its weight, see ``docs/validation.md``);
- the model's yaw damper is taken out of the rudder path (a temporary copy of the model, see
  :func:`model_root`): the test is of the pilot's rudder, as in flighttest.

d_max is the largest lateral deviation of the CG toward the failed engine from the cut to completed
recovery, taken as in flighttest (``docs/method.md``): the path has been parallel once, the failed
engine's thrust has settled and the rudder is within 5 % of its command (three lag time
constants), and neither the path, the yaw rate nor the yaw acceleration points toward the failed
engine; reaching V_R after the path was parallel ends the run. V_MCG is the lowest V_EF whose run
recovers with d_max within the limit, searched like ``flighttest/ground/search.py`` (scan down from
V_R in 2 m/s steps, bisect the lower edge to 0.1 m/s).

Usage::

    python tools/jsbsim_peer.py --aircraft A320 --t-pd 0.5 1 --rotation-speed 72 --sweep 40 50 60

(takeoff flaps per model in ``MODELS``; V_R per model in ``DEFAULT_ROTATION_SPEED``)
"""

from __future__ import annotations

import argparse
import math
import re
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

FT = 0.3048  #: m per ft (exact)
KT = 1852.0 / 3600.0  #: m/s per kt (exact)
LBF = 4.4482216152605  #: N per lbf (exact)

#: The settings of each model: takeoff flap command (normalised), the engine that fails (the right
#: one; both sides are symmetric), and the JSBSim file. Weight and CG are the model's as loaded
#: (empty weight, point masses, fuel contents of its file).
MODELS = {
    "A320": {"flap_cmd": 0.25, "failed_engine": 1},  # 10 deg: CONF 1+F of the <traverse> detents
    "787-8": {"flap_cmd": 0.1667, "failed_engine": 1},  # 5 deg of its 0-30 deg detents
    "737": {"flap_cmd": 0.375, "failed_engine": 1},  # flaps 5: the fourth of its eight detents
}

_ROOTS: dict[str, Path] = {}


def model_root(model: str) -> Path:
    """A JSBSim root holding ``model`` with its yaw damper taken out of the rudder path.

    The model's ``<summer name="Rudder Sum">`` adds the pilot's rudder and the yaw damper's outputs;
    the copy keeps only the inputs that do not name ``yaw-damper``. Engines and systems are the
    package's (symbolic links). Built once per process in a temporary directory.
    """
    if model in _ROOTS:
        return _ROOTS[model]
    import jsbsim

    src = Path(jsbsim.get_default_root_dir())
    root = Path(tempfile.mkdtemp(prefix=f"jsbsim-peer-{model}-"))
    for name in ("engine", "systems"):
        if (src / name).exists():
            (root / name).symlink_to(src / name)
    (root / "aircraft" / model).mkdir(parents=True)
    xml = (src / "aircraft" / model / f"{model}.xml").read_text()

    def strip(match: re.Match) -> str:
        return re.sub(r"\s*<input>\s*-?fcs/yaw-damper[^<]*</input>", "", match.group(0))

    patched, n = re.subn(r'<summer name="Rudder Sum">.*?</summer>', strip, xml, flags=re.S)
    if n != 1:
        raise SystemExit(f"{model}: no single <summer name=\"Rudder Sum\"> to take the yaw damper out of")
    (root / "aircraft" / model / f"{model}.xml").write_text(patched)
    for extra in (src / "aircraft" / model).iterdir():
        if extra.name != f"{model}.xml":
            target = root / "aircraft" / model / extra.name
            target.symlink_to(extra)
    _ROOTS[model] = root
    return root


@dataclass(frozen=True)
class PeerSetup:
    """One V_MCG test point on a JSBSim model (SI; speeds CAS)."""

    model: str = "A320"
    t_pd: float = 1.0  #: pilot delay after the cut [s]
    rotation_speed: float = 72.0  #: V_R [m/s]: the run ends there (no rotation)
    rudder_time_constant: float = 0.1  #: first-order rudder lag [s], applied on the command
    deviation_limit: float = 9.0  #: d_max criterion [m] (HUANG 2011; 30 ft = 9.144 m in 25.149(e))
    dt: float = 1.0 / 120.0  #: JSBSim step [s]
    run_up: float = 3.0  #: the roll starts this much below V_EF and accelerates to it [m/s]
    max_time: float = 25.0  #: longest run after the cut [s]
    settings: dict = field(default_factory=dict)  #: overrides of MODELS[model]

    def model_settings(self) -> dict:
        return {**MODELS[self.model], **self.settings}


@dataclass
class PeerRun:
    """Outcome of one engine cut: ``recovered`` / ``deviated`` / ``not_parallel``."""

    V_ef: float  #: engine-failure speed, CAS [m/s]
    outcome: str
    d_max: float  #: largest deviation toward the failed engine until recovery [m]
    t_parallel: float | None  #: first return to parallel after the cut [s]
    t_recovered: float | None  #: completed recovery [s]
    nose_load_fraction: float  #: nose-gear load / load on all wheels at the cut [-]

    @property
    def passes(self) -> bool:
        return self.outcome == "recovered"


def new_fdm(setup: PeerSetup, V_start: float):
    """A JSBSim instance on the runway centreline at ``V_start`` CAS [m/s], full throttle, trimmed on its gear."""
    import jsbsim

    s = setup.model_settings()
    fdm = jsbsim.FGFDMExec(str(model_root(setup.model)))
    fdm.set_debug_level(0)
    fdm.load_model(setup.model)
    fdm.set_dt(setup.dt)
    fdm["ic/lat-geod-deg"] = 0.0
    fdm["ic/long-gc-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm["ic/h-agl-ft"] = 20.0
    fdm["ic/vc-kts"] = V_start / KT
    fdm["fcs/flap-cmd-norm"] = s["flap_cmd"]
    fdm["gear/gear-cmd-norm"] = 1.0
    fdm["propulsion/set-running"] = -1
    for i in range(_engine_count(fdm)):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = 1.0
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 2  # ground trim: struts compressed, wings and pitch settled
    for name in ("fcs/steer-cmd-norm", "fcs/elevator-cmd-norm", "fcs/pitch-trim-cmd-norm",
                 "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm", "fcs/left-brake-cmd-norm",
                 "fcs/right-brake-cmd-norm", "fcs/center-brake-cmd-norm"):
        fdm[name] = 0.0
    return fdm


def _engine_count(fdm) -> int:
    return fdm.get_propulsion().get_num_engines()


def model_xml(model: str) -> Path:
    """The package's (unpatched) model file ``aircraft/<model>/<model>.xml``."""
    import jsbsim

    return Path(jsbsim.get_default_root_dir()) / "aircraft" / model / f"{model}.xml"


def bogeys(model: str) -> list[dict]:
    """The wheels of the model file: its BOGEY contacts within 2 ft of the lowest, in file order.

    JSBSim numbers BOGEY contacts ``gear/unit[i]`` in file order; the A320 declares its tail,
    engine and wing-tip bumpers as BOGEYs too, higher up, hence the height rule.

    Each: ``name``, ``x``, ``y``, ``z`` [in, structural frame: x aft, y right, z up],
    ``static_friction`` (FGLGear's Pacejka peak), ``spring`` [lbf/ft].
    """
    import xml.etree.ElementTree as ET

    units = {"LBS/FT": 1.0, "LBS/IN": 12.0, "N/M": 1.0 / LBF * FT}
    out = []
    for c in ET.parse(model_xml(model)).getroot().find("ground_reactions").findall("contact"):
        if c.get("type") != "BOGEY":
            continue
        loc = c.find("location")
        to_in = {"IN": 1.0, "FT": 12.0, "M": 1.0 / 0.0254}[loc.get("unit", "IN")]
        spring = c.find("spring_coeff")
        out.append({"name": c.get("name"), **{a: float(loc.find(a).text) * to_in for a in "xyz"},
                    "static_friction": float(c.find("static_friction").text),
                    "spring": float(spring.text) * units[spring.get("unit", "LBS/FT")], "unit": len(out)})
    lowest = min(g["z"] for g in out)
    return [g for g in out if g["z"] < lowest + 24.0]


def nose_load_fraction(fdm, model: str) -> float:
    """Nose-gear load over the load on all wheels [-], from the strut spring forces (steady roll)."""
    wheels = bogeys(model)
    loads = [fdm[f"gear/unit[{g['unit']}]/compression-ft"] * g["spring"] for g in wheels]
    nose = [f for f, g in zip(loads, wheels) if g["x"] == min(b["x"] for b in wheels)]
    return sum(nose) / sum(loads) if sum(loads) > 0 else 0.0


def run_cut(setup: PeerSetup, V_ef: float) -> PeerRun:
    """One engine cut at ``V_ef`` CAS [m/s] with the pilot technique of the module docstring."""
    s = setup.model_settings()
    failed = s["failed_engine"]
    fdm = new_fdm(setup, max(V_ef - setup.run_up, 5.0))
    side = 1.0 if fdm[f"propulsion/engine[{failed}]/y-position"] > 0 else -1.0  # +1: right engine fails
    while fdm["velocities/vc-kts"] * KT < V_ef:
        fdm.run()
    nose_fraction = nose_load_fraction(fdm, setup.model)
    thrust_cut = fdm[f"propulsion/engine[{failed}]/thrust-lbs"] * LBF
    fdm["propulsion/active_engine"] = failed
    fdm["propulsion/cutoff_cmd"] = 1
    fdm["propulsion/active_engine"] = -1
    rudder = 0.0
    lag = 1.0 - math.exp(-setup.dt / setup.rudder_time_constant)
    y = d_max = 0.0
    t = 0.0
    t_parallel = None
    thrust_prev, r_prev = None, 0.0
    settle_time = setup.t_pd + 3.0 * setup.rudder_time_constant
    V_R = setup.rotation_speed
    while t < setup.max_time:
        reacted = t >= setup.t_pd - 1e-9
        if reacted:
            rudder += (side * 1.0 - rudder) * lag
            phi, p = fdm["attitude/phi-rad"], fdm["velocities/p-rad_sec"]
            fdm["fcs/aileron-cmd-norm"] = max(-1.0, min(1.0, -(20.0 * phi + 4.0 * p)))
        fdm["fcs/rudder-cmd-norm"] = rudder
        fdm.run()
        t += setup.dt
        v_lat = side * fdm["velocities/v-east-fps"] * FT
        y += v_lat * setup.dt
        d_max = max(d_max, y)
        r = side * fdm["velocities/r-rad_sec"]
        r_dot = (r - r_prev) / setup.dt
        r_prev = r
        thrust = fdm[f"propulsion/engine[{failed}]/thrust-lbs"] * LBF
        # settled: the failed engine's thrust changes by less than 1 % of its pre-cut value per second
        settled = thrust_prev is not None and abs(thrust - thrust_prev) / setup.dt < 0.01 * thrust_cut
        thrust_prev = thrust
        if t_parallel is None and t > 0.1 and v_lat <= 0.0:
            t_parallel = t
        if d_max > 2.0 * setup.deviation_limit:
            return PeerRun(V_ef, "deviated", d_max, t_parallel, None, nose_fraction)
        if (t_parallel is not None and t >= settle_time and settled and v_lat <= 0.0 and r <= 0.0
                and r_dot <= 0.0):
            outcome = "recovered" if d_max <= setup.deviation_limit else "deviated"
            return PeerRun(V_ef, outcome, d_max, t_parallel, t, nose_fraction)
        if fdm["velocities/vc-kts"] * KT >= V_R:
            if t_parallel is None:
                return PeerRun(V_ef, "not_parallel", d_max, None, None, nose_fraction)
            outcome = "recovered" if d_max <= setup.deviation_limit else "deviated"
            return PeerRun(V_ef, outcome, d_max, t_parallel, t, nose_fraction)
    raise RuntimeError(f"{setup.model} V_EF {V_ef:.2f} m/s: no outcome within {setup.max_time} s")


@dataclass
class PeerVmcg:
    """V_MCG of one setup (``None`` when no speed below V_R demonstrates control) and every run."""

    V_mcg: float | None
    d_max: float | None  #: d_max of the run at V_mcg [m]
    runs: list[PeerRun]


def find_vmcg(setup: PeerSetup, *, tolerance: float = 0.1, scan_step: float = 2.0, V_min: float = 10.0) -> PeerVmcg:
    """V_MCG [m/s CAS] searched as flighttest/ground/search.py: scan down from V_R, bisect the lower edge."""
    runs: list[PeerRun] = []

    def cut(V: float) -> PeerRun:
        runs.append(run_cut(setup, V))
        return runs[-1]

    V_R = setup.rotation_speed
    lowest_pass = lower_fail = None
    V_above = V_R
    for k in range(1, int((V_R - V_min) / scan_step) + 1):
        run = cut(round(V_R - k * scan_step, 6))
        if run.passes:
            lowest_pass = run
        elif run.outcome == "not_parallel" and lowest_pass is None:
            V_above = run.V_ef
        else:
            lower_fail = run
            break
    if lowest_pass is None and lower_fail is not None:  # a narrow window at the parallel boundary
        lo, hi = lower_fail.V_ef, V_above
        while hi - lo > tolerance and lowest_pass is None:
            run = cut(0.5 * (lo + hi))
            if run.passes:
                lowest_pass = run
            elif run.outcome == "not_parallel":
                hi = run.V_ef
            else:
                lo = run.V_ef
    if lowest_pass is None:
        return PeerVmcg(None, None, runs)
    lo = lower_fail.V_ef if lower_fail else lowest_pass.V_ef
    while lowest_pass.V_ef - lo > tolerance:
        run = cut(0.5 * (lo + lowest_pass.V_ef))
        if run.passes:
            lowest_pass = run
        else:
            lo = run.V_ef
    return PeerVmcg(lowest_pass.V_ef, lowest_pass.d_max, runs)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--aircraft", default="A320", choices=sorted(MODELS), help="JSBSim model")
    parser.add_argument("--t-pd", type=float, nargs="+", default=[1.0], help="pilot delays [s]")
    parser.add_argument("--rotation-speed", type=float, default=None, help="V_R, CAS [m/s] (default: the model's)")
    parser.add_argument("--rudder-time-constant", type=float, default=0.1, help="rudder lag [s]")
    parser.add_argument("--deviation-limit", type=float, default=9.0, help="d_max criterion [m]")
    parser.add_argument("--sweep", type=float, nargs="*", default=[], help="also print d_max at these V_EF [m/s CAS]")
    args = parser.parse_args(argv)
    try:
        import jsbsim  # noqa: F401
    except ImportError:
        print("jsbsim is not installed: pip install 'flighttest[peer]'", file=sys.stderr)
        return 2
    V_R = args.rotation_speed or DEFAULT_ROTATION_SPEED[args.aircraft]
    for t_pd in args.t_pd:
        setup = PeerSetup(args.aircraft, t_pd=t_pd, rotation_speed=V_R, rudder_time_constant=args.rudder_time_constant,
                          deviation_limit=args.deviation_limit)
        res = find_vmcg(setup)
        vm = "none below V_R" if res.V_mcg is None else f"{res.V_mcg:.2f} m/s ({res.V_mcg / KT:.1f} kt CAS)"
        print(f"{args.aircraft} t_pd {t_pd:g} s  V_R {V_R:g} m/s  V_MCG {vm}  d_max {res.d_max or float('nan'):.2f} m"
              f"  ({len(res.runs)} runs)")
        for V in args.sweep:
            run = run_cut(setup, V)
            print(f"  V_EF {V:6.2f} m/s  d_max {run.d_max:6.2f} m  {run.outcome}")
    return 0


#: V_R [m/s CAS] of each comparison (the JSBSim models have none; the same in the aircraft files)
DEFAULT_ROTATION_SPEED = {"A320": 72.0, "787-8": 80.0, "737": 75.0}

if __name__ == "__main__":
    sys.exit(main())
