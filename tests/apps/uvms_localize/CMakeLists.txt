uvms_gtest(uvms_localize_test SOURCES uvms_localize_test.cpp DEPS uvms::vision uvms::sim)
# The test runs the app through std::system; in a cross build it needs the
# emulator that ctest puts in front of the test itself.
string(JOIN " " uvms_localize_command ${CMAKE_CROSSCOMPILING_EMULATOR} "$<TARGET_FILE:uvms_localize>")
target_compile_definitions(uvms_localize_test PRIVATE UVMS_LOCALIZE="${uvms_localize_command}")
add_dependencies(uvms_localize_test uvms_localize)
