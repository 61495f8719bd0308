format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
points:
  - kind: vmcg
    weight: !!str 54 t
