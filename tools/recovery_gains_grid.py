"""The grid the recovery pilot's default gains were chosen on (``docs/method.md``, "The pilot after the return
to parallel").

For each set of gains (aim time T_a, track time constant T_chi, yaw-rate time constant T_r) given on the
command line as ``T_a,T_chi,T_r`` [s]: over the example airplanes and both JSBSim transports, t_pd 0 to 2 s,
dry and wet (friction factor 0.3) runways, calm air and 25 kt crosswinds from either side, the V_MCG search
and the runs continued to V_R (``end="rotation"``) from V_MCG + 1, 5, 10 and 20 kt. Prints, per set, the runs
that leave the runway, raise, end otherwise than at liftoff or go beyond 9 m on either side of the centerline,
and the worst deviations. ``LAG`` in the environment sets every point's rudder time constant [s].

    python tools/recovery_gains_grid.py 4,0.8,0.5 4,0.7,0.4
    LAG=0.01 python tools/recovery_gains_grid.py 4,0.8,0.5
"""

import math
import os
import sys
import time
from pathlib import Path

from flighttest import GroundConditions, load_aircraft
from flighttest.aircraft.pilot import Pilot
from flighttest.ground import find_vmcg, simulate_engine_failure
from flighttest.units import KNOT

AIRCRAFT = Path(__file__).resolve().parents[1] / "campaigns" / "aircraft"
#: (file, mass [kg] or None for the file's reference mass, CG or None for the file's, failed engine)
CASES = [("huang2011-4eng", 54_000.0, 0.25, "right_outboard"), ("twinjet", 70_000.0, 0.25, "right"),
         ("twinjet-example", 70_000.0, 0.25, "right"), ("jsbsim-a320", None, None, "right"),
         ("jsbsim-737", None, None, "right")]
LIMIT = 9.0  # [m]


def grid(gains: tuple[float, float, float], lag: float | None) -> None:
    aim, track, yaw_rate = gains
    start, bad, worst_failed, worst_live = time.time(), [], (0.0, ""), (0.0, "")
    for name, mass, cg, engine in CASES:
        base = load_aircraft(AIRCRAFT / f"{name}.yaml")
        pilot = (base.pilot or Pilot()).model_copy(update=dict(aim_time=aim, track_time_constant=track,
                                                               yaw_rate_time_constant=yaw_rate))
        aircraft = base.model_copy(update=dict(pilot=pilot))
        for t_pd in (0.0, 0.3, 0.5, 1.0, 1.5, 2.0):
            for runway in (1.0, 0.3):
                for crosswind_kt in (0.0, 25.0, -25.0):
                    point = GroundConditions(
                        mass=mass or aircraft.mass.reference_mass,
                        cg=aircraft.aerodynamics.reference_cg if cg is None else cg, t_pd=t_pd,
                        failed_engine=engine, rudder_time_constant=lag, runway_friction_factor=runway,
                        wind_speed=abs(crosswind_kt) * KNOT, wind_from=math.copysign(0.5 * math.pi, crosswind_kt))
                    tag = f"{name} t_pd {t_pd} s, runway {runway}, crosswind {crosswind_kt:+.0f} kt"
                    result = find_vmcg(aircraft, point, peaks=False)
                    if result.status != "ok":
                        continue
                    for above_kt in (1, 5, 10, 20):
                        s = simulate_engine_failure(aircraft, point, result.V_mcg + above_kt * KNOT, end="rotation",
                                                    keep_history=False).summary
                        where = f"{tag}, V_MCG + {above_kt} kt"
                        worst_failed = max(worst_failed, (s.toward_failed_max, where))
                        worst_live = max(worst_live, (s.toward_live_max, where))
                        if (s.outcome not in ("recovered", "not_parallel") or s.departure or s.ended_by != "liftoff"
                                or max(s.toward_failed_max, s.toward_live_max) > LIMIT):
                            bad.append(f"{where}: {s.outcome}, ended by {s.ended_by} {s.departure}, "
                                       f"{s.toward_failed_max:.2f} m toward the failed engine, "
                                       f"{s.toward_live_max:.2f} m toward the live one")
                        if s.ended_by != "liftoff":
                            break
    print(f"gains {aim}, {track}, {yaw_rate} s: {len(bad)} runs beyond the limit or off the runway; worst "
          f"{worst_failed[0]:.2f} m toward the failed engine ({worst_failed[1]}), {worst_live[0]:.2f} m toward "
          f"the live one ({worst_live[1]}); {time.time() - start:.0f} s")
    for line in bad:
        print("   ", line)


if __name__ == "__main__":
    lag = float(os.environ.get("LAG", "0")) or None
    for arg in sys.argv[1:] or ["4,0.8,0.5"]:
        grid(tuple(float(v) for v in arg.split(",")), lag)
