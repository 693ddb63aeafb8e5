# Google Benchmark binaries: figures go to docs/benchmarks.md with the command
# that reproduces them. They are built (so they keep compiling) but not run by
# ctest: timing belongs to benchmarks, never to unit tests.
find_package(benchmark REQUIRED)

function(uvms_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_DEPS})
  target_compile_definitions(${name} PRIVATE UVMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  uvms_target_warnings(${name})
endfunction()

foreach(dir actuation bt drivers force kinematics localization mission navigation sim telemetry tp)
  add_subdirectory(${dir})
endforeach()
