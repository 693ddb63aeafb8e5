# The cathodic-protection survey (Figs. 7-8 of the paper): six phases in a
# Sequence with memory. Each phase is a Fallback whose second child is the
# phase's recovery under ForceFailure: the recovery runs (safe retreat, magnet
# released, surface) and the mission still reports failure. Each phase runs
# under a ReactiveSequence behind DevicesHealthy, the reactive health check:
# a device fault latched by the control tick halts the phase at the next tree
# tick and starts the recovery (docs/reliability.md, "Safe state per phase").
include: [arms.yaml, docking.yaml, probing.yaml, undocking.yaml]
main_tree: CpSurvey
trees:
  CpSurvey:
    ports:
      feedforward_factor: {type: double, default: 1.0}
      contact_force: {type: double, default: 20.0}
      contact_threshold: {type: double, default: -0.15}
    root:
      type: Sequence
      name: mission
      children:
        - type: Fallback
          name: localize
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - type: Sequence
                  children:
                    - {type: SetPhase, ports: {phase: localize}}
                    - type: RetryUntilSuccessful
                      ports: {num_attempts: 3}
                      children:
                        - {type: LocalizeStructure, ports: {attach: "{attach}", probes: "{probes}", timeout: 60}}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: approach
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - type: Sequence
                  children:
                    - {type: SetPhase, ports: {phase: approach}}
                    - {type: SubTree, tree: UnfoldArms}
                    # The vehicle follows the ECA end-effector task from here:
                    # the station-keeping position task would pin it in place.
                    - {type: SwitchTasks, ports: {disable: auv_position}}
                    - type: GoToPose
                      name: approach_structure
                      ports: {task: eca_ee_pose, target: "{attach}", offset: [0, 0, -0.6],
                              position_tolerance: 0.1, orientation_tolerance: 0.15, timeout: 120}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: dock
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - type: SubTree
                  tree: Docking
                  ports: {attach: "{attach}", docked: "{docked}", contact_threshold: "{contact_threshold}"}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: probe
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - type: SubTree
                  tree: Probing
                  ports: {probes: "{probes}", docked: "{docked}", force: "{contact_force}",
                          feedforward_factor: "{feedforward_factor}"}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: undock
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - {type: SubTree, tree: Undocking, ports: {docked: "{docked}"}}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: surface
          children:
            - type: ReactiveSequence
              children:
                - {type: DevicesHealthy}
                - type: Sequence
                  children:
                    - {type: SetPhase, ports: {phase: surface}}
                    - {type: SubTree, tree: FoldArms}
                    - {type: Surface, ports: {depth: 0.5, timeout: 180}}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}

  # Safe retreat from any phase (docs/reliability.md, "Safe state per
  # phase"): arm tasks off; the probe withdrawn first (the Bravo folds while
  # the magnet still holds the vehicle and the thrusters balance the probe's
  # reaction; a Bravo with a latched fault refuses at once and stays where
  # its own firmware holds it); then the magnet released if it holds
  # (MagnetAttached), retried and never hidden: each attempt first waits for
  # the piston's device to report ok and clears its latch (the mission's
  # explicit decision to use it again), and a release that fails every
  # attempt fails the recovery there, with the vehicle still on the
  # structure and the arms not moved. Released (or free), every DOF back in
  # velocity control, the piston stowed, an arm whose device reports ok
  # again cleared so that it can fold, the arms folded and the vehicle
  # surfaces (under a latched fault the thrusters are off while free and the
  # positively buoyant vehicle floats up). A refused switch or a stalled fold
  # does not stop the ascent.
  Abort:
    root:
      type: Sequence
      children:
        - {type: SetPhase, ports: {phase: abort}}
        - type: ForceSuccess
          children:
            - {type: SwitchTasks, ports: {disable: "eca_ee_pose, bravo_ee_pose, bravo_ee_compliant_pose, auv_velocity"}}
        - {type: AnchorPose, ports: {anchored: false}}
        # The probe is withdrawn while the magnet holds only when the
        # thrusters can balance the Bravo's motion: without them, or without
        # the navigation's velocity that their loops balance it with, the
        # withdrawal itself tips the magnet off (the fault matrix and the
        # hil bus-drop run), so the magnet is released first, the probe
        # still pressing, and the Bravo folds with the arms after it.
        - type: ForceSuccess
          children:
            - type: Sequence
              children:
                - {type: ClearFault, ports: {device: thrusters, timeout: 0.1}}
                - {type: ClearFault, ports: {device: navigation, timeout: 0.1}}
                - type: FollowManipulatorTrajectory
                  name: withdraw_probe
                  ports: {arm: bravo, trajectory: bravo_fold, timeout: 90, slow_start: true}
        # Only a magnet that holds is released: free-swimming (nothing
        # attached, or released already) the recovery goes on at once, even
        # with the piston's device lost.
        - type: Fallback
          name: release_magnet
          children:
            - {type: Inverter, children: [{type: MagnetAttached}]}
            - type: RetryUntilSuccessful
              ports: {num_attempts: 3}
              children:
                - type: Sequence
                  children:
                    - {type: ClearFault, ports: {device: eca_piston, timeout: 10}}
                    - {type: RetractMagnet}
        # Free, the vehicle flies on its velocity loops again. Not before:
        # on the structure the docked mode (heave loop, held trim on the
        # others) holds it, as while probing, and loops on a drifting
        # velocity estimate (the DVL lost) would push it off the magnet.
        - {type: SetVehicleControlMode, ports: {velocity_dofs: "surge, sway, heave, yaw"}}
        # The piston stowed if it can be: after a release it is in already;
        # free-swimming with it out (a fault before the attachment) it comes
        # in now, and a lost piston is not waited for.
        - type: ForceSuccess
          name: stow_piston
          children:
            - type: Sequence
              children:
                - {type: ClearFault, ports: {device: eca_piston, timeout: 0.1}}
                - {type: RetractMagnet}
        - {type: ForceSuccess, children: [{type: ClearFault, ports: {device: bravo, timeout: 0.1}}]}
        - {type: ForceSuccess, children: [{type: ClearFault, ports: {device: eca_joint1, timeout: 0.1}}]}
        - {type: ForceSuccess, children: [{type: SubTree, tree: FoldArms}]}
        - {type: Surface, ports: {depth: 0.5, timeout: 180}}
