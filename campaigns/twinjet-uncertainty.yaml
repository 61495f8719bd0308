# How sure is the example twin's predicted V_MCG? 400 Monte Carlo samples of the baseline point
# (65 t, CG 25 % MAC, sea level ISA, right engine cut, flaps 5) with the pilot delay, the failed
# engine's spool-down, the rudder lag, the runway's side-force factor, the crosswind and the thrust
# of the live engine uncertain; and the one-at-a-time sensitivity of each at its bounds. The P95 is
# the V_MCG a build-up should approach from above with margin (docs/uncertainty.md).
format: flighttest-campaign/1
title: Example twin jet - uncertainty of the predicted V_MCG
aircraft: aircraft/twinjet-example.yaml

defaults:
  weight: 65 t
  cg: 25 %
  failed_engine: right

points:
  - {kind: vmcg, label: baseline t_pd 1 s, t_pd: 1 s}

uncertainty:
  samples: 400
  seed: 2026
  inputs:
    t_pd: {distribution: normal, mean: 1 s, sd: 0.15 s, low: 0.6 s, high: 1.4 s}
    spool_down_time_constant: {distribution: triangular, low: 0.45 s, mode: 0.6 s, high: 0.9 s}
    rudder_time_constant: {distribution: uniform, low: 0.08 s, high: 0.2 s}
    runway_friction_factor: {distribution: uniform, low: 0.8, high: 1.0}
    crosswind: {distribution: normal, mean: 0 kt, sd: 3 kt, low: -8 kt, high: 8 kt}
    thrust_scale: {distribution: uniform, low: 1.0, high: 1.03}
