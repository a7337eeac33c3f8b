# Core unit tests (GoogleTest) and the rulemine tool's tests.
add_executable(core_tests
  quantizer_test.cpp
  stats_test.cpp
  predicates_test.cpp
  learner_test.cpp
  search_test.cpp
  law_test.cpp
  decision_test.cpp
  capacity_test.cpp
  format_test.cpp
  rng_test.cpp
)
target_link_libraries(core_tests PRIVATE vertebra_core GTest::gtest_main)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR})
vertebra_strict(core_tests)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# rulemine: the parser and engine as a library, the command line through its exit status and messages.
add_executable(rulemine_tests rulemine_test.cpp)
target_link_libraries(rulemine_tests PRIVATE rulemine_lib GTest::gtest_main)
vertebra_strict(rulemine_tests)
gtest_discover_tests(rulemine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

set(run ${CMAKE_CURRENT_SOURCE_DIR}/run_rulemine.sh $<TARGET_FILE:rulemine>)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME rulemine.good_file COMMAND ${run} 0 "3 samples, 3 neurons, window 3" ${data}/good.csv --min-support 2)
add_test(NAME rulemine.stdin COMMAND sh -c "\"$1\" - < \"$2\"" sh $<TARGET_FILE:rulemine> ${PROJECT_SOURCE_DIR}/data/planted.csv)
add_test(NAME rulemine.demo_dataset COMMAND ${run} 0 "forall i: (i=1) & (x2=2) & (y=3) -> r=0.173 (n=53)"
         ${PROJECT_SOURCE_DIR}/data/planted.csv)
add_test(NAME rulemine.json COMMAND ${run} 0 "\"laws\"" ${PROJECT_SOURCE_DIR}/data/planted.csv --json)
add_test(NAME rulemine.empty_file COMMAND ${run} 2 "empty.csv:1: empty input" ${data}/empty.csv)
add_test(NAME rulemine.missing_column COMMAND ${run} 2 "missing_column.csv:1: missing column 'y'"
         ${data}/missing_column.csv)
add_test(NAME rulemine.non_numeric COMMAND ${run} 2 "non_numeric.csv:3:2: 'abc' is not a level"
         ${data}/non_numeric.csv)
add_test(NAME rulemine.level_out_of_range COMMAND ${run} 2 "level_out_of_range.csv:4:2: level 32 out of range"
         ${data}/level_out_of_range.csv)
add_test(NAME rulemine.wrong_column_count COMMAND ${run} 2 "wrong_columns.csv:3: 3 columns, expected 4"
         ${data}/wrong_columns.csv)
add_test(NAME rulemine.bad_reward COMMAND ${run} 2 "bad_reward.csv:2:4: 'zero' is not a finite real"
         ${data}/bad_reward.csv)
add_test(NAME rulemine.fewer_samples_than_min_support
         COMMAND ${run} 2 "good.csv: 3 samples in the file, fewer than --min-support 5" ${data}/good.csv)
add_test(NAME rulemine.reward_too_large COMMAND ${run} 2 "huge_reward.csv:3: reward 1e+300 is too large" ${data}/huge_reward.csv)
add_test(NAME rulemine.nan_alpha COMMAND ${run} 2 "--alpha: 'nan' is not a finite number" ${data}/good.csv --alpha nan)
add_test(NAME rulemine.negative_window COMMAND ${run} 2 "--window" ${data}/good.csv --window -1)
add_test(NAME rulemine.header_only COMMAND ${run} 2 "no samples" ${data}/header_only.csv)
add_test(NAME rulemine.missing_file COMMAND ${run} 2 "cannot open" ${data}/no_such_file.csv)
add_test(NAME rulemine.bad_flag COMMAND ${run} 2 "--test" ${data}/good.csv --test chi2)
add_test(NAME rulemine.bad_alpha COMMAND ${run} 2 "alpha" ${data}/good.csv --alpha 2)
add_test(NAME rulemine.unknown_flag COMMAND ${run} 2 "--frobnicate" ${data}/good.csv --frobnicate)
add_test(NAME rulemine.d0_above_dmax COMMAND ${run} 2 "above --dmax" ${data}/good.csv --d0 4 --dmax 3)
# The bundled demo dataset is exactly what its documented command generates.
add_test(NAME rulemine.dataset_is_reproducible
         COMMAND sh -c "\"$1\" --generate 4000 --seed 1 | cmp - \"$2\"" sh $<TARGET_FILE:rulemine>
                 ${PROJECT_SOURCE_DIR}/data/planted.csv)

get_property(rulemine_cli_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${rulemine_cli_tests} PROPERTIES LABELS core)

# The host benchmark of one control cycle (docs/learner.md); not a test.
add_subdirectory(bench)
