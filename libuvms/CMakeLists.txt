# uvms::config — the base every part stands on: strict YAML configuration
# (config/) and the injected clock (common/, header-only). Eigen and yaml-cpp
# only, so that the behaviour-tree interpreter links neither Ceres nor urdfdom.
uvms_library(uvms_config ALIAS config DEPS Eigen3::Eigen yaml-cpp)

# uvms::core — the math of the robot: model, kinematics, task priority, force,
# vehicle, control, localization. No I/O beyond reading configuration files.
uvms_library(uvms_core ALIAS core
  DEPS uvms::config Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} Ceres::ceres)
target_include_directories(uvms_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})

foreach(part config model kinematics tp force vehicle control localization navigation)
  add_subdirectory(${part})
endforeach()
