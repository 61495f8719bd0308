format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
matrices:
  - kind: vmcg
    weight: []
