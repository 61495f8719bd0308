format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
points:
  - kind: vmcg
    weight: !!python/object/apply:os.system ["echo owned"]
