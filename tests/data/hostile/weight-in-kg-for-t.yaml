# Hostile corpus (issue 13): a weight of 70 kg on a 70 t airplane (a unit slip)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet.yaml
points:
  - {kind: vmcg, weight: 70 kg, failed_engine: right}
