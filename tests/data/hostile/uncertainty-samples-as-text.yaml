# Hostile corpus (issue 23): uncertainty samples written as a word (pydantic's own words: Input should be a valid integer, unable to parse string)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: many
  seed: 1
  inputs:
    t_pd: {distribution: uniform, low: 0.5 s, high: 1.5 s}
