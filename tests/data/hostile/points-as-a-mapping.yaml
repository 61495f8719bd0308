# Hostile corpus (issue 23): points written as a mapping (pydantic's own words: Input should be a valid list)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points: {kind: vmcg}
