format: flighttest-campaign/1
title: [unclosed
points:
  - kind: vmcg
