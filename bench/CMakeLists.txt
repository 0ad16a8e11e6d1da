# Benchmark programs (Google Benchmark): one per algorithm, each printing numbers.
find_package(benchmark REQUIRED)
file(GLOB KINESIM_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${KINESIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE kinesim_tools benchmark::benchmark kinesim_warnings)
  target_compile_definitions(${name} PRIVATE KINESIM_SOURCE_DIR="${KINESIM_SOURCE_DIR}" KINESIM_SHARED_DIR="${KINESIM_SHARED_DIR}")
endforeach()
