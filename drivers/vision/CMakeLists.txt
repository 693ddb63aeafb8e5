# uvms::vision — the camera's calibration, AprilTag detection
# and frame recordings. The simulator renders through the same camera model.
uvms_library(uvms_vision ALIAS vision
  SOURCES camera_model.cpp frame_recording.cpp tag_detector.cpp
  DEPS uvms::core ${OpenCV_LIBS} apriltag::apriltag)
