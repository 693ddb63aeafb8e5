uvms_gtest(assert_test SOURCES assert_test.cpp DEPS uvms::core)
# The checks under test are compiled out by NDEBUG in release builds (the CI
# gate's preset); this test turns them on for its own code and the inline
# functions of the headers it includes.
target_compile_definitions(assert_test PRIVATE UVMS_ENABLE_ASSERTS)
uvms_gtest(bounded_queue_test SOURCES bounded_queue_test.cpp DEPS uvms::core)
