# The default simulated run: the pilot structure of the paper's experiments
# with its three markers, a mild current, the sensors' nominal noise. What
# the vehicle is lives in girona1000_plant.yaml.
#
# Sources (read from ../shared/reference/girona1000, written here by us):
#   [PS]  scenarios/pilot_structure.scn
#   [SCN] scenarios/girona1000_vectorial.scn
# Units: SI, radians; NED world frame.

seed: 1

initial_state:
  # 3.8 m west of the structure's face, at the depth of its lower markers,
  # heading east (towards it).
  vehicle:
    position: [0.0, -0.1, 2.2]
    rpy: [0.0, 0.0, 1.5707963267948966]
  # The arms folded: the first waypoints of girona1000_trajectories.yaml's
  # eca_unfold and bravo_unfold (their folded poses).
  joints:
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

structure:
  # [PS] PilotCylinder: radius 4.5 m, axis at (0, 8.22), centre depth 2.0 m.
  centre: [0.0, 8.22]
  radius: 4.5
  reference_depth: 2.0
  # [PS] MarkerLeft, MarkerTop, MarkerRight: 0.1875 m plates at (0.6, 3.7,
  # 2.5), (0, 3.7, 1.4), (-0.6, 3.7, 2.5); angle = atan2(y - 8.22, x),
  # height = 2.0 - z. [PS] uses ARToolKit patterns 91, 122, 176: here
  # tag36h11 codes with the same numbers, printed to fill the plate (10 cells
  # with the white margin), so the black border square (size) is 0.15 m, as
  # ../camera.yaml tells the localizer.
  markers:
    - {id: 91, angle: -1.4388245045782102, height: -0.5, size: 0.15}
    - {id: 122, angle: -1.5707963267948966, height: 0.6, size: 0.15}
    - {id: 176, angle: -1.702768149011583, height: -0.5, size: 0.15}

# [m/s] NED. ESTIMATE of a calm harbour. Docked, the vehicle hangs on its
# magnet in thrust mode and the drag of a beam current acts 1.4 m from it:
# 0.05 m/s makes about 5 N m of tipping moment, most of the magnet's 6 N m
# (below), so the mission's envelope is a current of about 0.03 m/s.
current: [0.02, 0.0, 0.0]

noise:
  navigation:
    # White noise of the navigation filter's output. ESTIMATES: a DVL/INS
    # filter's error is mostly slow drift, its sample-to-sample noise small;
    # more than a few mm (at the probe, 1.3 m from base_link, 0.5 mrad is
    # 0.7 mm) would shake the docked arm against the steel, which the real
    # system does not.
    position: 0.002          # [m]
    orientation: 0.0005      # [rad]
    linear_velocity: 0.0015  # [m/s] [SCN] dvl noise velocity
    angular_velocity: 0.00001745  # [rad/s] [SCN] ins noise angular_velocity
  ft_sensor:
    force: 0.25    # [N] [SCN] ft_sensor noise
    torque: 0.005  # [N m] [SCN] ft_sensor noise
    bias: [1.5, -0.8, 2.0, 0.02, -0.03, 0.01]  # [N, N m] ESTIMATE, removed by a tare
  joints:
    position: 0.0001  # [rad or m] ESTIMATE (encoder resolution)
    # [rad/s or m/s] ESTIMATE, below the Bravo's stopped-velocity tolerance
    # of 0.001 rad/s (girona1000_controllers.yaml, from the reference's
    # ros_control.yaml), which the real arm's reported velocity must meet at rest.
    velocity: 0.0002

camera:
  # Gray levels of the scene and ESTIMATES of coastal water: contrast halves
  # over ~4.6 m (attenuation 0.15 1/m), slight blur, sensor noise.
  water_level: 40.0
  surface_level: 150.0
  black_level: 20.0
  white_level: 230.0
  attenuation: 0.15
  blur_sigma: 0.8
  noise_sigma: 3.0
  supersampling: 4

magnet:
  # ESTIMATES for a small permanent magnet: the holding moment is the force
  # times a ~2.4 cm face radius (tipping about the rim). An uncompensated
  # 20 N probe reaction 0.34 m to the side of the magnet (the arms' lateral
  # spacing in girona1000.urdf) exceeds it; a compensated one does not.
  holding_force: 250.0  # [N]
  holding_moment: 6.0   # [N m]

faults: []
