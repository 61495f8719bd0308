# Hostile corpus (issue 13): a valid campaign on an aircraft file with a mistake (installation_angle: "2 rad")
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/installation-angle-in-rad.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
