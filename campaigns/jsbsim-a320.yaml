# V_MCG of JSBSim's A320 as transcribed (aircraft/jsbsim-a320.yaml), at the model's own weight and CG,
# right engine cut, sea level ISA, no wind: the flighttest side of the JSBSim comparison
# (docs/validation.md; the JSBSim side: python tools/jsbsim_peer.py --aircraft A320 --t-pd 0.5 1 1.5).
# The peer's technique: step rudder, elevator fixed at its pre-cut value, wings level, fuel cut.
#   flighttest check campaigns/jsbsim-a320.yaml
format: flighttest-campaign/1
title: JSBSim A320 - V_MCG against pilot delay (comparison with JSBSim)
aircraft: aircraft/jsbsim-a320.yaml
defaults:
  rudder_input: step
  elevator_law: fixed
  aileron_law: wings_level
  engine_failure: fuel_cut
  weight: 63956.5 kg
  cg: 15.946 %
  altitude: 0 ft
  delta_isa: 0 delta_degC
  failed_engine: right
  nose_wheel: fixed
  deviation_limit: 9 m
points:
  - {kind: vmcg, label: A320 t_pd 0.5 s, t_pd: 0.5 s}
  - {kind: vmcg, label: A320 t_pd 1 s, t_pd: 1 s}
  - {kind: vmcg, label: A320 t_pd 1.5 s, t_pd: 1.5 s}
