format: flighttest-campaign/1
title: bad input
points:
  - {kind: vmcg, weight: 54 t}
