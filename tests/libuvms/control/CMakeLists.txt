uvms_gtest(hardware_interface_test SOURCES hardware_interface_test.cpp DEPS uvms::core)
uvms_gtest(controller_manager_test SOURCES controller_manager_test.cpp DEPS uvms::core)
uvms_gtest(joint_group_velocity_controller_test
  SOURCES joint_group_velocity_controller_test.cpp DEPS uvms::core)
uvms_gtest(joint_position_controller_test
  SOURCES joint_position_controller_test.cpp DEPS uvms::core)
uvms_gtest(joint_trajectory_test SOURCES joint_trajectory_test.cpp DEPS uvms::core)
uvms_gtest(joint_trajectory_controller_test
  SOURCES joint_trajectory_controller_test.cpp DEPS uvms::core)
