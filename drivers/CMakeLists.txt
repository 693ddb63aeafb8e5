# uvms::drivers — thin I/O to the world, one folder per transport or device,
# and the simulator that implements the same interfaces. The device
# interfaces themselves are header-only (drivers/interfaces).
set(driver_parts)
foreach(part can serial vision sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    list(APPEND driver_parts ${part})
  endif()
endforeach()

if(driver_parts)
  uvms_library(uvms_drivers ALIAS drivers
    DEPS uvms::core ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils Threads::Threads)
  foreach(part ${driver_parts})
    add_subdirectory(${part})
  endforeach()
endif()
add_subdirectory(nav)  # uvms::nav, its own target (drivers/nav/CMakeLists.txt)
