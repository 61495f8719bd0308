# Hostile corpus (issue 23): defaults written as a list (pydantic's own words: ... instance of Conditions)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: [weight, 60 t]
points:
  - {kind: vmcg}
