# bt_run demo: a guarded approach with a recovery (tests/mission/bt/test_bt_tools.py
# pins its trace; the expected lines are derived in that file).
main_tree: Demo
trees:
  Demo:
    root:
      type: Fallback
      name: mission
      children:
        - type: ReactiveSequence
          name: guarded
          children:
            - {type: ScriptedCondition, name: battery_ok, ports: {statuses: "SUCCESS,SUCCESS,FAILURE"}}
            - type: Timeout
              ports: {seconds: 1.0}
              children:
                - {type: ScriptedAction, name: approach, ports: {statuses: RUNNING}}
        - {type: ScriptedAction, name: surface, ports: {statuses: "RUNNING,SUCCESS"}}
