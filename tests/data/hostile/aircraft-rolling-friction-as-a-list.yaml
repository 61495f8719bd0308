# Hostile corpus (issue 23): a valid campaign on an aircraft file with a mistake (rolling_friction: [0.02])
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/rolling-friction-as-a-list.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
