# Core unit tests (GoogleTest) and the rulemine tool's tests.
add_executable(core_tests
  test_quantizer.cpp
  test_stats.cpp
  test_predicates.cpp
  test_learner.cpp
  test_search.cpp
  test_law.cpp
  test_decision.cpp
  test_capacity.cpp
  test_format.cpp
  test_neuron_rng.cpp
)
target_link_libraries(core_tests PRIVATE vertebra_core GTest::gtest_main)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR})
vertebra_strict(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
