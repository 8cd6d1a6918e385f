find_package(benchmark REQUIRED)

# Every benchmarks/<Name>Benchmark.cpp is a Google Benchmark kernel program linked against cmgp.
file(GLOB CMGP_BENCHMARK_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*Benchmark.cpp")
foreach(bench_file IN LISTS CMGP_BENCHMARK_FILES)
  get_filename_component(bench_name "${bench_file}" NAME_WE)
  add_executable(${bench_name} "${bench_file}")
  target_link_libraries(${bench_name} PRIVATE cmgp::ompl benchmark::benchmark_main cmgp_warnings)
  target_compile_definitions(${bench_name} PRIVATE CMGP_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/examples/problems")
endforeach()
