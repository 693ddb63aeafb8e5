# uvms::emulators — the devices of the vehicle emulated on their real wire
# protocols (DroneCAN ESCs and CiA 402 drives over slcan on pseudo-terminals,
# the Bravo 7 and its FT sensor over BPL on UDP, the navigation sensors and
# the CP meter in their formats on ptys or UDP, the camera as raw RTP video
# on UDP), fed by the plant through
# small interfaces, with fault injection on the wire; uvms_emulator serves
# the simulator's plant through them.
uvms_library(uvms_emulators ALIAS emulators
  SOURCES
    bravo_arm_emulator.cpp
    bravo_ft_emulator.cpp
    camera_streamer.cpp
    canopen_object_dictionary.cpp
    cia402_drive_emulator.cpp
    cp_meter_emulator.cpp
    device_plants.cpp
    dronecan_esc_emulator.cpp
    fault_schedule.cpp
    nav_sensor_emulator.cpp
    navigation_emulator.cpp
    pty_port.cpp
    stream_output.cpp
  DEPS uvms::drivers uvms::nav uvms::cp uvms::camera uvms::transports uvms::core)
