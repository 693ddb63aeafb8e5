# uvms::core — the math of the robot: model, kinematics, task priority, force,
# vehicle, control, localization. No I/O beyond reading configuration files.
uvms_library(uvms_core ALIAS core
  DEPS Eigen3::Eigen yaml-cpp ${urdfdom_LIBRARIES} Ceres::ceres)
target_include_directories(uvms_core SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})

foreach(part config model kinematics tp force vehicle control localization navigation)
  add_subdirectory(${part})
endforeach()
