# uvms::bt — the behaviour-tree interpreter (knows nothing about the robot);
# uvms::mission — the mission nodes bound to the robot (nodes/) and the
# vehicle runtime that implements the robot over the control stack (runtime/).
add_subdirectory(bt)
uvms_library(uvms_mission ALIAS mission DEPS uvms::bt uvms::vision uvms::core)
add_subdirectory(nodes)
add_subdirectory(runtime)
