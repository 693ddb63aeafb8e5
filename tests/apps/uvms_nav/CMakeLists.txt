uvms_gtest(uvms_nav_test SOURCES uvms_nav_test.cpp DEPS uvms::nav)
# The test runs the app through std::system; in a cross build it needs the
# emulator that ctest puts in front of the test itself.
string(JOIN " " uvms_nav_command ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:uvms_nav_exe>")
target_compile_definitions(uvms_nav_test PRIVATE UVMS_NAV="${uvms_nav_command}")
add_dependencies(uvms_nav_test uvms_nav_exe)
