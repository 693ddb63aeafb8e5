uvms_gtest(vehicle_hardware_test SOURCES vehicle_hardware_test.cpp DEPS uvms::hardware util)
