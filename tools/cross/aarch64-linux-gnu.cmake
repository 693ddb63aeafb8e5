# Cross-compiling uvms for a 64-bit ARM vehicle computer (Debian 12 arm64).
#
# The sysroot comes from tools/cross/make_sysroot.sh (default
# ~/.cache/uvms/sysroot-arm64 as there, or -DUVMS_SYSROOT=...; never inside
# the source tree, see make_sysroot.sh). Compilers are Debian's
# gcc/g++-aarch64-linux-gnu; tests run on the host through qemu-user, which
# CMake uses as CMAKE_CROSSCOMPILING_EMULATOR (so ctest and gtest discovery work).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

if(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
  set(_uvms_cache "$ENV{XDG_CACHE_HOME}")
else()
  set(_uvms_cache "$ENV{HOME}/.cache")
endif()
set(UVMS_SYSROOT "${_uvms_cache}/uvms/sysroot-arm64" CACHE PATH "aarch64 sysroot (tools/cross/make_sysroot.sh)")
# try_compile projects re-read this file without our cache: pass it on.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES UVMS_SYSROOT)
if(NOT EXISTS "${UVMS_SYSROOT}/usr/include/stdio.h")
  message(FATAL_ERROR "No aarch64 sysroot at ${UVMS_SYSROOT}: run tools/cross/make_sysroot.sh first")
endif()

set(CMAKE_SYSROOT "${UVMS_SYSROOT}")
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Programs (lcm-gen, java, python) are the host's; headers, libraries and
# CMake package files only from the sysroot.
set(CMAKE_FIND_ROOT_PATH "${CMAKE_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(ENV{PKG_CONFIG_SYSROOT_DIR} "${CMAKE_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${CMAKE_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${CMAKE_SYSROOT}/usr/share/pkgconfig")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64;-L;${CMAKE_SYSROOT})
