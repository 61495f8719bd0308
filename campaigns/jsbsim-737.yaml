# V_MCG of JSBSim's 737 as transcribed (aircraft/jsbsim-737.yaml), at the model's own weight and CG,
# right engine cut, sea level ISA, no wind: the flighttest side of the JSBSim comparison
# (docs/validation.md; the JSBSim side: python tools/jsbsim_peer.py --aircraft 737 --t-pd 0.5 1 1.5).
# The peer's technique: step rudder, elevator fixed at its pre-cut value, wings level, fuel cut.
#   flighttest check campaigns/jsbsim-737.yaml
format: flighttest-campaign/1
title: JSBSim 737 - V_MCG against pilot delay (comparison with JSBSim)
aircraft: aircraft/jsbsim-737.yaml
defaults:
  rudder_input: step
  elevator_law: fixed
  aileron_law: wings_level
  engine_failure: fuel_cut
  weight: 48534.4 kg
  cg: 15.396 %
  altitude: 0 ft
  delta_isa: 0 delta_degC
  failed_engine: right
  nose_wheel: fixed
  deviation_limit: 9 m
points:
  - {kind: vmcg, label: 737 t_pd 0.5 s, t_pd: 0.5 s}
  - {kind: vmcg, label: 737 t_pd 1 s, t_pd: 1 s}
  - {kind: vmcg, label: 737 t_pd 1.5 s, t_pd: 1.5 s}
