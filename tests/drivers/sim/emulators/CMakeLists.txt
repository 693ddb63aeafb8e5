# The emulated devices against our own drivers over the real transports
# (slcan on a pseudo-terminal, BPL on UDP over 127.0.0.1, NMEA and PD0
# streams into our navigation and CP meter drivers), and the
# emulators' own parts.
foreach(unit dronecan_esc_emulator cia402_drive_emulator bravo_arm_emulator bravo_ft_emulator
    fault_schedule canopen_object_dictionary pty_port rate_timer delay_line faulty_output
    device_plants stream_output nav_sensor_emulator navigation_emulator cp_meter_emulator)
  uvms_gtest(${unit}_test SOURCES ${unit}_test.cpp DEPS uvms::emulators)
endforeach()
# The emulator's camera stream received by the vehicle's camera driver over
# 127.0.0.1, the tags detected on what arrived.
uvms_gtest(camera_streamer_test SOURCES camera_streamer_test.cpp
  DEPS uvms::emulators uvms::camera uvms::sim)
