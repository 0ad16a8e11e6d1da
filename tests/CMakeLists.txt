# GoogleTest through ctest. One test file mirrors each source file:
# core/io/trc.cpp is tested by tests/core/io/trc_test.cpp. Files are globbed so
# adding a test file needs no edit here.
find_package(GTest REQUIRED)
include(GoogleTest)

# Paths the tests read: the project's own shipped files and ../shared.
set(KINESIM_TEST_DEFINES
  KINESIM_SOURCE_DIR="${KINESIM_SOURCE_DIR}"
  KINESIM_SHARED_DIR="${KINESIM_SHARED_DIR}"
  KINESIM_BINARY_DIR="${CMAKE_BINARY_DIR}")

function(kinesim_add_test_suite name)
  cmake_parse_arguments(ARG "" "ENVIRONMENT" "GLOBS;LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_GLOBS})
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} "${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE ${KINESIM_TEST_DEFINES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main kinesim_warnings)
  set(props TIMEOUT 600)
  if(ARG_ENVIRONMENT)
    list(APPEND props ENVIRONMENT "${ARG_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" PROPERTIES ${props})
endfunction()

# The decimal-comma tests of the readers and writers (tests/support/
# comma_locale.h) need a locale such as de_DE, which few machines generate.
# Debian ships its source (package locales): compiled into the build tree it
# needs no root, and LOCPATH points core_io_tests at it.
set(KINESIM_TEST_LOCPATH "${CMAKE_BINARY_DIR}/locales")
find_program(KINESIM_LOCALEDEF localedef)
if(KINESIM_LOCALEDEF AND EXISTS /usr/share/i18n/locales/de_DE
   AND NOT EXISTS "${KINESIM_TEST_LOCPATH}/de_DE.UTF-8/LC_NUMERIC")
  file(MAKE_DIRECTORY "${KINESIM_TEST_LOCPATH}")
  execute_process(COMMAND "${KINESIM_LOCALEDEF}" -i de_DE -f UTF-8
                          "${KINESIM_TEST_LOCPATH}/de_DE.UTF-8"
                  OUTPUT_QUIET ERROR_VARIABLE localedef_error)
endif()
set(core_io_environment "")
if(EXISTS "${KINESIM_TEST_LOCPATH}/de_DE.UTF-8/LC_NUMERIC")
  set(core_io_environment "LOCPATH=${KINESIM_TEST_LOCPATH}")
else()
  message(STATUS "No de_DE locale for the decimal-comma tests (they will skip): ${localedef_error}")
endif()
kinesim_add_test_suite(core_io_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/io/*_test.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/core/log_test.cpp"
  LIBS kinesim_base ENVIRONMENT "${core_io_environment}")
if(core_io_environment)
  target_compile_definitions(core_io_tests PRIVATE KINESIM_COMMA_LOCALE_BUILT)
endif()
kinesim_add_test_suite(core_functions_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/functions/*_test.cpp"
  LIBS kinesim_functions)
kinesim_add_test_suite(core_signal_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/signal/*_test.cpp"
  LIBS kinesim_signal)
kinesim_add_test_suite(core_geometry_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/geometry/*_test.cpp"
  LIBS kinesim_geometry)
kinesim_add_test_suite(core_model_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/model/*_test.cpp"
        "${CMAKE_CURRENT_SOURCE_DIR}/core/kinematics/*_test.cpp"
        "${CMAKE_CURRENT_SOURCE_DIR}/core/muscles/*_test.cpp"
  LIBS kinesim_model)
kinesim_add_test_suite(core_cvode_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/core/cvode/*_test.cpp"
  LIBS kinesim_cvode kinesim_base SimTKsimbody ${CMAKE_DL_LIBS})
kinesim_add_test_suite(tools_common_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.cpp"
  LIBS kinesim_tool_common)
if(TARGET tools_common_tests)
  # The command-line tests run the real kinesim-cmd.
  add_dependencies(tools_common_tests kinesim-cmd)
  target_compile_definitions(tools_common_tests PRIVATE KINESIM_CMD_PATH="$<TARGET_FILE:kinesim-cmd>")
endif()
if(TARGET kinesim_tool_ik)
  kinesim_add_test_suite(tools_ik_tests
    GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/tools/ik/*_test.cpp"
    LIBS kinesim_tool_ik)
endif()
if(TARGET kinesim_tool_id)
  kinesim_add_test_suite(tools_id_tests
    GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/tools/id/*_test.cpp"
    LIBS kinesim_tool_id)
endif()
if(TARGET kinesim_tool_forward)
  kinesim_add_test_suite(tools_forward_tests
    GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/tools/forward/*_test.cpp"
    LIBS kinesim_tool_forward)
endif()
# Regression tests compare whole tool runs with OpenSim's own outputs
# (../shared/reference), one file per area.
kinesim_add_test_suite(regression_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/regression/*_test.cpp"
  LIBS kinesim_tools)

# GUI tests. Widget logic runs with QT_QPA_PLATFORM=offscreen; anything that
# renders OpenGL runs under xvfb-run with Mesa's software renderer and asserts
# on the pixels of captured frames (saved as PNG under the build folder).
if(TARGET kinesim_app)
  # Imported targets are scoped to the directory that found them (app/).
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  kinesim_add_test_suite(gui_tests
    GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/gui/*_test.cpp"
    LIBS kinesim_app Qt6::Test
    ENVIRONMENT QT_QPA_PLATFORM=offscreen)
  if(TARGET gui_tests AND TARGET kinesim-cmd)
    # The tutorial tests compare the dialogs' answers with kinesim-cmd's.
    add_dependencies(gui_tests kinesim-cmd)
    target_compile_definitions(gui_tests PRIVATE KINESIM_CMD_PATH="$<TARGET_FILE:kinesim-cmd>")
  endif()
  file(GLOB KINESIM_RENDER_TEST_SOURCES CONFIGURE_DEPENDS
    "${CMAKE_CURRENT_SOURCE_DIR}/gui_render/*_test.cpp")
  if(KINESIM_RENDER_TEST_SOURCES)
    add_executable(render_tests ${KINESIM_RENDER_TEST_SOURCES}
      "${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp")
    target_include_directories(render_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_definitions(render_tests PRIVATE ${KINESIM_TEST_DEFINES})
    target_link_libraries(render_tests PRIVATE kinesim_app Qt6::Test GTest::gtest
      GTest::gtest_main kinesim_warnings)
    find_program(XVFB_RUN xvfb-run REQUIRED)
    # One ctest entry running the whole suite under one X server.
    add_test(NAME render_tests
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:render_tests>
      WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(render_tests PROPERTIES TIMEOUT 900
      ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
  endif()
endif()

# Hardening (docs/hardening.md). The bad-input corpus, each file read as the
# program reads it; and the replay of the fuzz regression corpus (the fuzz
# targets compiled in), the resource bounds, atomic outputs and determinism
# of whole kinesim-cmd runs.
kinesim_add_test_suite(bad_inputs_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/*_test.cpp"
  LIBS kinesim_tools)
kinesim_add_test_suite(hardening_tests
  GLOBS "${CMAKE_CURRENT_SOURCE_DIR}/hardening/*.cpp" "${KINESIM_SOURCE_DIR}/fuzz/targets/*.cpp"
  LIBS kinesim_tools)
if(TARGET hardening_tests)
  add_dependencies(hardening_tests kinesim-cmd)
  target_compile_definitions(hardening_tests PRIVATE KINESIM_CMD_PATH="$<TARGET_FILE:kinesim-cmd>")
endif()
