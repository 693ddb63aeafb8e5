# The cathodic-protection survey (Figs. 7-8 of the paper): six phases in a
# Sequence with memory. Each phase is a Fallback whose second child is the
# phase's recovery under ForceFailure: the recovery runs (safe retreat, magnet
# released, surface) and the mission still reports failure.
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
            - type: SubTree
              tree: Docking
              ports: {attach: "{attach}", docked: "{docked}", contact_threshold: "{contact_threshold}"}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: probe
          children:
            - type: SubTree
              tree: Probing
              ports: {probes: "{probes}", docked: "{docked}", force: "{contact_force}",
                      feedforward_factor: "{feedforward_factor}"}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Fallback
          name: undock
          children:
            - {type: SubTree, tree: Undocking, ports: {docked: "{docked}"}}
            - {type: ForceFailure, children: [{type: SubTree, tree: Abort}]}
        - type: Sequence
          name: surface
          children:
            - {type: SetPhase, ports: {phase: surface}}
            - {type: SubTree, tree: FoldArms}
            - {type: Surface, ports: {depth: 0.5, timeout: 180}}

  # Safe retreat from any phase: arm tasks off, every DOF back in velocity
  # control, magnet in, fold the arms, surface. Only the ascent itself can
  # fail the abort: a refused switch or a stalled fold does not stop it.
  Abort:
    root:
      type: Sequence
      children:
        - {type: SetPhase, ports: {phase: abort}}
        - type: ForceSuccess
          children:
            - {type: SwitchTasks, ports: {disable: "eca_ee_pose, bravo_ee_pose, bravo_ee_compliant_pose, auv_velocity"}}
        - {type: SetVehicleControlMode, ports: {velocity_dofs: "surge, sway, heave, yaw"}}
        - {type: AnchorPose, ports: {anchored: false}}
        - {type: ForceSuccess, children: [{type: RetractMagnet}]}
        - {type: ForceSuccess, children: [{type: SubTree, tree: FoldArms}]}
        - {type: Surface, ports: {depth: 0.5, timeout: 180}}
