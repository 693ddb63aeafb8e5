# uvms::bt — the behaviour-tree interpreter: nodes, composites, decorators,
# typed blackboard, YAML loader, static analysis, observers, record/replay.
# It knows nothing about the robot (docs/behavior-trees.md).
uvms_library(uvms_bt ALIAS bt
  SOURCES
    analysis.cpp
    bindings.cpp
    blackboard.cpp
    check.cpp
    composites.cpp
    decorators.cpp
    document.cpp
    dot.cpp
    expansion.cpp
    factory.cpp
    node.cpp
    node_reference.cpp
    port.cpp
    recorder.cpp
    replay.cpp
    scripted_leaves.cpp
    status.cpp
    trace_observer.cpp
    tree.cpp
    tree_context.cpp
    types.cpp
  DEPS uvms::config yaml-cpp)
