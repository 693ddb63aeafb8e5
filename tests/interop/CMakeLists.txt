# Interop tests: our binaries against independent implementations.
uvms_pytest(interop_uvms_kin_vs_pinocchio FILE test_uvms_kin_pinocchio.py
  ARGS --uvms-kin $<TARGET_FILE:uvms_kin>)

# Telemetry: logs written through uvms_telemetry read back by the Python lcm
# package; the report tool on a scripted mission log.
uvms_pytest(interop_telemetry_log FILE test_telemetry_log.py)
if(TEST interop_telemetry_log)
  set_property(TEST interop_telemetry_log APPEND PROPERTY ENVIRONMENT
    "UVMS_TELEMETRY_LOG_WRITER=$<TARGET_FILE:telemetry_log_writer>"
    "UVMS_LCM_PYTHON=${UVMS_LCM_PYTHON_DIR}")
endif()
foreach(report uvms_report uvms_cp_report)
  uvms_pytest(interop_${report} FILE test_${report}.py)
  if(TEST interop_${report})
    set_property(TEST interop_${report} APPEND PROPERTY ENVIRONMENT
      "UVMS_TELEMETRY_SCRIPTED_MISSION=$<TARGET_FILE:telemetry_scripted_mission>"
      "UVMS_LCM_PYTHON=${UVMS_LCM_PYTHON_DIR}")
  endif()
endforeach()
uvms_pytest(interop_lcm_spy_types FILE test_lcm_spy.py)
if(TEST interop_lcm_spy_types)
  set_property(TEST interop_lcm_spy_types APPEND PROPERTY ENVIRONMENT
    "UVMS_TELEMETRY_LOG_WRITER=$<TARGET_FILE:telemetry_log_writer>")
endif()

# Hardware drivers (issue 11): our codecs and drivers against independent
# peers — bplsdk (Blueprint Lab's bplprotocol) and a cobs + crcmod codec,
# python-can's slcan interface and log reader, the dronecan package, and a
# canopen LocalNode drive, over pseudo-terminals and UDP on 127.0.0.1.
add_executable(hw_codec_tool hw_codec_tool.cpp)
target_link_libraries(hw_codec_tool PRIVATE uvms::drivers)
uvms_target_warnings(hw_codec_tool)
uvms_pytest(interop_bpl_codec FILE test_bpl_codec.py
  ARGS --hw-codec-tool $<TARGET_FILE:hw_codec_tool>)
uvms_pytest(interop_bravo_udp_fake_arm FILE test_bravo_udp.py
  ARGS --uvms-hw $<TARGET_FILE:uvms_hw>)
uvms_pytest(interop_slcan_python_can FILE test_slcan_candump.py
  ARGS --hw-codec-tool $<TARGET_FILE:hw_codec_tool>)
uvms_pytest(interop_dronecan_thrusters FILE test_dronecan_thrusters.py
  ARGS --uvms-hw $<TARGET_FILE:uvms_hw>)
uvms_pytest(interop_cia402_canopen FILE test_cia402_canopen.py
  ARGS --uvms-hw $<TARGET_FILE:uvms_hw>)
# The device emulators (issue 20): uvms_emulator against the canopen and
# dronecan packages, bplsdk, pynmea2 and dolfyn, and our own drivers against
# the whole emulated vehicle: uvms_hw list, the CP meter's driver
# (cp_meter_tool, below) and the navigation (nav_wire_tool).
add_executable(nav_wire_tool nav_wire_tool.cpp)
target_link_libraries(nav_wire_tool PRIVATE uvms::hardware uvms_app_common)
uvms_target_warnings(nav_wire_tool)
uvms_pytest(interop_uvms_emulator FILE test_uvms_emulator.py
  ARGS --uvms-emulator $<TARGET_FILE:uvms_emulator> --uvms-hw $<TARGET_FILE:uvms_hw>)
if(TEST interop_uvms_emulator)
  set_property(TEST interop_uvms_emulator APPEND PROPERTY ENVIRONMENT
    "UVMS_NAV_WIRE_TOOL=$<TARGET_FILE:nav_wire_tool>"
    "UVMS_CP_METER_TOOL=$<TARGET_FILE:cp_meter_tool>")
endif()
# The emulator's camera stream (raw RTP video on UDP) read by gst-launch-1.0,
# and uvms_hw camera detecting the scenario's tags on it.
uvms_pytest(interop_camera_stream_gstreamer FILE test_camera_stream.py
  ARGS --uvms-emulator $<TARGET_FILE:uvms_emulator> --uvms-hw $<TARGET_FILE:uvms_hw>)

# Task priority (issue 3): uvms_tp against numpy on Pinocchio's kinematics.
uvms_pytest(interop_uvms_tp_vs_numpy FILE test_uvms_tp_numpy.py)
if(TEST interop_uvms_tp_vs_numpy)
  set_property(TEST interop_uvms_tp_vs_numpy APPEND PROPERTY ENVIRONMENT
    "UVMS_TP=$<TARGET_FILE:uvms_tp>")
endif()

# Navigation drivers (issue 17): our NMEA codecs against pynmea2, our PD0
# decoder against dolfyn's RDI reader on recordings generated in Python, and
# the navigation recordings our NavSampleRecorder writes against both.
add_executable(nav_codec_tool nav_codec_tool.cpp)
target_link_libraries(nav_codec_tool PRIVATE uvms::nav)
uvms_target_warnings(nav_codec_tool)
foreach(peer nmea_pynmea2 pd0_dolfyn nav_recording)
  uvms_pytest(interop_${peer} FILE test_${peer}.py)
  if(TEST interop_${peer})
    set_property(TEST interop_${peer} APPEND PROPERTY ENVIRONMENT
      "UVMS_NAV_CODEC_TOOL=$<TARGET_FILE:nav_codec_tool>")
  endif()
endforeach()

# The CP probe's meter (issue 19): our line encoder and driver against
# pynmea2 (which writes and parses NMEA 0183 XDR sentences) over a
# pseudo-terminal driven with pyserial.
add_executable(cp_meter_tool cp_meter_tool.cpp)
target_link_libraries(cp_meter_tool PRIVATE uvms::cp)
uvms_target_warnings(cp_meter_tool)
uvms_pytest(interop_cp_meter_pynmea2 FILE test_cp_meter_pynmea2.py)
if(TEST interop_cp_meter_pynmea2)
  set_property(TEST interop_cp_meter_pynmea2 APPEND PROPERTY ENVIRONMENT
    "UVMS_CP_METER_TOOL=$<TARGET_FILE:cp_meter_tool>")
endif()
