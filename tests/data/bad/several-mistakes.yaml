format: flighttest-campaign/1
title: bad input
aircraft: ../../../campaigns/aircraft/huang2011-4eng.yaml
defaults:
  weight: 54 t
  t_pd: 1.5 parsecs
points:
  - kind: vmcg
    cg: 25
  - kind: vmca
    thrust: -5 kN
matrices:
  - kind: vmcg
    altitude: [0 ft, 90000 ft]
