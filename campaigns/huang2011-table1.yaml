# HUANG, WANG and JIA (2011), Table 1: V_MCG of the example four-engine turboprop for four pilot
# delays, right outboard engine failed, sea level ISA, nose wheel fixed along the body axis.
# Each point carries the paper's numbers as its reference; the report shows them beside ours. They
# are calibration targets (role: calibration): tools/calibrate_huang2011.py fits the example
# aircraft's unpublished data to them, so the agreement is a fit residual, not a validation.
#   flighttest check campaigns/huang2011-table1.yaml
#   flighttest run campaigns/huang2011-table1.yaml -o runs/huang2011-table1
format: flighttest-campaign/1
title: HUANG 2011 Table 1 - V_MCG against pilot delay
description: >
  Reproduction of Table 1 of Huang, Wang and Jia, "A Method to Calculate the Aircraft Ground
  Minimum Control Speed Based on Mathematical Simulation", Procedia Engineering (ISAA 2011).
aircraft: aircraft/huang2011-4eng.yaml
defaults:
  weight: 54 t                  # the paper's takeoff mass (the aircraft's reference mass)
  cg: 25 %                      # the aircraft's reference CG
  altitude: 0 ft
  delta_isa: 0 delta_degC
  failed_engine: right_outboard
  nose_wheel: fixed             # HUANG 2011, step 2: delta_n = 0
  deviation_limit: 9 m          # the paper's limit (25.149(e) says 30 ft = 9.144 m)
points:
  - kind: vmcg
    label: table1 t_pd 1 s
    t_pd: 1 s
    reference: {source: "HUANG 2011, Table 1", role: calibration, vmcg: 34.0 m/s, vmcg_balance: 42.2 m/s, beta_k_balance: 4.3 deg}
  - kind: vmcg
    label: table1 t_pd 1.5 s
    t_pd: 1.5 s
    reference: {source: "HUANG 2011, Table 1", role: calibration, vmcg: 39.8 m/s, vmcg_balance: 42.2 m/s, beta_k_balance: 4.3 deg}
  - kind: vmcg
    label: table1 t_pd 2 s
    t_pd: 2 s
    reference: {source: "HUANG 2011, Table 1", role: calibration, vmcg: 50.1 m/s, vmcg_balance: 42.2 m/s, beta_k_balance: 4.3 deg}
  - kind: vmcg
    label: table1 t_pd 2.5 s
    t_pd: 2.5 s
    reference: {source: "HUANG 2011, section 7", role: calibration, vmcg: not_demonstrable, vmcg_balance: 42.2 m/s, beta_k_balance: 4.3 deg}
