# irme_bench: all Google Benchmark suites (bench/<folder>_benchmark.cpp) in one executable.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cpp)
if(bench_sources)
  add_executable(irme_bench ${bench_sources})
  target_link_libraries(irme_bench PRIVATE irme::irme benchmark::benchmark_main)
  target_compile_definitions(irme_bench PRIVATE
    IRME_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    IRME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  irme_warnings(irme_bench)
  set_target_properties(irme_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
