# A realistic V_MCG build-up matrix: three weights x two CG positions x two pilot delays x two
# runway altitudes = 24 points, critical engine (the search tries both outboard engines),
# nose wheel as in the aircraft file, calm wind, standard day.
#   flighttest check campaigns/demo-matrix.yaml
#   flighttest run campaigns/demo-matrix.yaml -o runs/demo
format: flighttest-campaign/1
title: Demo V_MCG matrix - weight, CG, pilot delay and altitude
aircraft: aircraft/huang2011-4eng.yaml
defaults:
  failed_engine: critical
  delta_isa: 0 delta_degC
  wind_speed: 0 kt
  deviation_limit: 30 ft        # CS/FAR 25.149(e)
matrices:
  - kind: vmcg
    label: demo
    weight: ["44 t", "49 t", "54 t"]   # light weight is usually the worst case
    cg: ["15 %", "30 %"]               # forward and aft limits
    t_pd: [1 s, 1.5 s]
    altitude: [0 ft, 5000 ft]
