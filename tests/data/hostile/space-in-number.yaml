format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
points:
  - kind: vmcg
    weight: 54 500 kg
