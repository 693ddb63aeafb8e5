# Probing (Fig. 12): pop each setpoint of the stack; go to a pre-pose 10 cm
# in front of it, touch it with the compliant pose task and the adaptive
# admittance until pose and force are within tolerance, hold the touch while
# the CP meter's potential settles and record it (RecordCpReading: a reading
# that does not settle, e.g. a tip resting on the coating, fails the touch),
# retreat. The touch is retried once; the magnet attachment is checked
# reactively while touching. RecordCpReading's window, drift, spread and
# timeout: docs/cp_survey.md says why (ESTIMATES against the simulated
# meter's 1 mV of noise at 10 readings a second).
# RepeatUntilFailure ends when PopSetpoint finds the stack empty, or with the
# first point whose touches all failed, which goes back on the stack: the
# loop alone cannot tell the two apart (a failed last touch used to leave the
# stack empty and pass). The phase succeeds only if every point was consumed
# and the vehicle is still attached.
trees:
  Probing:
    ports:
      probes: {type: pose_stack, direction: inout}
      docked: {type: pose, direction: input}
      force: {type: double, default: 20.0}
      feedforward_factor: {type: double, default: 1.0}
    root:
      type: Sequence
      children:
        - {type: SetPhase, ports: {phase: probe}}
        - {type: TareForceSensor}
        - {type: SetFeedForward, ports: {factor: "{feedforward_factor}"}}
        - type: RepeatUntilFailure
          children:
            - type: Sequence
              children:
                - {type: PopSetpoint, ports: {stack: "{probes}", setpoint: "{point}"}}
                - type: Fallback
                  children:
                    - type: RetryUntilSuccessful
                      ports: {num_attempts: 2}
                      children:
                        - type: ReactiveSequence
                          children:
                            - {type: IsAttached, ports: {docked_pose: "{docked}", max_drift: 0.15}}
                            - type: Sequence
                              children:
                                - type: GoToPose
                                  name: pre_touch
                                  ports: {task: bravo_ee_pose, target: "{point}", offset: [0, 0, -0.1], timeout: 40}
                                - {type: GoToCompliantPose, ports: {target: "{point}", force: "{force}", timeout: 40, end_contact: false}}
                                - {type: RecordCpReading, ports: {window: 1.0, max_drift: 0.002, max_spread: 0.003, timeout: 10}}
                                - type: GoToPose
                                  name: retreat
                                  ports: {task: bravo_ee_pose, target: "{point}", offset: [0, 0, -0.1], timeout: 30}
                    # Every touch failed: the point goes back, and the loop ends.
                    - type: ForceFailure
                      children:
                        - {type: PushSetpoint, ports: {stack: "{probes}", setpoint: "{point}"}}
        - {type: IsSetpointsStackEmpty, ports: {stack: "{probes}"}}
        - {type: IsAttached, ports: {docked_pose: "{docked}", max_drift: 0.15}}
