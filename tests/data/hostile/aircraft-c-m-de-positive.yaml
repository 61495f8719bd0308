# Hostile corpus (issue 13): a valid campaign on an aircraft file with a mistake (C_m_de: "1.4 1/rad")
format: flighttest-campaign/1
title: hostile input
aircraft: aircraft/c-m-de-positive.yaml
points:
  - {kind: vmcg, weight: 70 t, failed_engine: critical}
