uvms_gtest(camera_source_config_test SOURCES camera_source_config_test.cpp DEPS uvms::camera)
uvms_gtest(frame_cadence_test SOURCES frame_cadence_test.cpp DEPS uvms::camera)
uvms_gtest(device_clock_mapper_test SOURCES device_clock_mapper_test.cpp DEPS uvms::camera)
uvms_gtest(opencv_capture_camera_test SOURCES opencv_capture_camera_test.cpp DEPS uvms::camera)
# Against Aravis's own GigE Vision fake camera on the loopback interface.
uvms_gtest(aravis_camera_test SOURCES aravis_camera_test.cpp DEPS uvms::camera)
