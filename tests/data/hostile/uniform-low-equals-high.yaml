# Hostile corpus (issue 23): a uniform uncertain input with low equal to high (was drawn as a constant)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: 10
  seed: 1
  inputs:
    t_pd: {distribution: uniform, low: 1 s, high: 1000 ms}
