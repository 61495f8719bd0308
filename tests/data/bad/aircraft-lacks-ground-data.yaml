format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/b747-100.yaml
points:
  - kind: vmcg
    weight: 600000 lb
