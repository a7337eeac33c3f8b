# Simulator tests: config parsing and errors, model construction, servo, gaits, recorder, sweep, CLI.
add_executable(sim_tests
  test_config.cpp
  test_model.cpp
  test_servo.cpp
  test_gaits.cpp
  test_recorder.cpp
  test_sweep.cpp
  test_cli.cpp
  test_progress.cpp
  test_run_progress.cpp
  test_streaming_progress.cpp
  test_turn_credit.cpp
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
