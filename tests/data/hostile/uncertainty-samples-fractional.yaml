# Hostile corpus (issue 23): a fractional number of samples (pydantic's own words: Input should be a valid integer, got a number with a fractional part)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: 2.5
  seed: 1
  inputs:
    t_pd: {distribution: uniform, low: 0.5 s, high: 1.5 s}
