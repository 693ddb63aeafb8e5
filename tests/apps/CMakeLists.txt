# Tests of the apps, one folder per app or app library.
foreach(dir common telemetry uvms_localize uvms_mission)
  add_subdirectory(${dir})
endforeach()
