uvms_gtest(camera_model_test SOURCES camera_model_test.cpp DEPS uvms::vision)
uvms_gtest(frame_recording_test SOURCES frame_recording_test.cpp DEPS uvms::vision)
# Detects the tags in images the simulator's marker renderer draws.
uvms_gtest(tag_detector_test SOURCES tag_detector_test.cpp DEPS uvms::vision uvms::sim)
