# Folding and unfolding of both arms (Fig. 11 of the paper): each arm follows
# its predefined trajectory (apps/config/girona1000_trajectories.yaml) on its
# trajectory controller, then control returns to the task-priority solver
# through the joint-group velocity controllers.
trees:
  UnfoldArms:
    root:
      type: Sequence
      children:
        - {type: FollowManipulatorTrajectory, ports: {arm: eca, trajectory: eca_unfold, timeout: 60}}
        - {type: FollowManipulatorTrajectory, ports: {arm: bravo, trajectory: bravo_unfold, timeout: 60}}
        - type: SwitchControllers
          ports: {start: "eca_velocity, bravo_velocity", stop: "eca_trajectory, bravo_trajectory"}
  FoldArms:
    root:
      type: Sequence
      children:
        - {type: SwitchTasks, ports: {disable: "eca_ee_pose, bravo_ee_pose, bravo_ee_compliant_pose"}}
        # From wherever the arms are: after a detachment in the recovery they
        # may be far from where the fold's first segment was timed for.
        - {type: FollowManipulatorTrajectory, ports: {arm: bravo, trajectory: bravo_fold, timeout: 90, slow_start: true}}
        - {type: FollowManipulatorTrajectory, ports: {arm: eca, trajectory: eca_fold, timeout: 90, slow_start: true}}
