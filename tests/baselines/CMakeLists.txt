# Baseline suite (sim_host/baselines, docs/comparison.md): the methods' parts without a robot, each baseline
# learning something in a short fixed-seed run, the `vertebra baseline` command line, and the benchmarks' table
# code reading runs' files (tools/bench_figures.py). About 20 s in Debug.
add_executable(baselines_tests components_test.cpp learns_test.cpp cli_test.cpp)
target_link_libraries(baselines_tests PRIVATE vertebra_baselines GTest::gtest_main)
target_compile_definitions(baselines_tests PRIVATE
  VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTEBRA_CLI="$<TARGET_FILE:vertebra>")
add_dependencies(baselines_tests vertebra)
vertebra_strict(baselines_tests)
gtest_discover_tests(baselines_tests TEST_PREFIX "baselines." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS baselines TIMEOUT 300)

find_program(VERTEBRA_PYTHON3 python3 REQUIRED)
add_test(NAME baselines.bench_figures
         COMMAND ${VERTEBRA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bench_figures_test.py $<TARGET_FILE:vertebra>)
set_tests_properties(baselines.bench_figures PROPERTIES LABELS baselines TIMEOUT 120)
