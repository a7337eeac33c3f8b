# A reward of one's own (README.md): built with the simulator in every host build, so CI compiles and runs it.
# stay_on_line is a library of its own because the integration tests pay the same reward.
find_package(CLI11 REQUIRED)

add_library(example_stay_on_line STATIC stay_on_line.cpp)
target_include_directories(example_stay_on_line PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(example_stay_on_line PUBLIC vertebra_sim)
vertebra_strict(example_stay_on_line)

add_executable(example_custom_reward main.cpp)
target_link_libraries(example_custom_reward PRIVATE example_stay_on_line vertebra_lockstep CLI11::CLI11)
# The default --robot: configs/snake6.toml of this tree.
target_compile_definitions(example_custom_reward PRIVATE VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vertebra_strict(example_custom_reward)

if(VERTEBRA_BUILD_TESTS)
  # A short run must succeed; tests/integration/custom_reward_test.cpp checks what it pays.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/example_custom_reward_run)
  add_test(NAME examples.custom_reward_runs
           COMMAND example_custom_reward --seconds 10 --seed 1 --out ${out} --overwrite)
  # Bad argv is refused with a message, not a crash.
  add_test(NAME examples.custom_reward_refuses_bad_seconds COMMAND example_custom_reward --seconds nan --out ${out})
  set_tests_properties(examples.custom_reward_refuses_bad_seconds PROPERTIES
                       PASS_REGULAR_EXPRESSION "--seconds: 'nan' is not a finite number")
  set_tests_properties(examples.custom_reward_runs examples.custom_reward_refuses_bad_seconds PROPERTIES
                       LABELS examples TIMEOUT 120)
endif()
