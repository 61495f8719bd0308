# Hostile corpus (issue 23): a valid campaign on an aircraft file that is a list
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/file-is-a-list.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
