# Hostile corpus (issue 13): a valid campaign on an aircraft file with a mistake ({name: left,)
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/duplicate-engine-name.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
