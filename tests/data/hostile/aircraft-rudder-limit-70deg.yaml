# Hostile corpus (issue 13): a valid campaign on an aircraft file with a mistake (rudder_limit: "70 deg")
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/rudder-limit-70deg.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
