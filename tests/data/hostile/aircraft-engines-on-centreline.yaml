# Hostile corpus (issue 13): a valid campaign on an aircraft file with a mistake (lateral: "0 m")
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/engines-on-centreline.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
