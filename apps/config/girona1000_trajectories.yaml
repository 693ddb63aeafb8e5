# Predefined arm trajectories for the JointTrajectoryController
# (libuvms/control). Each starts from wherever the arm is when it is sent and
# reaches its first waypoint at that waypoint's time_from_start [s];
# positions [rad], velocities [rad/s], joints as in girona1000.urdf. The
# loader checks every waypoint, and the spline between consecutive ones,
# against the URDF's position and velocity limits.

trajectories:
  # Reach Bravo 7: the waypoints of reference/girona1000/config/bravo/
  # predefined_motions.yaml ("unfold", "fold"; joints girona1000/bravo/jointN
  # = bravo_jointN), with two changes:
  #  * twice the reference's times and half its waypoint velocities (the same
  #    path at half speed): at the reference timing the splines reach
  #    0.86 rad/s, beyond the 0.5 rad/s velocity limit estimated in our URDF;
  #    at half speed they peak at 0.43 rad/s;
  #  * the folded bravo_joint1 is -3.10, not the reference's -3.11, which is
  #    outside that joint's limit [-3.1, 3.1] (scenarios/girona1000_vectorial.scn).
  bravo_unfold:
    joints: [bravo_joint1, bravo_joint2, bravo_joint3, bravo_joint4, bravo_joint5, bravo_joint6]
    points:
      - positions: [-3.10, -0.05, -1.51, -1.57, -3.1, 1.9]
        velocities: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        time_from_start: 2.0
      - positions: [-2.12, 0.370, -0.97, -1.41, -2.61, 2.035]
        velocities: [0.05, 0.05, 0.05, 0.05, 0.05, 0.05]
        time_from_start: 6.0
      - positions: [-1.53, 0.824, -0.72, -1.70, -1.61, 0.358]
        velocities: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        time_from_start: 12.0
  bravo_fold:
    joints: [bravo_joint1, bravo_joint2, bravo_joint3, bravo_joint4, bravo_joint5, bravo_joint6]
    points:
      - positions: [-1.53, 0.824, -0.72, -1.70, -1.61, 0.358]
        velocities: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        time_from_start: 12.0
      - positions: [-2.12, 0.370, -0.97, -1.41, -2.61, 2.035]
        velocities: [-0.05, -0.05, -0.05, 0.05, -0.05, 0.05]
        time_from_start: 20.0
      - positions: [-3.10, -0.05, -1.51, -1.57, -3.1, 1.9]
        velocities: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        time_from_start: 30.0

  # ECA 5E Micro: ESTIMATES. No public data gives its stowed or working pose;
  # these are designed on our estimated kinematics (girona1000.urdf) and must
  # be replaced by the real arm's:
  #  * folded [0, -0.90, 2.55, -1.65]: upper arm down and forward, forearm
  #    folded back up over it, wrist level; compact under the bow, every link
  #    below the arm's mount on the hull, at least 0.05 rad inside each limit;
  #  * unfolded [0, -0.30, 0.60, -0.30]: arm reaching forward at shoulder
  #    height with the elbow bent 0.6 rad (away from the stretched-arm
  #    singularity), the docking pose the ECA end-effector task starts from;
  #  * in between, a midway waypoint moving at the average rate of the whole
  #    motion.
  #  * the folds (both arms) give their first waypoint 10-12 s: they start
  #    from wherever the task-priority solver left the arm, up to about
  #    3 rad from the unfolded pose, which the trajectory controller accepts
  #    only if it is reachable within the joints' velocity limits. joint2 + joint3 + joint4 = 0 at every waypoint, so the magnet
  #    keeps facing forward. The splines peak at 0.22 rad/s (limit 0.3).
  eca_unfold:
    joints: [eca_joint1, eca_joint2, eca_joint3, eca_joint4]
    points:
      - positions: [0.0, -0.90, 2.55, -1.65]
        velocities: [0.0, 0.0, 0.0, 0.0]
        time_from_start: 2.0
      - positions: [0.0, -0.60, 1.575, -0.975]
        velocities: [0.0, 0.05, -0.1625, 0.1125]
        time_from_start: 8.0
      - positions: [0.0, -0.30, 0.60, -0.30]
        velocities: [0.0, 0.0, 0.0, 0.0]
        time_from_start: 14.0
  eca_fold:
    joints: [eca_joint1, eca_joint2, eca_joint3, eca_joint4]
    points:
      - positions: [0.0, -0.30, 0.60, -0.30]
        velocities: [0.0, 0.0, 0.0, 0.0]
        time_from_start: 10.0
      - positions: [0.0, -0.60, 1.575, -0.975]
        velocities: [0.0, -0.05, 0.1625, -0.1125]
        time_from_start: 16.0
      - positions: [0.0, -0.90, 2.55, -1.65]
        velocities: [0.0, 0.0, 0.0, 0.0]
        time_from_start: 22.0
