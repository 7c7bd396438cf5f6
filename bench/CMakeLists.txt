# Google Benchmark suites: every .cpp here goes into one binary, `motbench-bench`.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motbench-bench ${bench_sources})
target_link_libraries(motbench-bench PRIVATE motbench::results motbench::trackers motbench::core
  benchmark::benchmark motbench_warnings)
# The toolchain a latency baseline is recorded with (bench/toolchain.cpp).
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
string(STRIP "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}" cxx_flags)
target_compile_definitions(motbench-bench PRIVATE MOTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTBENCH_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  MOTBENCH_CXX_FLAGS="${cxx_flags}" MOTBENCH_BENCHMARK_VERSION="${benchmark_VERSION}")
