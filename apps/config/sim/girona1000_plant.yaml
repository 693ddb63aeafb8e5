# The Girona1000 as a physical plant for the simulator (drivers/sim). What the
# vehicle IS; what a run is about (structure, current, noise, magnet
# strength, seed, faults) is the scenario (default_scenario.yaml).
#
# Geometry, masses and inertias come from the model (apps/config/girona1000.urdf,
# M_RB about base_link at the trim configuration below); the thrusters from
# the allocation's own layout file. Every other figure cites its source or
# says ESTIMATE:
#   [SCN] ../shared/reference/girona1000/scenarios/girona1000_vectorial.scn
#   [CV]  ../shared/reference/girona1000/config/girona1000/controller_vectorial.yaml
#   [RC]  ../shared/reference/girona1000/config/bravo/ros_control.yaml
#   [PM]  ../shared/reference/girona1000/config/bravo/predefined_motions.yaml
#   [XB]  ../shared/reference/girona1000/urdf/girona1000_vectorial_bravo.urdf.xacro
#   [URDF] apps/config/girona1000.urdf
# Units: SI, radians; 6-vectors in body order [surge sway heave roll pitch yaw].

integration:
  # [s] classical RK4 at 1 kHz, ten steps per 10 ms control tick. The
  # fastest plant dynamics (servo and rotor lags >= 50 ms, contact
  # oscillations of tens of rad/s on the penalty springs below) keep
  # |lambda h| < 0.05, deep inside RK4's stability region, and a contact's
  # onset is resolved to 1 ms. See drivers/sim/plant.hpp.
  step: 0.001

vehicle:
  # The arms folded, where the vehicle is trimmed to float level: the folded
  # poses of apps/config/girona1000_trajectories.yaml (Bravo: [PM] fold_up;
  # ECA: ESTIMATE of its stowed pose). Piston retracted.
  trim_configuration:
    eca_joint1: 0.0
    eca_joint2: -0.90
    eca_joint3: 2.55
    eca_joint4: -1.65
    bravo_joint1: -3.10
    bravo_joint2: -0.05
    bravo_joint3: -1.51
    bravo_joint4: -1.57
    bravo_joint5: -3.1
    bravo_joint6: 1.9
    eca_piston: 0.0
  # True mass and inertia / the URDF's, for every frame. ESTIMATE: the URDF
  # holds the vehicle's CAD masses; the real one carries cables, connectors,
  # anodes and water trapped in its open frame and the arms' housings, which
  # move with it. A few percent (5 % here) is what a frame AUV's mass
  # identification typically adds to its CAD figure. The buoyancy below is
  # solved with this mass, so the vehicle stays trimmed as configured.
  mass_scale: 1.05
  # [N] buoyancy minus weight: slightly positive, so that a vehicle that loses
  # power surfaces. ESTIMATE (about 0.25 % of the ~2000 N weight); [CV]
  # t_heave_fff = 0.05 (a constant heave feed-forward) shows the real vehicle
  # is trimmed slightly off neutral too.
  net_buoyancy: 5.0
  # [m] centre of buoyancy above the centre of gravity. ESTIMATE: [SCN] puts
  # the 70 kg battery cylinder 0.357 m below base_link and the two buoyant
  # hull cylinders 0.36 m above it, a strongly pendular layout.
  metacentric_height: 0.08
  # Fraction of an arm link's weight not carried by its own displaced water.
  # ESTIMATE for aluminium housings with electronics (no figure in the references).
  link_wet_weight_fraction: 0.5
  # [m] height over which the hull loses its buoyancy through the free
  # surface. ESTIMATE: the two buoyant upper cylinders [SCN] (0.26 m) and the
  # frame around them.
  hull_height: 0.5
  # Diagonal added mass [kg, kg, kg, kg m^2, kg m^2, kg m^2]. ESTIMATE: the
  # hull is a flat frame of three 0.13 m radius cylinders [SCN], so it moves
  # water mostly in heave and sway.
  added_mass: [60.0, 130.0, 170.0, 10.0, 25.0, 20.0]
  # Diagonal damping, F = B v + C v|v|. Roll and pitch: ESTIMATE ([CV] has
  # none). Surge, sway, heave, yaw start from [CV] poly_<dof>_B (linear) and
  # poly_<dof>_C (quadratic), cola2's identified model, which the vehicle
  # controller also uses as its velocity feed-forward
  # (girona1000_vehicle_controller.yaml). The true figures differ: ESTIMATE
  # +20 % in surge, sway and heave and +10 % in yaw, for the frontal area the
  # two arms, the magnet tool and the probe add to the vehicle [CV] was
  # identified on (surge sees the folded arms' housings, sway and heave their
  # side and top profiles).
  linear_damping: [48.0, 48.0, 48.0, 20.0, 20.0, 11.0]
  quadratic_damping: [195.6, 720.0, 720.0, 40.0, 40.0, 88.0]

thrusters:
  # Positions, directions and the force <-> setpoint calibration the
  # controller allocates with: the allocation's own file. How the real
  # thrusters differ from that calibration follows (drivers/sim/thruster_model.hpp).
  layout: ../girona1000_thrusters.yaml
  # True force / calibrated force per thruster, for positive (gain) and
  # negative (reverse_gain) setpoints. ESTIMATE: the [CV] polynomials are a
  # bollard calibration of one thruster, the same for all six. On the vehicle
  # each pushes less: the hull and frame in its wake (thrust deduction,
  # typically 5-15 % for thrusters mounted close to a body), the inflow of
  # the vehicle's own motion and the current, fouling and ageing; and the
  # units differ from each other by a few percent. Reverse thrust, whose jet
  # blows onto the hull for the stern pair and which is calibrated less
  # carefully, loses more. The paper's feed-forward factor below 1 comes from
  # this imprecision.
  gain: [0.91, 0.88, 0.93, 0.90, 0.87, 0.92]
  reverse_gain: [0.86, 0.89, 0.84, 0.88, 0.90, 0.85]
  # True dead band / the calibration's (0.047 forward, 0.050 reverse: [CV]
  # c0). ESTIMATE: seals and bearings of a thruster in service turn stiffer
  # than on the test stand, so the true band is a quarter wider (0.059 /
  # 0.062).
  dead_band_scale: 1.25
  # [s] rotor speed lag. ESTIMATE: [SCN] models only the rotor's speed loop
  # (mechanical_pi, rotor_inertia 0.05 / kp 8 = 6 ms); the real thrusters add
  # the motor driver's ramp and the serial command latency.
  time_constant: 0.1
  # [rev/min] at setpoint 1: [SCN] max_setpoint 104.71 rad/s.
  max_rpm: 1000.0
  feedback_rate: 20.0  # [Hz] ESTIMATE
  timeout: 0.5         # [s] ESTIMATE

arms:
  # Velocity-loop time constants: ESTIMATES, the ECA's geared drives slow, the
  # Bravo's fast. Velocity and position limits come from the URDF.
  eca: {time_constant: 0.3, feedback_rate: 20.0, timeout: 0.25}
  # [RC] joint_state_controller publish_rate 50 Hz.
  bravo: {time_constant: 0.05, feedback_rate: 50.0, timeout: 0.1}
  # Piston: position error [m] / speed [m/s]; speed limit from the URDF. ESTIMATE.
  piston: {time_constant: 0.2, feedback_rate: 20.0, timeout: 0.25}

probe_contact:
  # ESTIMATES: the compliance of the spring-loaded CP probe and the Bravo's
  # structure together (a 10 N contact sinks 2 mm), a coated tip on painted
  # steel.
  stiffness: 5000.0   # [N/m]
  damping: 50.0       # [N s/m]
  friction: 0.3
  slip_velocity: 0.005  # [m/s] Coulomb regularisation

magnet:
  # Mechanics of the ECA magnet tool: ESTIMATES (no public data on the ECA 5E
  # Micro). Its strength is the scenario's.
  attach_extension: 0.075   # [m] piston position from which the face can hold (stroke 0.08)
  attach_angle: 0.35        # [rad] tool axis within 20 deg of the surface normal
  release_travel: 0.003     # [m] retraction that pulls the magnet off
  reattach_gap: 0.01        # [m]
  normal_stiffness: 20000.0      # [N/m] contact and weld, with the ECA's structure
  tangential_stiffness: 20000.0  # [N/m]
  rotational_stiffness: 500.0    # [N m/rad]
  # [N s/m], [N m s/rad]: the clamped face on steel dissipates through
  # friction and the squeezed water film; with less, a docked vehicle rocks
  # on its magnet at a few Hz whenever the Bravo touches the structure.
  linear_damping: 1000.0
  angular_damping: 10.0
  friction: 0.4                  # magnet face on steel

# The vehicle's own collision geometry against the structure
# (drivers/sim/collision_geometry.hpp, body_contact.hpp): capsules, the points
# within `radius` [m] of the segment from-to [m], fixed in a frame of the
# URDF (a sphere: from = to). Contact of each with the steel: the penalty
# law of probe_contact (spring-damper along the normal, regularised
# Coulomb friction). Forces on arm links go whole to base_link (the arms
# are stiff velocity servos); bodies beyond the wrist F/T sensor (frames
# below bravo_ft_sensor) also load its reading. The probe tip and the
# magnet face are not here (probe_contact, magnet): the bodies near them end
# short of them, so neither contact is counted twice.
collision:
  # GRP hull fairings over the aluminium frame on painted steel. ESTIMATES:
  # stiff enough that the full horizontal thrust (4 x 90 N at 45 deg, about
  # 250 N, girona1000_thrusters.yaml) sinks 5 mm; the ~250 kg vehicle (M_RB
  # + surge added mass) rings on it at sqrt(k/m) ~ 14 rad/s, well within
  # the 1 kHz RK4 (|lambda h| ~ 0.014); damping ~0.3 of critical on that
  # mass (a wet fairing hardly rebounds); friction of GRP on wet paint.
  hull_contact: {stiffness: 50000.0, damping: 2000.0, friction: 0.3, slip_velocity: 0.01}
  # Arm housings (anodised aluminium) on the steel, with the arm's own
  # structural compliance (as the magnet's normal_stiffness). ESTIMATES:
  # damping ~0.2 of critical for the ~70 kg the vehicle's pitch and yaw
  # inertia put at a link ~1 m from base_link.
  arm_contact: {stiffness: 20000.0, damping: 500.0, friction: 0.3, slip_velocity: 0.01}
  # In hull_origin, the frame of [SCN]'s figures (0.214 m above base_link),
  # so they are copied unshifted.
  hull:
    # [SCN] PortCylinder / StarboardCylinder: radius 0.13, axis along x at
    # y = -+0.35, z = -0.1475, inside fairings of 2 mm shell [SCN] (radius
    # kept at 0.13). Length: ESTIMATE 1.4 m overall for the fairings (the
    # cylinders are 1.05 m [SCN]; the thruster ducts at x = +-0.58 [SCN] and
    # the arm bases at x = 0.70-0.73 [URDF] sit within the hull's length).
    hull_port: {frame: hull_origin, from: [-0.57, -0.35, -0.1475], to: [0.57, -0.35, -0.1475], radius: 0.13}
    hull_starboard: {frame: hull_origin, from: [-0.57, 0.35, -0.1475], to: [0.57, 0.35, -0.1475], radius: 0.13}
    # [SCN] BatteryCylinder and PayloadCylinder (radius 0.13, z 0.571) in
    # the HullBottom fairing (z 0.552 [SCN]); length ESTIMATE as above.
    hull_bottom: {frame: hull_origin, from: [-0.57, 0.0, 0.56], to: [0.57, 0.0, 0.56], radius: 0.13}
    # Thruster ducts [SCN] Duct1-4 (horizontal, at the frame's corners) and
    # Duct5-6 (vertical); duct radius ESTIMATE 0.1 m.
    duct_stern_port: {frame: hull_origin, from: [-0.5792, -0.2096, 0.16], to: [-0.5792, -0.2096, 0.16], radius: 0.1}
    duct_stern_starboard: {frame: hull_origin, from: [-0.5792, 0.2096, 0.16], to: [-0.5792, 0.2096, 0.16], radius: 0.1}
    duct_bow_port: {frame: hull_origin, from: [0.5792, -0.2096, 0.16], to: [0.5792, -0.2096, 0.16], radius: 0.1}
    duct_bow_starboard: {frame: hull_origin, from: [0.5792, 0.2096, 0.16], to: [0.5792, 0.2096, 0.16], radius: 0.1}
    duct_bow_vertical: {frame: hull_origin, from: [0.5586, 0.0, -0.121], to: [0.5586, 0.0, -0.121], radius: 0.1}
    duct_stern_vertical: {frame: hull_origin, from: [-0.5586, 0.0, -0.121], to: [-0.5586, 0.0, -0.121], radius: 0.1}
  # Each link from its joint's frame to the next joint's origin (URDF joint
  # origins: [SCN] for the Bravo, ESTIMATES for the ECA). Radii ESTIMATE:
  # Bravo 7 housings 0.045 m, its wrist 0.04 m ([XB] ft_link 0.035 m);
  # the ECA's 0.045-0.05 m.
  arms:
    bravo_link1: {frame: bravo_link1, from: [0.0, 0.0, 0.0], to: [0.046, 0.0, 0.0674], radius: 0.045}
    bravo_link2: {frame: bravo_link2, from: [0.0, 0.0, 0.0], to: [0.2906, 0.0, 0.0], radius: 0.045}
    bravo_link3: {frame: bravo_link3, from: [0.0, 0.0, 0.0], to: [0.0408, -0.09695, 0.0], radius: 0.045}
    bravo_link4: {frame: bravo_link4, from: [0.0, 0.0, 0.0], to: [-0.0408, 0.0, 0.063], radius: 0.045}
    bravo_link5: {frame: bravo_link5, from: [0.0, 0.0, 0.0], to: [0.0408, -0.08863, 0.0], radius: 0.045}
    # Wrist rotation and the F/T sensor's housing, up to its origin: it does
    # not load the sensor.
    bravo_link6: {frame: bravo_link6, from: [0.0, 0.0, 0.0], to: [0.0, 0.0, 0.218], radius: 0.04}
    # The CP probe's body, beyond the sensor (it loads it). In bravo_probe,
    # x is the tool axis and the tip is at (0.1126, 0, -0.0865) [XB]. ESTIMATE
    # of its housing: it ends 0.0376 m short of the tip along the axis, so
    # the tip's own spring (probe_contact) sinks ~0.04 m (190 N) first.
    bravo_probe: {frame: bravo_probe, from: [0.02, 0.0, -0.02], to: [0.05, 0.0, -0.0865], radius: 0.025}
    # ECA (all ESTIMATES, as its URDF): the slew housing from the base,
    # upper arm, forearm, and the wrist with the magnet housing. The wrist
    # ends 0.01 m behind the retracted magnet face (0.15 m from joint4:
    # piston origin 0.10 + rod 0.05 [URDF]); the face is the magnet's.
    eca_link1: {frame: eca_link1, from: [0.0, 0.0, -0.05], to: [0.06, 0.0, 0.04], radius: 0.05}
    eca_link2: {frame: eca_link2, from: [0.0, 0.0, 0.0], to: [0.30, 0.0, 0.0], radius: 0.05}
    eca_link3: {frame: eca_link3, from: [0.0, 0.0, 0.0], to: [0.25, 0.0, 0.0], radius: 0.045}
    eca_link4: {frame: eca_link4, from: [0.0, 0.0, 0.0], to: [0.09, 0.0, 0.0], radius: 0.05}

ft_sensor:
  feedback_rate: 100.0  # [Hz] [SCN] ft_sensor rate
  timeout: 0.05         # [s] ESTIMATE
  # [N, N m] [SCN] ft_sensor range.
  range: [2000.0, 2000.0, 2000.0, 40.0, 40.0, 30.0]
  # Reading / true load. ESTIMATE: a strain-gauge F/T sensor's calibration
  # holds to 1-2 % of its reading when new; a wrist sensor in a pressure
  # housing, its calibration done in air before the housing was sealed, reads
  # 2 % high here.
  scale: 1.02

# The navigation sensors (drivers/sim/sim_navigation_sensors.hpp); how wrong
# they are on a run is the scenario's. Mounts in base_link as
# {xyz, rpy}: [SCN] places them on link "Vehicle", the hull origin, 0.214 m
# above base_link (apps/config/girona1000.urdf, base_link_to_hull_origin),
# so each [SCN] z is shifted by -0.214 m. Latencies are ESTIMATES of the
# true delays, deliberately not the figures the vehicle's drivers are
# configured with (apps/config/navigation.yaml): a real installation's
# latencies are known only roughly.
navigation_sensors:
  ins:
    # [SCN] ins origin rpy="3.14159 0.0 3.14159" xyz="0.249 0.377 -0.070".
    mount: {xyz: [0.249, 0.377, -0.284], rpy: [3.14159, 0.0, 3.14159]}
    rate: 100.0     # [Hz] [SCN] ins rate
    latency: 0.002  # [s] ESTIMATE: serial output of a 100 Hz INS
  dvl:
    # [SCN] dvl origin rpy="0.0 0.0 3.14159" xyz="-0.655 0.0 0.65".
    mount: {xyz: [-0.655, 0.0, 0.436], rpy: [0.0, 0.0, 3.14159]}
    rate: 8.0       # [Hz] [SCN] dvl rate
    latency: 0.06   # [s] ESTIMATE: ping processing and output
    altitude_min: 0.5   # [m] [SCN] dvl range altitude_min
    altitude_max: 75.0  # [m] [SCN] dvl range altitude_max
  pressure:
    # [SCN] pressure origin xyz="-0.4561 0.35 -0.2073".
    mount: {xyz: [-0.4561, 0.35, -0.4213], rpy: [0.0, 0.0, 0.0]}
    rate: 5.0       # [Hz] [SCN] pressure rate
    latency: 0.015  # [s] ESTIMATE
  gps:
    # [SCN] gps origin xyz="-0.455 -0.35 -0.54".
    mount: {xyz: [-0.455, -0.35, -0.754], rpy: [0.0, 0.0, 0.0]}
    rate: 1.0       # [Hz] [SCN] gps rate
    latency: 0.12   # [s] ESTIMATE: receiver solution and NMEA output
    # [m] ESTIMATE: the antenna needs 5 cm of air above the water.
    max_antenna_depth: -0.05

camera:
  # The calibration the localizer has (equal to ../camera.yaml), which the
  # error below turns into the true camera (drivers/sim/camera_error.hpp).
  config: girona1000_camera.yaml
  rate: 10.0  # [Hz] [SCN] prosilica rate
  # [s] The robot's watchdog on this camera (mission/runtime/camera_health.hpp):
  # the camera is in fault, and a localization fails, once no frame arrived
  # for this long. ESTIMATE, the vehicle's figure (../camera.yaml's source):
  # ten frame periods, far above the frames' jitter, short against the
  # localization's 3 s minimum collection. At least two frame periods.
  frame_timeout: 1.0
  # How the true camera differs from its calibration. ESTIMATES:
  # * focal_scale: a calibration in a fresh-water tank behind a flat port
  #   scales the focal length by the water's refractive index; seawater's
  #   (1.339 at 20 C, 35 psu) exceeds fresh water's (1.333) by 0.45 %
  #   (Quan and Fry, "Empirical equation for the index of refraction of
  #   seawater", Applied Optics 34(18), 1995).
  # * principal_point [px]: a calibration's typical residual, 1-2 px.
  # * distortion: the flat port's refraction is a pincushion distortion that
  #   the 5-coefficient model leaves a little of: k1 0.01.
  # * position [m], rpy [rad]: the housing reseated after maintenance: a few
  #   millimetres, 0.1-0.3 degrees.
  error:
    focal_scale: 1.0045
    principal_point: [1.5, -1.0]
    distortion: [0.01, 0.0, 0.0, 0.0, 0.0]
    position: [0.004, -0.003, 0.005]
    rpy: [0.003, -0.004, 0.002]
