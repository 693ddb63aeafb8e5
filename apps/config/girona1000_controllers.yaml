# Joint controllers of the Girona1000's arms (libuvms/control
# ControllerManager). None runs until the mission starts it; a switch that
# would leave two controllers commanding the same joint is refused.
#
# Bravo gains and constraints: reference/girona1000/config/bravo/ros_control.yaml
# (joint_trajectory_controller; joints girona1000/bravo/jointN = bravo_jointN,
# i_clamp_min/max -1/1 = i_clamp 1). ECA figures are ESTIMATES (no public
# data): the Bravo's structure, scaled to a slower arm (0.3 rad/s).

controllers:
  # Fed by the task-priority solver (its joint velocities, zeta order).
  bravo_velocity:
    type: JointGroupVelocityController
    joints: [bravo_joint1, bravo_joint2, bravo_joint3, bravo_joint4, bravo_joint5, bravo_joint6]
  eca_velocity:
    type: JointGroupVelocityController
    joints: [eca_joint1, eca_joint2, eca_joint3, eca_joint4]

  # Fold and unfold (girona1000_trajectories.yaml).
  bravo_trajectory:
    type: JointTrajectoryController
    joints: [bravo_joint1, bravo_joint2, bravo_joint3, bravo_joint4, bravo_joint5, bravo_joint6]
    gains:
      bravo_joint1: {p: 5.0, i: 0.0, d: 0.0, i_clamp: 1.0}
      bravo_joint2: {p: 5.0, i: 0.0, d: 0.0, i_clamp: 1.0}
      bravo_joint3: {p: 5.0, i: 0.0, d: 0.0, i_clamp: 1.0}
      bravo_joint4: {p: 5.0, i: 0.0, d: 0.0, i_clamp: 1.0}
      bravo_joint5: {p: 5.0, i: 0.0, d: 0.2, i_clamp: 1.0}
      bravo_joint6: {p: 5.0, i: 0.0, d: 0.2, i_clamp: 1.0}
    constraints:
      # The reference's 0.5 s, plus 1.5 s: with the wrist joints' derivative
      # gain the arm rings for about a second after the unfold's last
      # waypoint (0.4 rad/s to rest) before every joint is below 0.001 rad/s.
      goal_time: 2.0
      stopped_velocity_tolerance: 0.001
      bravo_joint1: {trajectory: 0.05, goal: 0.05}
      bravo_joint2: {trajectory: 0.05, goal: 0.05}
      bravo_joint3: {trajectory: 0.05, goal: 0.05}
      bravo_joint4: {trajectory: 0.05, goal: 0.05}
      bravo_joint5: {trajectory: 0.05, goal: 0.05}
      bravo_joint6: {trajectory: 0.05, goal: 0.05}
    max_points: 32
  eca_trajectory:
    type: JointTrajectoryController
    joints: [eca_joint1, eca_joint2, eca_joint3, eca_joint4]
    gains:
      eca_joint1: {p: 2.0, i: 0.0, d: 0.0, i_clamp: 0.3}
      eca_joint2: {p: 2.0, i: 0.0, d: 0.0, i_clamp: 0.3}
      eca_joint3: {p: 2.0, i: 0.0, d: 0.0, i_clamp: 0.3}
      eca_joint4: {p: 2.0, i: 0.0, d: 0.0, i_clamp: 0.3}
    constraints:
      goal_time: 1.0
      stopped_velocity_tolerance: 0.005
      eca_joint1: {trajectory: 0.08, goal: 0.05}
      eca_joint2: {trajectory: 0.08, goal: 0.05}
      eca_joint3: {trajectory: 0.08, goal: 0.05}
      eca_joint4: {trajectory: 0.08, goal: 0.05}
    max_points: 32

  # The magnet piston: the device servos position (0 retracted, 0.08 m
  # extended); "at setpoint" within 2 mm (ESTIMATE).
  eca_piston_position:
    type: JointPositionController
    joint: eca_piston
    interface: position
    tolerance: 0.002
