# uvms::camera — the vehicle's camera drivers behind CameraDevice: OpenCV
# capture (V4L2, streams, GStreamer pipelines, files), Aravis for GenICam
# (GigE Vision) cameras, the source section of the camera YAML and the
# factory that opens what it names (docs/camera.md). Its own library: only
# the vehicle binary and the bring-up tools need Aravis.
uvms_library(uvms_camera ALIAS camera
  SOURCES
    aravis_camera.cpp
    camera_source_config.cpp
    device_clock_mapper.cpp
    frame_cadence.cpp
    open_camera.cpp
    opencv_capture_camera.cpp
    rtp_raw_pipeline.cpp
  DEPS uvms::core uvms::transports ${OpenCV_LIBS} PkgConfig::ARAVIS)
