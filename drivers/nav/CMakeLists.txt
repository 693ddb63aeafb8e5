# uvms::nav — navigation sensor drivers: a VectorNav $VNYMR IMU, Teledyne
# PD0/PD6 DVLs and NMEA 0183 AHRS, GPS, depth and INS drivers over the byte
# transports (uvms::transports), the suite of them behind NavigationSensors,
# and navigation recordings (their writer, reader and sample recorder).
# Its own library: it needs the transports, none of the device drivers.
uvms_library(uvms_nav ALIAS nav
  SOURCES
    nmea_framer.cpp
    nmea_messages.cpp
    pd0.cpp
    pd0_encoder.cpp
    pd6.cpp
    nav_sensor_config.cpp
    dvl_driver.cpp
    nmea_nav_driver.cpp
    ins_nmea_driver.cpp
    filtered_navigation.cpp
    navigation_sensor_health.cpp
    recording_navigation_sensors.cpp
    vnymr_imu_driver.cpp
    nav_stream.cpp
    nav_sensor_suite.cpp
    nav_recording.cpp
    nav_sample_encoder.cpp
    nav_sample_recorder.cpp
  DEPS uvms::core uvms::transports)
