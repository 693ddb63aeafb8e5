target_sources(uvms_core PRIVATE
  sensor_mount.cpp
  navigation_filter_config.cpp
  navigation_filter.cpp
  local_tangent_plane.cpp)
