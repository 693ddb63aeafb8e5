# Undocking (Fig. 10): velocity control back on every DOF, hold the docked
# pose, retract the magnet, back away; swimming again, the loops update the
# trim again.
trees:
  Undocking:
    ports:
      docked: {type: pose, direction: input}
    root:
      type: Sequence
      children:
        - {type: SetPhase, ports: {phase: undock}}
        - {type: SwitchTasks, ports: {disable: "bravo_ee_pose, bravo_ee_compliant_pose, eca_ee_pose, auv_velocity"}}
        - {type: SetVehicleControlMode, ports: {velocity_dofs: "surge, sway, heave, yaw"}}
        - {type: AnchorPose, ports: {anchored: false}}
        - {type: GoToPose, name: hold, ports: {task: auv_position, target: "{docked}", position_tolerance: 0.3, timeout: 20}}
        - {type: RetractMagnet}
        - type: GoToPose
          name: back_off
          ports: {task: auv_position, target: "{docked}", offset: [-1.5, 0, 0], position_tolerance: 0.3, timeout: 60}
        - {type: HoldTrim, ports: {held: false}}
