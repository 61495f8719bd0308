# Hostile corpus (issue 23): a point written as text (pydantic's own words: Input should be a valid dictionary or instance of PointSpec)
format: flighttest-campaign/1
title: hostile input
aircraft: ../../../campaigns/aircraft/twinjet-example.yaml
defaults: {weight: 60 t, cg: 25 %, t_pd: 1 s, failed_engine: right}
points:
  - vmcg
