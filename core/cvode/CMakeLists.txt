# libkinesim_cvode: CVODE (SUNDIALS 6) behind our own C++ API.
#
# Simbody's libSimTKmath exports old SUNDIALS-style N_V* functions under the
# same names as SUNDIALS 6, and whichever loads first wins process-wide. So
# SUNDIALS is linked here from its static archives, with hidden visibility and
# --exclude-libs,ALL, into a shared library that exports only
# kinesim::cvode. Never link SUNDIALS' shared libraries (or Simbody) here.
find_package(SUNDIALS 6 CONFIG REQUIRED COMPONENTS cvode nvecserial)

add_library(kinesim_cvode SHARED
  callbacks.cpp
  integrate.cpp
  integrator.cpp
  messages.cpp
  ode_system.cpp
  validate_options.cpp)
target_include_directories(kinesim_cvode PUBLIC "${KINESIM_SOURCE_DIR}")
set_target_properties(kinesim_cvode PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Debian's cvode archive already holds the generic SUNDIALS code, the serial
# vector and the dense matrix and solver. Not SUNDIALS::sunlinsoldense_static:
# its interface drags in the *shared* libsundials_sunmatrixdense.
target_link_libraries(kinesim_cvode
  PRIVATE SUNDIALS::cvode_static SUNDIALS::nvecserial_static kinesim_warnings)
# Keeps every symbol that comes from a static archive out of our dynamic
# symbol table, whatever visibility SUNDIALS compiled it with.
target_link_options(kinesim_cvode PRIVATE "LINKER:--exclude-libs,ALL" "LINKER:--no-undefined")

# Fails the build if the library exports anything of SUNDIALS' or anything
# outside kinesim::cvode (tests/core/cvode/exports_test.cpp checks it again at
# run time, next to Simbody).
if(CMAKE_NM)
  add_custom_command(TARGET kinesim_cvode POST_BUILD
    COMMAND "${CMAKE_COMMAND}" "-DNM=${CMAKE_NM}" "-DLIBRARY=$<TARGET_FILE:kinesim_cvode>"
            "-DARCHIVES=$<TARGET_FILE:SUNDIALS::cvode_static>|$<TARGET_FILE:SUNDIALS::nvecserial_static>"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake"
    COMMENT "Checking that libkinesim_cvode exports no SUNDIALS symbols"
    VERBATIM)
endif()
