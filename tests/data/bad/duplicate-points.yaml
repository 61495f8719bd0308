format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
defaults:
  weight: 54 t
points:
  - kind: vmcg
    t_pd: 1.5 s
  - kind: vmcg
    t_pd: 1500 ms
