# Flight-manual expansion of V_MCG and V_MCA of the example twin jet (aircraft/twinjet-example.yaml):
# flaps 5 at 60 t, over pressure altitude and OAT as the AFM tabulates them. The thrust table covers
# 0-8000 ft and -40..50 degC: the 10000 ft column and the 55 degC row are outside it and stay blank
# (status outside_data in afm.csv), never extrapolated.
#   flighttest check campaigns/twinjet-afm.yaml
#   flighttest run campaigns/twinjet-afm.yaml -o runs/twinjet-afm
format: flighttest-campaign/1
title: Example twin jet - AFM expansion of V_MCG and V_MCA, flaps 5
description: >
  V_MCG (dynamic simulation, CS 25.149(e)) and V_MCA (static balance, CS 25.149(c)) of the example
  twin jet against pressure altitude and outside air temperature, right engine failed, no wind.
aircraft: aircraft/twinjet-example.yaml
rules: cs25
defaults:
  cg: 25 %
  t_pd: 1 s
afm:
  - label: flaps 5, 60 t
    weight: 60 t
    configuration: flaps_5
    failed_engine: right
    pressure_altitude: {start: 0 ft, stop: 10000 ft, step: 2000 ft}
    oat: ["-40 degC", "-20 degC", "0 degC", "10 degC", "20 degC", "30 degC", "40 degC", "50 degC", "55 degC"]
    compute: [vmcg, vmca]
