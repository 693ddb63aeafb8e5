# install() + export so that another CMake project can find_package(uvms) and
# link uvms::core (and the other parts).
include(CMakePackageConfigHelpers)

get_property(uvms_targets GLOBAL PROPERTY UVMS_EXPORTED_TARGETS)
install(TARGETS ${uvms_targets} EXPORT uvmsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/uvms)
foreach(dir libuvms drivers mission)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/uvms/${dir}
    FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uvms/config)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/mission/trees/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uvms/trees
  FILES_MATCHING PATTERN "*.yaml")

set(uvms_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/uvms)
install(EXPORT uvmsTargets NAMESPACE uvms:: DESTINATION ${uvms_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/uvmsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/uvmsConfig.cmake INSTALL_DESTINATION ${uvms_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/uvmsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/uvmsConfig.cmake ${PROJECT_BINARY_DIR}/uvmsConfigVersion.cmake
  DESTINATION ${uvms_cmake_dir})
