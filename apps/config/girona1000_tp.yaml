# Task-priority kinematic controller of the Girona1000: the default
# hierarchy of Table 1 of the paper (highest priority first). Read by
# uvms::loadTaskHierarchy (libuvms/tp/task_hierarchy.hpp); every key is
# checked. Units: m, rad, s.
solver:
  # projected_residual (Siciliano-Slotine, exact lower tasks) or
  # post_projection (Chiaverini 1997, robust to algorithmic singularities).
  recursion: projected_residual
  # Damping grows from 0 at sigma = 0.05 to 0.05 at sigma = 0: the inverse
  # of a singular value is then at most 1/0.05 = 20, and continuous.
  singular_value_threshold: 0.05
  max_damping: 0.05
  # Enabling, disabling or swapping tasks moves zeta from the old hierarchy's
  # solution to the new one's over this time (smoothstep).
  ramp_time: 1.0
  # Switch commands blended at once (2^2 = 4 solutions while two run).
  max_running_transitions: 2

# Body-velocity limits of the final scaling, from the cola2 controller
# (reference/girona1000/config/girona1000/controller_vectorial.yaml,
# max_velocity_*). Roll and pitch are not controlled by the TP
# (girona1000_model.yaml), so their figures are not used.
vehicle_velocity_limits: {surge: 0.5, sway: 0.25, heave: 0.4, roll: 0.0, pitch: 0.1, yaw: 0.3}

tasks:
  # 1. Joint limits of both arms (set task). A 0.1 rad band is 20 ticks of
  # the Bravo at its 0.5 rad/s limit at 100 Hz; it leaves 0.05 rad further in.
  - name: joint_limits
    type: joint_limits
    enabled: true
    gain: 1.0
    activation_margin: 0.1
    hysteresis: 0.05
    release_velocity: 0.02

  # 2. AUV position in NED.
  - name: auv_position
    type: pose
    frame: base_link
    components: position
    enabled: true
    gain: 0.5
    position_tolerance: 0.1
    max_linear_velocity: 0.5

  # 3. AUV heading.
  - name: auv_heading
    type: heading
    frame: base_link
    enabled: true
    gain: 0.5
    tolerance: 0.05
    max_angular_velocity: 0.3

  # 4. AUV body velocity: feed-forward only (gain 0), for pushing against
  # the structure and for the docked phase.
  - name: auv_velocity
    type: vehicle_velocity
    dofs: [surge, sway, heave, yaw]
    enabled: false
    gain: 0.0
    tolerance: 0.05

  # 5. ECA end-effector (magnet) pose.
  - name: eca_ee_pose
    type: pose
    frame: eca_magnet
    components: pose
    enabled: false
    gain: 0.5
    position_tolerance: 0.02
    orientation_tolerance: 0.05
    max_linear_velocity: 0.2
    max_angular_velocity: 0.3

  # 6. Bravo end-effector (probe tip) pose.
  - name: bravo_ee_pose
    type: pose
    frame: bravo_probe_tip
    components: pose
    enabled: false
    gain: 1.0
    position_tolerance: 0.01
    orientation_tolerance: 0.05
    max_linear_velocity: 0.2
    max_angular_velocity: 0.5

  # 7. Bravo end-effector compliant pose: its setpoint is the admittance
  # controller's deformed pose (libuvms/force), written every tick.
  - name: bravo_ee_compliant_pose
    type: pose
    frame: bravo_probe_tip
    components: pose
    enabled: false
    gain: 1.0
    position_tolerance: 0.005
    orientation_tolerance: 0.05
    max_linear_velocity: 0.2
    max_angular_velocity: 0.5
