uvms_gtest(telemetry_config_test SOURCES telemetry_config_test.cpp DEPS uvms::telemetry)
uvms_gtest(telemetry_publisher_test SOURCES telemetry_publisher_test.cpp
  DEPS uvms::telemetry uvms_lcmtypes PkgConfig::LCM)

# Helpers the interop tests (tests/interop/test_telemetry_*.py) run: they
# write logs through the publisher for the Python `lcm` package to read.
add_executable(telemetry_log_writer telemetry_log_writer.cpp)
target_link_libraries(telemetry_log_writer PRIVATE uvms::telemetry uvms_app_common)
uvms_target_warnings(telemetry_log_writer)
add_executable(telemetry_scripted_mission telemetry_scripted_mission.cpp)
target_link_libraries(telemetry_scripted_mission PRIVATE uvms::telemetry uvms_app_common)
uvms_target_warnings(telemetry_scripted_mission)
uvms_gtest(bt_telemetry_observer_test SOURCES bt_telemetry_observer_test.cpp
  DEPS uvms::telemetry uvms::bt uvms_lcmtypes PkgConfig::LCM)
