# uvms_nav: the navigation filter on a navigation recording. The executable's
# target is uvms_nav_exe because uvms_nav is the navigation drivers' library
# (uvms::nav).
uvms_executable(uvms_nav_exe SOURCES main.cpp estimate_output.cpp
  DEPS uvms::nav uvms::core uvms_app_common)
set_target_properties(uvms_nav_exe PROPERTIES OUTPUT_NAME uvms_nav)
