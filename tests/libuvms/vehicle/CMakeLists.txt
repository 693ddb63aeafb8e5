uvms_gtest(thruster_polynomial_test SOURCES thruster_polynomial_test.cpp DEPS uvms::core)
uvms_gtest(thruster_layout_test SOURCES thruster_layout_test.cpp DEPS uvms::core)
uvms_gtest(thrust_allocator_test SOURCES thrust_allocator_test.cpp DEPS uvms::core)
uvms_gtest(vehicle_controller_test SOURCES vehicle_controller_test.cpp DEPS uvms::core)
