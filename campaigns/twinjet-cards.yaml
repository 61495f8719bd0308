# Build-up test cards for the example twin jet (aircraft/twinjet-example.yaml): the light, aft-CG
# V_MCG points of both configurations, right engine fuel cut, 1 s pilot delay, sea level ISA.
#   flighttest run campaigns/twinjet-cards.yaml -o runs/twinjet-cards    (writes cards.pdf too)
#   flighttest cards runs/twinjet-cards                                   (the cards again)
format: flighttest-campaign/1
title: Twin jet - V_MCG build-up cards
description: >
  Build-up engine cuts from the predicted V_MCG + 10 kt down to the predicted V_MCG in 3 kt steps,
  with the predicted deviation, heading and rudder of each cut and the knock-it-off criteria.
aircraft: aircraft/twinjet-example.yaml
defaults:
  weight: 55 t
  cg: 30 %
  t_pd: 1 s
  failed_engine: right
  engine_failure: fuel_cut
  deviation_limit: 30 ft
matrices:
  - kind: vmcg
    configuration: [flaps_5, flaps_15]
cards:
  margin: 10 kt
  step: 3 kt
  resolution: 1 kt
  max_wind: 5 kt
  max_tailwind: 0 kt
  max_crosswind: 5 kt
  runway: "____ (length ____ m, width ____ m, dry, smooth, hard)"
