uvms_gtest(vehicle_hardware_test SOURCES vehicle_hardware_test.cpp DEPS uvms::hardware util)
uvms_gtest(navigation_wiring_test SOURCES navigation_wiring_test.cpp DEPS uvms::hardware)
