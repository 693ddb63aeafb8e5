cmake_minimum_required(VERSION 3.22)
project(uvms VERSION 0.1.0 DESCRIPTION "Autonomy stack for an intervention AUV" LANGUAGES C CXX)

option(UVMS_BUILD_TESTS "Build the test suites" ON)
option(UVMS_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(UVMS_WERROR "Treat warnings in our own targets as errors" OFF)
option(UVMS_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; the fuzz preset)" OFF)
set(UVMS_PYTHON "" CACHE FILEPATH "Python of the tools venv (interop tests are skipped without it)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(UVMS_CCACHE ccache)
if(UVMS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${UVMS_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${UVMS_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/tools/cmake)
include(GNUInstallDirs)
include(UvmsTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
find_package(apriltag REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# LCM 1.3.1 on Debian ships no CMake config; its .pc file needs glib's -dev package.
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
# Aravis 0.8 (GigE Vision cameras) ships only a .pc file, which needs libusb's -dev package.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)

# Where the apps look for their default configuration when run from the build tree.
set(UVMS_SOURCE_CONFIG_DIR ${PROJECT_SOURCE_DIR}/apps/config)

# The fuzz preset: every library of ours instrumented for libFuzzer's coverage
# feedback and checked by ASan and UBSan (a UB report aborts, so the fuzzer
# counts it as a crash); the targets themselves link libFuzzer's main
# (tests/fuzz/CMakeLists.txt). The default gcc build never sees these flags.
if(UVMS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UVMS_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(libuvms)
add_subdirectory(drivers)
add_subdirectory(mission)
add_subdirectory(apps)

if(UVMS_BUILD_TESTS OR UVMS_FUZZ)
  enable_testing()
endif()
if(UVMS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(UVMS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(UvmsInstall)
