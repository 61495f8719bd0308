# V_MCG planning of the example twin jet (campaigns/aircraft/twinjet-example.yaml) with every
# setting of the file formats: both takeoff configurations, the flat-rated thrust table (altitude
# and OAT), the V_R schedule, the pilot technique (step or ramp rudder, the elevator and aileron
# laws), the engine-failure mode (fuel cut or throttle chop to idle), a production-maximum engine,
# a slower spool-down, a slower rudder, a wet runway, a crosswind from the failed engine's side and
# the three balance variants. Each matrix changes one thing from the baseline, so the report reads
# as a sensitivity study; the README's validation section lists the trends the tests check.
format: flighttest-campaign/1
title: Example twin jet - V_MCG build-up planning
description: >
  Baseline 65 t, CG 25 % MAC, sea level ISA, t_pd 1 s, right engine cut, flaps 5; one setting
  changed at a time.
aircraft: aircraft/twinjet-example.yaml

defaults:
  weight: 65 t
  cg: 25 %
  t_pd: 1 s
  failed_engine: right

points:
  - {kind: vmcg, label: baseline}
  - {kind: vmcg, label: flaps 15, configuration: flaps_15}
  - {kind: vmcg, label: ramp rudder 60 deg/s, rudder_input: ramp}
  - {kind: vmcg, label: ramp rudder 1 rad/s, rudder_input: ramp, rudder_rate: 1 rad/s}
  - {kind: vmcg, label: elevator fixed, elevator_law: fixed}
  - {kind: vmcg, label: forward stick, elevator_law: forward_stick}
  - {kind: vmcg, label: aileron neutral, aileron_law: neutral}
  - {kind: vmcg, label: throttle chop to idle, engine_failure: idle}
  - {kind: vmcg, label: production-maximum engine +3 %, thrust_scale: 1.03}
  - {kind: vmcg, label: spool-down 1.0 s, spool_down_time_constant: 1.0 s}
  - {kind: vmcg, label: rudder lag 0.25 s, rudder_time_constant: 0.25 s}
  - {kind: vmcg, label: wet runway (side force x 0.6), runway_friction_factor: 0.6}
  - {kind: vmcg, label: 10 kt crosswind from the right, wind_speed: 10 kt, wind_from: 90 deg}
  - {kind: vmcg, label: ground-run path-axis balance, balance_method: path_axis}
  - {kind: vmcg, label: V_R 135 kt, rotation_speed: 135 kt}

matrices:
  - kind: vmcg
    label: flat rating
    configuration: [flaps_5, flaps_15]
    altitude: ["0 ft", "4000 ft", "8000 ft"]
    temperature: ["-10 degC", "14 degC", "30 degC", "40 degC"]
