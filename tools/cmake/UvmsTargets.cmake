# Helpers shared by every folder: warnings for our own code and the include
# root (the repository root, so includes read "libuvms/model/model.hpp").

function(uvms_target_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
    -Wcast-align -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    # A dropped [[nodiscard]] status or result is an error in every build.
    -Werror=unused-result)
  if(UVMS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# uvms_library(<name> ALIAS <alias> [SOURCES ...] [DEPS ...]) declares one of
# the exported static libraries (uvms::<alias>).
function(uvms_library name)
  cmake_parse_arguments(ARG "" "ALIAS" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  add_library(uvms::${ARG_ALIAS} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${ARG_ALIAS} OUTPUT_NAME uvms_${ARG_ALIAS})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/uvms>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  uvms_target_warnings(${name})
  set_property(GLOBAL APPEND PROPERTY UVMS_EXPORTED_TARGETS ${name})
endfunction()

# uvms_executable(<name> SOURCES ... [DEPS ...]) declares an installed app.
function(uvms_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE
    UVMS_SOURCE_CONFIG_DIR="${UVMS_SOURCE_CONFIG_DIR}"
    UVMS_INSTALL_CONFIG_DIR="${CMAKE_INSTALL_FULL_DATADIR}/uvms/config")
  uvms_target_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
