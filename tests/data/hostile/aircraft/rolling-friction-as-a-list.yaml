# Hostile corpus (issue 23): the generic twin jet with one mistake: rolling_friction: [0.02] (pydantic's own words: Input should be a valid number)
# Generic twin jet of the A320 / 737-800 class: two high-bypass turbofans under the wing, a
# 150-180 seat narrow body. For V_MCG studies (and the tests' second airplane); not any one type.
#
# Provenance of each value, in its comment:
#   [published]  published A320-200 data (Airbus "A320 Aircraft characteristics - airport and
#                maintenance planning", Jane's All the World's Aircraft; CFM56-5B type data)
#   [estimated]  estimated for this class (three-view drawings, handbook values, similar types);
#                nothing here is fitted to a flight test. V_MCG comes out near 100-110 kt CAS, in
#                the range published for the class.
format: flighttest-aircraft/1
name: Generic twin jet (A320 / 737-800 class)
description: >
  Generic narrow-body twin jet for V_MCG studies: published geometry, mass and thrust of the
  A320-200 class where known, estimated ground-run aerodynamics and lags.

mass:
  reference_mass: "70 t"             # [estimated] typical takeoff mass (MTOW 78 t [published])
  yaw_inertia: "4.6e6 kg*m^2"        # [estimated] I_z at the reference mass (class handbook value)
  inertia_scaling: proportional

geometry:
  wing_area: "122.6 m^2"             # [published]
  span: "34.1 m"                     # [published] without sharklets
  mac: "4.19 m"                      # [published]
  lemac_station: "15.6 m"            # [estimated] datum at the nose; CG 25 % MAC 1.1 m ahead of the main gear
  cg_height: "2.9 m"                 # [estimated]

gear:
  nose_station: "5.07 m"             # [estimated] datum at the nose
  main_station: "17.71 m"            # [published] wheelbase 12.64 m
  main_track: "7.59 m"               # [published]
  rolling_friction: [0.02]            # [estimated] dry concrete
  nose_wheel: fixed                  # no steering, the wheel along the body axis (HUANG 2011 step 2)
  tire:                              # [estimated] JSBSim default curve, peak friction 0.8
    slip: ["0 deg", "1 deg", "2 deg", "3 deg", "4 deg", "6 deg", "8 deg", "10 deg", "12 deg", "15 deg", "20 deg"]
    K: ["0.1340 1/deg", "0.1334 1/deg", "0.1307 1/deg", "0.1263 1/deg", "0.1206 1/deg", "0.1069 1/deg",
        "0.0923 1/deg", "0.0786 1/deg", "0.0667 1/deg", "0.0524 1/deg", "0.0364 1/deg"]

propulsion:
  static_thrust: "120 kN"            # [published] CFM56-5B4, 27 000 lbf
  speed_lapse: "-0.0030 s/m"         # [estimated] high-bypass turbofan, about 80 % of static at 75 m/s
  speed_lapse_2: "5.0e-6 s^2/m^2"    # [estimated]
  density_exponent: 0.75             # [estimated] turbofan
  installation_angle: "2 deg"        # [estimated]
  spool_down_time_constant: "0.6 s"  # [estimated] fuel cut: a jet loses most of its thrust within about half a second
  inlet_diameter: "1.73 m"           # [published] CFM56-5B fan; windmilling drag by Torenbeek G-8

engines:                             # [published] engine spacing 11.5 m; [estimated] station, height
  - {name: left,  station: "12.5 m", lateral: "-5.75 m", height: "1.75 m"}
  - {name: right, station: "12.5 m", lateral: "5.75 m",  height: "1.75 m"}

aerodynamics:
  reference_cg: "25 %"
  ground_run:                        # takeoff flaps, gear down, in ground effect
    C_L: 0.70                        # [estimated] ground attitude, takeoff flaps
    C_D: 0.08                        # [estimated]
    C_m_0: 0.0                       # [estimated]
    C_m_de: "-1.4 1/rad"             # [estimated]
    C_Y_beta: "-1.0 1/rad"           # [estimated]
    C_Y_dr: "0.30 1/rad"             # [estimated] fin arm about 17 m
    C_n_beta: "0.12 1/rad"           # [estimated]
    C_n_dr: "-0.18 1/rad"            # [estimated]
    C_n_r: "-0.20 1/rad"             # [estimated]
    C_l_beta: "-0.10 1/rad"          # [estimated]
    C_l_dr: "0.02 1/rad"             # [estimated]
    C_l_da: "0.10 1/rad"             # [estimated]

controls:
  rudder_limit: "25 deg"             # [published] A320 rudder travel at low speed
  rudder_time_constant: "0.15 s"     # [estimated] hydraulic actuator
  aileron_limit: "25 deg"            # [estimated]
  aileron_time_constant: "0.1 s"     # [estimated]
  elevator_limit: "20 deg"           # [estimated]
  elevator_time_constant: "0.1 s"    # [estimated]

takeoff:
  rotation_speed: "72 m/s"           # [estimated] 140 kt CAS, in the range of the class
  nose_wheel_load: 0.03              # [estimated] nose wheel touching the ground slightly (eq. 23)
