# libFuzzer executables, one per reader: build-fuzz/fuzz/fuzz_<target>. Added
# by the root CMakeLists.txt when KINESIM_FUZZ is ON (clang only); the
# targets themselves (targets/*.cpp) are also compiled into the normal test
# suite, which replays fuzz/regressions/ (tests/hardening/).
file(GLOB KINESIM_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp")
add_library(kinesim_fuzz_targets STATIC ${KINESIM_FUZZ_TARGET_SOURCES})
target_compile_definitions(kinesim_fuzz_targets PRIVATE KINESIM_SOURCE_DIR="${KINESIM_SOURCE_DIR}")
target_link_libraries(kinesim_fuzz_targets PUBLIC kinesim_tools PRIVATE kinesim_warnings)

# The same list as fuzz/targets/registry.cpp: a tool's targets exist when
# its library does, which tools/CMakeLists.txt (configured after this
# folder) builds when the tool's folder has sources.
set(KINESIM_FUZZ_TARGETS trc storage osim vtp stl obj)
function(kinesim_fuzz_if_tool tool)
  file(GLOB sources CONFIGURE_DEPENDS "${KINESIM_SOURCE_DIR}/tools/${tool}/*.cpp")
  if(sources)
    list(APPEND KINESIM_FUZZ_TARGETS ${ARGN})
    set(KINESIM_FUZZ_TARGETS ${KINESIM_FUZZ_TARGETS} PARENT_SCOPE)
  endif()
endfunction()
kinesim_fuzz_if_tool(ik ik_setup)
kinesim_fuzz_if_tool(id id_setup external_loads)
kinesim_fuzz_if_tool(forward fd_setup control_set)

foreach(t ${KINESIM_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_main.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE KINESIM_FUZZ_TARGET="${t}")
  target_link_libraries(fuzz_${t} PRIVATE kinesim_fuzz_targets kinesim_warnings)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
# scripts/fuzz.sh reads the list from here.
file(WRITE "${CMAKE_BINARY_DIR}/fuzz_targets.txt" "${KINESIM_FUZZ_TARGETS}\n")
