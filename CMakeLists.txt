cmake_minimum_required(VERSION 3.25)
# C is needed because SUNDIALS' package config looks for OpenMP_C.
project(kinesim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)  # Simbody 3.7's headers do not compile as C++20.
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's libSimTKcommon is built without NDEBUG and some Simbody classes
# change layout under it: never define NDEBUG anywhere in this project.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  foreach(lang C CXX)
    string(REPLACE "-DNDEBUG" "" CMAKE_${lang}_FLAGS_${cfg} "${CMAKE_${lang}_FLAGS_${cfg}}")
  endforeach()
endforeach()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(KINESIM_BUILD_APP "Build the Qt desktop application" ON)
option(KINESIM_BUILD_TESTS "Build the test suite" ON)
option(KINESIM_BUILD_BENCH "Build the benchmark programs" ON)

find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# Warnings for our own code only; third-party headers come in as SYSTEM
# includes through their imported targets.
add_library(kinesim_warnings INTERFACE)
# GCC 12 reports false array-bounds errors inside Simbody's strided Vec
# templates once they are inlined into our code; that one check is off.
target_compile_options(kinesim_warnings INTERFACE -Wall -Wextra -Werror -Wno-array-bounds)

set(KINESIM_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
get_filename_component(KINESIM_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

add_subdirectory(core)
add_subdirectory(tools)
if(KINESIM_BUILD_APP)
  add_subdirectory(app)
endif()
if(KINESIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KINESIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
