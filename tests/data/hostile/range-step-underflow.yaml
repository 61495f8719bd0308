format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
matrices:
  - kind: vmcg
    weight: 54 t
    t_pd: {start: 1 s, stop: 2 s, step: 1e-320 s}
