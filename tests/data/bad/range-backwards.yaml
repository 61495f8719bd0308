format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
matrices:
  - kind: vmcg
    weight: 54 t
    t_pd: {start: 2 s, stop: 1 s, step: 0.5 s}
