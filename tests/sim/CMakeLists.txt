# Simulator tests: config parsing and errors, model construction, servo, gaits, recorder, sweep, CLI, the
# mission's custom reward.
add_executable(sim_tests
  config_test.cpp
  model_test.cpp
  servo_test.cpp
  gaits_test.cpp
  recorder_test.cpp
  sweep_test.cpp
  cli_test.cpp
  progress_test.cpp
  run_progress_test.cpp
  streaming_progress_test.cpp
  turn_credit_test.cpp
  custom_reward_test.cpp
)
target_link_libraries(sim_tests PRIVATE vertebra_cli GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE
  VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTEBRA_CLI="$<TARGET_FILE:vertebra>")
add_dependencies(sim_tests vertebra)
vertebra_strict(sim_tests)
gtest_discover_tests(sim_tests TEST_PREFIX "sim." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sim)

# Every key the robot-file readers accept is documented in a key table of the docs.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME sim.config_keys_documented
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/config_keys_documented.py ${PROJECT_SOURCE_DIR})
set_tests_properties(sim.config_keys_documented PROPERTIES LABELS sim)
