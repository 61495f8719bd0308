# V_MCA of the Boeing 747-100 against weight: the test case of Cavanaugh's VMCAv1 manual (2004),
# right outboard engine failed, 5 deg bank toward the live engine, sea level ISA.
# Below the crossover weight the aileron limits; above it the rudder does.
#   flighttest run campaigns/b747-100-vmca.yaml -o runs/b747-100-vmca
format: flighttest-campaign/1
title: Boeing 747-100 V_MCA against weight (VMCAv1 case)
aircraft: aircraft/b747-100.yaml
defaults:
  altitude: 0 ft
  delta_isa: 0 delta_degC
  failed_engine: right_outboard
  bank: 5 deg                   # toward the live engines (CS/FAR 25.149(b): at most 5 deg)
matrices:
  - kind: vmca
    label: b747
    weight: {start: "440000 lb", stop: "640000 lb", step: "2000 lb"}
