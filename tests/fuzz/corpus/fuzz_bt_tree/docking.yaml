# Docking (Fig. 9): magnet out, the ECA end-effector to a pre-pose in front of
# the attach point, then towards a goal 0.15 m behind the attach setpoint
# until the impact shows as a sudden drop of the surge velocity (the goal
# lies inside the structure so that the vehicle still moves at about
# gain x 0.15 m = 7.5 cm/s when it touches: aimed at the surface itself, the
# proportional approach would crawl in and the impact would not show);
# then the trim held (what the velocity loops spent against the current on
# the way in, before the impact and the pull load them), the attachment test
# (a backwards push with the vehicle velocity task) and finally surge, sway
# and yaw velocity control off (heave stays; the three apply the held trim)
# and the vehicle velocity task holding the vehicle still for the arm tasks.
trees:
  Docking:
    ports:
      attach: {type: pose, direction: input}
      docked: {type: pose, direction: output}
      # [m/s^2] the filtered surge derivative below which the magnet hit the
      # surface: the proportional approach decelerates at about gain^2 x
      # distance (0.04 m/s^2 near the surface), an impact at over 0.3.
      contact_threshold: {type: double, default: -0.15}
    root:
      type: Sequence
      children:
        - {type: SetPhase, ports: {phase: dock}}
        # A retry after a failed attachment measures the trim afresh.
        - {type: HoldTrim, ports: {held: false}}
        - {type: ExtendMagnet}
        - {type: SwitchTasks, ports: {disable: auv_position}}
        - type: GoToPose
          name: pre_dock
          ports: {task: eca_ee_pose, target: "{attach}", offset: [0, 0, -0.3],
                  position_tolerance: 0.05, orientation_tolerance: 0.1, timeout: 90}
        - type: Timeout
          ports: {seconds: 40}
          children:
            - type: ReactiveFallback
              children:
                - {type: MagnetContactDetected, ports: {threshold: "{contact_threshold}"}}
                - type: ForceFailure
                  children:
                    - {type: GoToPose, name: dock, ports: {task: eca_ee_pose, target: "{attach}", offset: [0, 0, 0.08], timeout: 40}}
        - {type: HoldTrim}
        # The end-effector goal lies inside the structure: released before
        # the pull test, or the arm would keep pressing the magnet in.
        - {type: SwitchTasks, ports: {disable: eca_ee_pose}}
        # A gentle pull (the surge loop then pulls about 10 N): the pull acts
        # at the vehicle, 0.4 m from the magnet's axis, and tips the magnet
        # with it. A magnet that let go would drift 9 cm in the 3 s.
        - {type: TestAttachment, ports: {surge_velocity: -0.03, duration: 3, max_drift: 0.05}}
        - {type: RecordVehiclePose, ports: {pose: "{docked}"}}
        # Docked: the arms work relative to the structure as the vehicle is
        # now; the navigation's drift (no position aiding down here) must not
        # move the probe off its points.
        - {type: AnchorPose, ports: {anchored: true}}
        - {type: SetVehicleControlMode, ports: {velocity_dofs: heave}}
        # Docked, the vehicle must not move: the vehicle velocity task at
        # zero, above the arm tasks, leaves the Bravo's motion to its joints
        # (else the solver would heave the vehicle, twisting the magnet).
        - {type: SwitchTasks, ports: {disable: auv_heading, enable: auv_velocity}}
