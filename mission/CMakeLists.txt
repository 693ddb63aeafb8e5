# uvms::bt — the behaviour-tree interpreter (knows nothing about the robot);
# uvms::mission_nodes — the mission nodes over the robot interfaces (nodes/;
# no control stack, so bt_check and the node tests need nothing else);
# uvms::mission — the vehicle runtime that implements the robot over the
# control stack (runtime/).
add_subdirectory(bt)
add_subdirectory(nodes)
uvms_library(uvms_mission ALIAS mission DEPS uvms::mission_nodes uvms::bt uvms::vision uvms::core
  Threads::Threads)
add_subdirectory(runtime)
