# Hostile corpus (issue 23): a seed of 'true' (was read as the seed 1) (pydantic's own words: none: accepted)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: 5
  seed: true
  inputs:
    t_pd: {distribution: uniform, low: 0.5 s, high: 1.5 s}
