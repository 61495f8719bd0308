# Hostile corpus (issue 23): a negative seed (pydantic's own words: Input should be greater than or equal to 0)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: 5
  seed: -1
  inputs:
    t_pd: {distribution: uniform, low: 0.5 s, high: 1.5 s}
