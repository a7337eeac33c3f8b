# App suite: one module node (firmware/app) on an in-process bus with a simulated joint and a manual clock; the
# test plays the plant and the other modules; and the provisioning record that tells a node who it is. The node is
# firmware code, so the suite compiles it with the conversion warnings the firmware build uses.
add_executable(app_tests
  init_test.cpp
  profile_test.cpp
  cycle_test.cpp
  cycle_wrap_test.cpp
  experience_test.cpp
  timeout_test.cpp
  bad_frames_test.cpp
  service_test.cpp
  port_faults_test.cpp
  persistence_test.cpp
  learner_image_test.cpp
  liveness_test.cpp
  joint_stall_test.cpp
  provisioning_test.cpp
  provisioning_file_test.cpp)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(app_tests PRIVATE vertebra_app vertebra_hal_host GTest::gtest_main)
# The provisioning record of the shipped robot files, and its host writer (sim_host/hil/provisioning_file.*).
target_link_libraries(app_tests PRIVATE vertebra_hil)
target_compile_definitions(app_tests PRIVATE VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vertebra_strict(app_tests)
target_compile_options(app_tests PRIVATE -Wconversion -Wsign-conversion)
gtest_discover_tests(app_tests TEST_PREFIX "app." DISCOVERY_TIMEOUT 30 PROPERTIES LABELS app)
