uvms_gtest(navigation_filter_test SOURCES navigation_filter_test.cpp DEPS uvms::core)
uvms_gtest(navigation_filter_config_test SOURCES navigation_filter_config_test.cpp DEPS uvms::core)
uvms_gtest(sensor_mount_test SOURCES sensor_mount_test.cpp DEPS uvms::core)
uvms_gtest(local_tangent_plane_test SOURCES local_tangent_plane_test.cpp DEPS uvms::core)
