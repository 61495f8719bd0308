# Hostile corpus (issue 23): a valid campaign on an aircraft file with a mistake (nose_wheel: fixd)
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/nose-wheel-misspelt.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
