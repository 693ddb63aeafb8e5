uvms_gtest(device_joint_config_test SOURCES device_joint_config_test.cpp DEPS uvms::drivers)
