# JSBSim's 787-8 (PyPI jsbsim 1.3.3, aircraft/787-8/787-8.xml) transcribed for flighttest by
# tools/jsbsim_transcribe.py: do not edit by hand, run the tool again. Each value cites its
# JSBSim element; [run] values are read from JSBSim in the peer's stabilised takeoff roll,
# [aero] values are JSBSim's aero functions evaluated by tools/jsbsim_transcribe.py at 60 m/s CAS, alpha -0.00 deg, fcs/flap-cmd-norm 0.1667, h 4.21 m
# (docs/validation.md). Datum: JSBSim's structural frame (x aft, inches), stations in m.
format: flighttest-aircraft/1
name: JSBSim 787-8 (transcribed)
description: >
  JSBSim 1.3.3's 787-8 model transcribed for the comparison with the JSBSim peer
  (tools/jsbsim_peer.py, tests/validation/test_jsbsim_peer.py). Not data of the real airplane.

mass:
  reference_mass: "190521.2 kg"  # [run] inertia/weight-lbs: <emptywt>, <pointmass>, tank <contents>
  yaw_inertia: "3.2807e+07 kg*m^2"  # [run] inertia/izz-slugs_ft2 (<izz> with point masses and fuel)
  inertia_scaling: constant

geometry:
  wing_area: "325.3277 m^2"  # aircraft/787-8/787-8.xml <metrics><wingarea>
  span: "58.5216 m"  # aircraft/787-8/787-8.xml <metrics><wingspan>
  mac: "11.8689 m"  # aircraft/787-8/787-8.xml <metrics><chord>
  lemac_station: "-2.9672 m"  # aircraft/787-8/787-8.xml <metrics><location name="AERORP"> taken as 25 % MAC
  cg_height: "4.2100 m"  # [run] position/h-agl-ft on the compressed struts

gear:
  nose_station: "-20.5613 m"  # aircraft/787-8/787-8.xml <contact name="NOSE_GEAR"><location><x>
  main_station: "1.9585 m"  # aircraft/787-8/787-8.xml <contact name="LEFT_MAIN"><location><x>
  main_track: "9.8349 m"  # aircraft/787-8/787-8.xml main <contact><location><y>
  rolling_friction: 0.02  # aircraft/787-8/787-8.xml <contact><rolling_friction>
  nose_wheel: fixed  # steering off: fcs/steer-cmd-norm 0, the BOGEY nose wheel along the body axis
  tire:  # FGLGear Pacejka curve, B 0.06/deg, C 2.8, E 1.03, peak = aircraft/787-8/787-8.xml <contact><static_friction> 0.4
    slip: ["0 deg", "1 deg", "2 deg", "3 deg", "4 deg", "6 deg", "8 deg", "10 deg", "12 deg", "15 deg", "20 deg"]
    K: ["0.06720 1/deg", "0.06672 1/deg", "0.06533 1/deg", "0.06314 1/deg", "0.06031 1/deg", "0.05346 1/deg", "0.04615 1/deg", "0.03930 1/deg", "0.03333 1/deg", "0.02618 1/deg", "0.01819 1/deg"]

propulsion:
  static_thrust: "284452 N"  # [run] least-squares fit of propulsion/engine[1]/thrust-lbs, 0-90 m/s
  speed_lapse: "-0.00116977 s/m"  # [run] same fit (engine file <milthrust>, MilThrust table)
  speed_lapse_2: "4.12286e-06 s^2/m^2"  # [run] same fit
  density_exponent: 1.0  # not used: the comparison is at sea level ISA
  installation_angle: "0 deg"  # aircraft/787-8/787-8.xml <thruster><orient><pitch>
  spool_down_time_constant: "0.01 s"  # FGTurbine: thrust 0 from the first step after propulsion/cutoff_cmd
  windmill_drag_coefficient: 0.0  # FGTurbine has no windmilling drag after a cut

engines:  # aircraft/787-8/787-8.xml <propulsion><engine><thruster><location>; height from the CG's
  - {name: left, station: "-5.3828 m", lateral: "-9.7322 m", height: "3.0199 m"}
  - {name: right, station: "-5.3828 m", lateral: "9.7322 m", height: "3.0199 m"}

aerodynamics:
  reference_cg: "22.043 %"  # [run] inertia/cg-x-in: moments are about the CG
  ground_run:  # [aero] at the ground-run condition, about the CG
    C_L: 0.49753  # aircraft/787-8/787-8.xml <aerodynamics><axis name="LIFT"> aero/coefficient/CLalpha, aero/force/Lift_flap, aero/force/Lift_speedbrake, aero/force/Lift_elevator
    C_D: 0.03723  # aircraft/787-8/787-8.xml <aerodynamics><axis name="DRAG"> aero/force/Drag_basic, aero/force/Drag_induced, aero/force/Drag_mach, aero/force/Drag_flap, aero/force/Drag_gear, aero/force/Drag_speedbrake, aero/force/Drag_beta, aero/force/Drag_elevator
    C_m_0: 0.04497  # aircraft/787-8/787-8.xml <aerodynamics><axis name="PITCH"> aero/moment/Pitch_alpha, aero/moment/Pitch_elevator, aero/moment/Pitch_damp, aero/moment/Pitch_alphadot
    C_m_de: "-1.24312 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="PITCH"> aero/moment/Pitch_elevator
    C_Y_beta: "-1.00000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="SIDE"> aero/force/Side_beta
    C_Y_dr: "0.00000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="SIDE">: no function of rudder, 0
    C_Y_da: "0.00000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="SIDE">: no function of aileron, 0
    C_n_beta: "0.12628 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="YAW"> aero/moment/Yaw_beta
    C_n_dr: "-0.10000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="YAW"> aero/moment/Yaw_rudder
    C_n_da: "0.00000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="YAW"> aero/moment/Yaw_aileron
    C_n_r: "-0.15000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="YAW"> aero/moment/Yaw_damp
    C_l_beta: "-0.07293 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="ROLL"> aero/moment/Roll_beta
    C_l_dr: "0.01000 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="ROLL"> aero/moment/Roll_rudder
    C_l_da: "0.09408 1/rad"  # aircraft/787-8/787-8.xml <aerodynamics><axis name="ROLL"> aero/moment/Roll_aileron

controls:  # surfaces move without lag in JSBSim; the lags are the peer's (tools/jsbsim_peer.py)
  rudder_limit: "3.581 deg"  # [run] fcs/rudder-pos-rad at fcs/rudder-cmd-norm 1 (Rudder Control <range>, <gain>)
  rudder_time_constant: "0.1 s"  # the peer's first-order lag on the rudder command
  aileron_limit: "14.324 deg"  # [run] fcs/left-aileron-pos-rad, the lesser of both ways
  aileron_time_constant: "0.05 s"  # JSBSim: none; the peer's wings-level law is a stiff bank hold
  elevator_limit: "20.054 deg"  # [run] fcs/elevator-pos-rad, the lesser of both ways

takeoff:
  rotation_speed: "80 m/s"  # the comparison's V_R (tools/jsbsim_peer.py DEFAULT_ROTATION_SPEED); JSBSim has none
  nose_wheel_load: 0.0932  # [run] nose-gear share of the wheel loads at 60 m/s, elevator neutral
