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

# ---- Hardening builds (docs/hardening.md) ---------------------------------
# KINESIM_SANITIZE: everything built with AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitize.sh, in build-asan/).
# KINESIM_FUZZ: the same sanitizers plus libFuzzer's coverage instrumentation,
# and the fuzz targets of fuzz/ (clang only; scripts/fuzz.sh, in build-fuzz/).
# Kept before add_subdirectory(core) so that every target gets the flags.
option(KINESIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(KINESIM_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(KINESIM_SANITIZE OR KINESIM_FUZZ)
  # Undefined behaviour aborts instead of printing and going on, so that a
  # test or a fuzz run fails on it. -g1: line numbers in the reports.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # With the sanitizers' instrumentation GCC 12 reports maybe-uninitialized
    # inside libstdc++'s std::function and std::regex (false positives, GCC
    # bug 105562); that one warning is off in this build only.
    target_compile_options(kinesim_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # Clang links its sanitizer runtime statically into executables only, so
    # the shared libkinesim_cvode (linked with --no-undefined) could not
    # resolve it: use the shared runtime, found through an rpath. (GCC uses
    # a shared libasan by default.)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE KINESIM_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(KINESIM_ASAN_RUNTIME_DIR "${KINESIM_ASAN_RUNTIME}" DIRECTORY)
    add_link_options(-shared-libsan "LINKER:-rpath,${KINESIM_ASAN_RUNTIME_DIR}")
    # Clang's -fsanitize=function emits type information for function types
    # that libkinesim_cvode would export, failing its export check.
    add_compile_options(-fno-sanitize=function)
  endif()
endif()
if(KINESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KINESIM_FUZZ needs clang's libFuzzer: configure with "
                        "CC=clang CXX=clang++ (scripts/fuzz.sh does).")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_subdirectory(fuzz)
endif()
# ---------------------------------------------------------------------------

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
