# The vehicle: which file configures each part (paths relative to this
# file), the loop rates, and the mission inputs. `uvms_mission --set
# KEY.PATH=VALUE` overrides any value here without editing files, and
# `FILE.KEY.PATH=VALUE` one of a part's file, FILE being its key under
# `files` (force, task_priority, ...) or one of telemetry, scenario, plant
# (docs/mission.md).
files:
  urdf: girona1000.urdf
  model: girona1000_model.yaml
  task_priority: girona1000_tp.yaml
  controllers: girona1000_controllers.yaml
  trajectories: girona1000_trajectories.yaml
  force: force.yaml
  thrusters: girona1000_thrusters.yaml
  vehicle_controller: girona1000_vehicle_controller.yaml
  camera: camera.yaml              # the localizer's calibration of the forward camera
  localization: localization.yaml
  navigation: navigation.yaml      # the navigation filter and its sensors

rates:
  control: 100.0   # [Hz] DESIGN.md section 4
  tree: 10.0       # [Hz]

# [s] ESTIMATE: nothing moves until every device is ok and the navigation is
# valid; the filter needs an attitude, a depth (5 Hz) and a DVL (8 Hz) sample,
# a serial device a few heartbeats. Beyond this the start is refused.
startup_timeout: 30.0

# Which task, controller and joint plays which part in the runtime (names
# of the files above; each is checked when the runtime is built).
roles:
  tasks:
    vehicle_position: auv_position        # held where the vehicle starts
    vehicle_heading: auv_heading
    vehicle_velocity: auv_velocity        # the attachment test's backwards push
    probe_pose: bravo_ee_pose             # holds the probe between touches
    probe_compliant_pose: bravo_ee_compliant_pose  # driven by the admittance
  arms:
    eca: {velocity_controller: eca_velocity, trajectory_controller: eca_trajectory}
    bravo: {velocity_controller: bravo_velocity, trajectory_controller: bravo_trajectory}
  piston: {joint: eca_piston, controller: eca_piston_position}
  startup_controllers: [eca_velocity, bravo_velocity, eca_piston_position]

# Docking contact detector: low-pass cut-off of the surge-velocity derivative [Hz].
contact_filter_cutoff: 2.0
# Probe-tip desired frame behind the surface during a touch [m].
touch_depth: 0.10

mission:
  feedforward_factor: 1.0   # share of the probe reaction the thrusters cancel
  contact_force: 20.0       # [N] desired probe force
  contact_threshold: -0.15  # [m/s^2] docking impact: filtered surge derivative below this

sim:
  plant: sim/girona1000_plant.yaml
  scenario: sim/default_scenario.yaml

telemetry: telemetry.yaml
