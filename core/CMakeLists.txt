# The model core: no Qt, no tools. One area per folder, each its own small
# library so a change in one area rebuilds and relinks only what needs it.
# Tests mirror the layout under tests/core/.
function(kinesim_core_library name)
  cmake_parse_arguments(ARG "" "" "DIRS;FILES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(sources ${ARG_FILES})
  foreach(dir ${ARG_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC "${KINESIM_SOURCE_DIR}")
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} kinesim_warnings)
endfunction()

# Errors, logging, XML helpers, tables and file formats.
kinesim_core_library(kinesim_base
  FILES error.cpp log.cpp
  DIRS io
  DEPS SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen tinyxml2::tinyxml2 Threads::Threads)
# Functions of coordinates (splines, linear, ...).
kinesim_core_library(kinesim_functions DIRS functions DEPS kinesim_base)
# Signal processing: padding, the Butterworth low-pass, spline resampling
# (OpenSim's preparation of motion data for inverse dynamics).
kinesim_core_library(kinesim_signal DIRS signal DEPS kinesim_functions)
# Meshes: loading .vtp/.obj/.stl and finding them as OpenSim does.
kinesim_core_library(kinesim_geometry DIRS geometry DEPS kinesim_base PRIVATE_DEPS ZLIB::ZLIB)
# The model: description read from .osim, the Simbody system, kinematics,
# muscles.
kinesim_core_library(kinesim_model
  DIRS model kinematics muscles
  DEPS kinesim_functions kinesim_geometry)

add_library(kinesim_core INTERFACE)
target_link_libraries(kinesim_core INTERFACE kinesim_model kinesim_signal)

add_subdirectory(cvode)
