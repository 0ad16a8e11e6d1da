# Benchmark programs (Google Benchmark): one per algorithm, each printing numbers.
find_package(benchmark REQUIRED)
file(GLOB KINESIM_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${KINESIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinesim_tools benchmark::benchmark kinesim_warnings)
  target_compile_definitions(${name} PRIVATE KINESIM_SOURCE_DIR="${KINESIM_SOURCE_DIR}" KINESIM_SHARED_DIR="${KINESIM_SHARED_DIR}")
endforeach()

# The viewer bench draws with the app library (run it under xvfb-run, see
# its header); without the app it is not built.
if(TARGET viewer_bench)
  if(TARGET kinesim_app)
    target_link_libraries(viewer_bench PRIVATE kinesim_app)
  else()
    set_target_properties(viewer_bench PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endif()

# The forward bench also times the whole `kinesim-cmd run-tool` command.
if(TARGET forward_bench)
  add_dependencies(forward_bench kinesim-cmd)
  target_compile_definitions(forward_bench PRIVATE KINESIM_CMD_PATH="$<TARGET_FILE:kinesim-cmd>")
endif()

# The IK bench spawns the real kinesim-cmd for the whole-command time.
if(TARGET ik_bench AND TARGET kinesim-cmd)
  add_dependencies(ik_bench kinesim-cmd)
  target_compile_definitions(ik_bench PRIVATE KINESIM_CMD_PATH="$<TARGET_FILE:kinesim-cmd>")
endif()
