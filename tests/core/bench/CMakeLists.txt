# bench_core_cycle: one control cycle of a 6-neuron robot on the host (Google Benchmark). Build it Release.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_core_cycle bench_core_cycle.cpp)
  target_link_libraries(bench_core_cycle PRIVATE vertebra_core benchmark::benchmark_main)
  vertebra_strict(bench_core_cycle)
endif()
