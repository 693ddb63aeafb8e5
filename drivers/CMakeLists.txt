# drivers — thin I/O to the world, one library per seam. Each folder lists its
# sources under the library they belong to:
#   uvms::transports  byte and CAN transports (serial port, UDP, SocketCAN,
#                     slcan), their configuration, the CAN bus fan-out and
#                     candump logs                      can/, serial/, common/
#   uvms::drivers     the device drivers over them: Reach Bravo 7 (BPL),
#                     DroneCAN thrusters, CiA 402 drives can/, serial/, common/
#   uvms::vision      camera model, AprilTag detection and frame
#                     recordings                        vision/
#   uvms::camera      the camera drivers: OpenCV capture, Aravis (GigE
#                     Vision), the camera source YAML   camera/
#   uvms::hardware    every real device built from the hardware YAML hardware/
#   uvms::cp          the CP probe's meter: line format and driver cp/
#   uvms::sim         the simulator behind the same device interfaces  sim/
#   uvms::emulators   the devices emulated on their wires, over a plant  sim/emulators/
# The device interfaces themselves are header-only (drivers/interfaces), so
# the mission depends on no driver library for them.
uvms_library(uvms_transports ALIAS transports DEPS uvms::core)
uvms_library(uvms_drivers ALIAS drivers DEPS uvms::transports uvms::core)

add_subdirectory(common)
add_subdirectory(can)
add_subdirectory(serial)
add_subdirectory(vision)
add_subdirectory(camera)  # uvms::camera, its own target (drivers/camera/CMakeLists.txt)
add_subdirectory(hardware)
add_subdirectory(sim)
add_subdirectory(nav)  # uvms::nav, its own target (drivers/nav/CMakeLists.txt)
add_subdirectory(cp)  # uvms::cp, on uvms::nav's framer (drivers/cp/CMakeLists.txt)
