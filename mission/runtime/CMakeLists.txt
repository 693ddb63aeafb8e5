target_sources(uvms_mission PRIVATE
  camera_structure_localizer.cpp
  threaded_structure_localizer.cpp
  contact_stage.cpp
  cp_probe.cpp
  control_pipeline.cpp
  device_bridge.cpp
  joint_control_stage.cpp
  localizer_config.cpp
  marker_collector.cpp
  mission_loop.cpp
  runtime_config.cpp
  task_priority_stage.cpp
  tick_time_statistics.cpp
  vehicle_actuation_stage.cpp
  vehicle_devices.cpp
  vehicle_runtime.cpp)
