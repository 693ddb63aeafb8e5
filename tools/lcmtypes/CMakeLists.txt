# LCM message types of uvms (package uvms_lcm), generated at build time with
# lcm-gen for C++ (the apps), Java (a jar lcm-spy loads) and Python (the report
# tools and interop tests). One struct per .lcm file, the file named after it.
file(GLOB UVMS_LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT UVMS_LCM_TYPES)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR})
set(cpp_dir ${gen_dir}/cpp)
set(python_dir ${gen_dir}/python)
set(java_dir ${gen_dir}/java)
set(cpp_headers)
set(python_modules ${python_dir}/uvms_lcm/__init__.py)
set(java_sources)
foreach(lcm_file ${UVMS_LCM_TYPES})
  get_filename_component(type ${lcm_file} NAME_WE)
  list(APPEND cpp_headers ${cpp_dir}/uvms_lcm/${type}.hpp)
  list(APPEND python_modules ${python_dir}/uvms_lcm/${type}.py)
  list(APPEND java_sources ${java_dir}/uvms_lcm/${type}.java)
endforeach()

add_custom_command(
  OUTPUT ${cpp_headers}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${cpp_dir} ${UVMS_LCM_TYPES}
  DEPENDS ${UVMS_LCM_TYPES}
  COMMENT "lcm-gen: C++ headers of uvms_lcm"
  VERBATIM)
# The Python package is regenerated from scratch so a removed type cannot
# linger in __init__.py.
add_custom_command(
  OUTPUT ${python_modules}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${python_dir}/uvms_lcm
  COMMAND ${LCM_GEN} --python --ppath ${python_dir} ${UVMS_LCM_TYPES}
  DEPENDS ${UVMS_LCM_TYPES}
  COMMENT "lcm-gen: Python package uvms_lcm"
  VERBATIM)
add_custom_command(
  OUTPUT ${java_sources}
  COMMAND ${LCM_GEN} --java --jpath ${java_dir} ${UVMS_LCM_TYPES}
  DEPENDS ${UVMS_LCM_TYPES}
  COMMENT "lcm-gen: Java sources of uvms_lcm"
  VERBATIM)

# C++: header-only, included as a system directory because generated code is
# not held to our warning flags.
add_custom_target(uvms_lcmtypes_cpp DEPENDS ${cpp_headers})
add_library(uvms_lcmtypes INTERFACE)
add_library(uvms::lcmtypes ALIAS uvms_lcmtypes)
add_dependencies(uvms_lcmtypes uvms_lcmtypes_cpp)
target_include_directories(uvms_lcmtypes SYSTEM INTERFACE ${cpp_dir})
target_link_libraries(uvms_lcmtypes INTERFACE PkgConfig::LCM)

add_custom_target(uvms_lcmtypes_python ALL DEPENDS ${python_modules})
set(UVMS_LCM_PYTHON_DIR ${python_dir} CACHE INTERNAL "Generated Python package uvms_lcm")

# Java: compiled against Debian's lcm.jar (liblcm-java) into one jar that
# tools/lcm-spy puts on the class path. javac runs on the build host, so the
# jar is the host's even in a cross build (not looked up in the sysroot).
find_package(Java 11 REQUIRED COMPONENTS Development)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java REQUIRED NO_CMAKE_FIND_ROOT_PATH)
set(java_classes ${gen_dir}/java_classes)
set(UVMS_LCM_JAR ${gen_dir}/uvms_lcmtypes.jar CACHE INTERNAL "Jar of the generated Java types")
add_custom_command(
  OUTPUT ${UVMS_LCM_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_classes}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${java_classes}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR} -d ${java_classes} ${java_sources}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${UVMS_LCM_JAR} -C ${java_classes} .
  DEPENDS ${java_sources}
  COMMENT "javac: uvms_lcmtypes.jar"
  VERBATIM)
add_custom_target(uvms_lcmtypes_java ALL DEPENDS ${UVMS_LCM_JAR})

install(FILES ${UVMS_LCM_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/uvms/java)
install(DIRECTORY ${python_dir}/uvms_lcm DESTINATION ${CMAKE_INSTALL_DATADIR}/uvms/python)
