format: flighttest-campaign/1
title: bad input
aircraft: aircraft/no-such-airplane.yaml
points:
  - {kind: vmcg, weight: 54 t}
