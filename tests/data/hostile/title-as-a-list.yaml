# Hostile corpus (issue 23): a title written as a list (pydantic's own words: Input should be a valid string)
format: flighttest-campaign/1
title: [V_MCG, twin]
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - {kind: vmcg}
