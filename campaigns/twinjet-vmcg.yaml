# V_MCG of the generic twin jet (aircraft/twinjet.yaml) against the pilot's reaction delay, right
# engine failed, sea level ISA, no wind: the short delays of certification tests (0.4-0.6 s) and
# the longer ones of the analytical tradition. An estimated airplane: no reference values.
#   flighttest check campaigns/twinjet-vmcg.yaml
#   flighttest run campaigns/twinjet-vmcg.yaml -o runs/twinjet-vmcg
format: flighttest-campaign/1
title: Twin jet - V_MCG against pilot delay
description: >
  Ground minimum control speed of a generic A320 / 737-800 class twin jet by the dynamic
  aircraft-pilot simulation, run to completed recovery (CS/FAR 25.149(e)).
aircraft: aircraft/twinjet.yaml
defaults:
  weight: 70 t
  cg: 25 %
  altitude: 0 ft
  delta_isa: 0 delta_degC
  failed_engine: right
  nose_wheel: fixed
  deviation_limit: 30 ft
points:
  - {kind: vmcg, label: twinjet t_pd 0 s, t_pd: 0 s}
  - {kind: vmcg, label: twinjet t_pd 0.5 s, t_pd: 0.5 s}
  - {kind: vmcg, label: twinjet t_pd 1 s, t_pd: 1 s}
  - {kind: vmcg, label: twinjet t_pd 1.5 s, t_pd: 1.5 s}
