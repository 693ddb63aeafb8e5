# The allocation counter stands alone: it replaces the allocator of every test
# binary (see allocation_counter.hpp), whose own test needs no model.
add_library(uvms_allocation_counter STATIC allocation_counter.cpp)
target_include_directories(uvms_allocation_counter PUBLIC ${PROJECT_SOURCE_DIR})
uvms_target_warnings(uvms_allocation_counter)

# Fixtures shared by the suites (the Girona1000 model, random configurations).
add_library(uvms_test_support STATIC random_configuration.cpp)
target_include_directories(uvms_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(uvms_test_support PUBLIC uvms_allocation_counter uvms::core GTest::gtest GTest::gmock)
target_compile_definitions(uvms_test_support PRIVATE UVMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
uvms_target_warnings(uvms_test_support)

uvms_gtest(allocation_counter_test BARE SOURCES allocation_counter_test.cpp DEPS Eigen3::Eigen)
