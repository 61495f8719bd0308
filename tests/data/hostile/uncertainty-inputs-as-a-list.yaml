# Hostile corpus (issue 23): uncertainty inputs written as a list (pydantic's own words: Input should be a valid dictionary)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
uncertainty:
  samples: 5
  seed: 1
  inputs: [t_pd]
