# Integration suite: the learning runner (sim_host/lockstep) end to end: the lockstep timeout, determinism, the
# [learner]/[neurons] parser, the learning metrics and log, the report's counters read from the frames, the
# `vertebra learn` command line, a custom reward, and a short learning run of snake6 that must end above a speed
# threshold.
# Keep it under about two minutes in Debug.
add_executable(integration_tests
  lockstep_timeout_test.cpp
  determinism_test.cpp
  profile_config_test.cpp
  learning_log_test.cpp
  cli_learn_test.cpp
  cli_node_faults_test.cpp
  credit_probe_test.cpp
  learns_to_move_test.cpp
  learner_images_test.cpp
  decisions_test.cpp
  turn_outputs_test.cpp
  progress_test.cpp
  run_report_test.cpp
  faults_test.cpp
  modular_body_test.cpp
  custom_reward_test.cpp)
# custom_reward_test pays the reward of examples/custom_reward.
target_link_libraries(integration_tests PRIVATE vertebra_lockstep example_stay_on_line GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE
  VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTEBRA_CLI="$<TARGET_FILE:vertebra>")
add_dependencies(integration_tests vertebra)
vertebra_strict(integration_tests)
gtest_discover_tests(integration_tests TEST_PREFIX "integration." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS integration TIMEOUT 300)
