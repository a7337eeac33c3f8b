# libFuzzer targets (docs/reliability.md). Built only by the `fuzz` preset (clang, VERTEBRA_FUZZ=ON): every
# library of the tree is then compiled with ASan, UBSan and the fuzzer's coverage instrumentation, and each
# target links libFuzzer's main. `tools/fuzz [SECONDS]` builds them and runs each on a copy of its seed corpus
# (tests/fuzz/corpus/<target>/); `cmake --build --preset fuzz --target fuzzers` builds them all.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VERTEBRA_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
endif()

add_custom_target(fuzzers)

function(vertebra_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  vertebra_strict(${name})
  add_dependencies(fuzzers ${name})
endfunction()

vertebra_fuzzer(fuzz_codecs vertebra_protocol)
vertebra_fuzzer(fuzz_rule_record vertebra_protocol)
vertebra_fuzzer(fuzz_slcan vertebra_protocol)
vertebra_fuzzer(fuzz_learner_image vertebra_app vertebra_hal_host)
vertebra_fuzzer(fuzz_provisioning vertebra_app)
vertebra_fuzzer(fuzz_node vertebra_app vertebra_hal_host)
# The simulator library (the loader, and Plant, which profile_config.cpp names) and the profile's own source,
# rather than the whole learning runner.
vertebra_fuzzer(fuzz_robot_toml vertebra_sim vertebra_app)
target_sources(fuzz_robot_toml PRIVATE ${PROJECT_SOURCE_DIR}/sim_host/lockstep/profile_config.cpp)
vertebra_fuzzer(fuzz_rulemine_csv rulemine_lib)

# Writes the seed corpora (run once by hand; the files are committed): see make_corpus.cpp.
add_executable(fuzz_make_corpus make_corpus.cpp)
target_include_directories(fuzz_make_corpus PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_make_corpus PRIVATE vertebra_protocol vertebra_app vertebra_hal_host)
target_link_options(fuzz_make_corpus PRIVATE -fsanitize=fuzzer-no-link)
vertebra_strict(fuzz_make_corpus)
# clang (not GCC) reports -Wdouble-promotion for three float-to-double initialisations in profile_config.cpp;
# they are exact widenings. Relaxed for this one file of this target only, to leave that file as it is.
set_source_files_properties(${PROJECT_SOURCE_DIR}/sim_host/lockstep/profile_config.cpp TARGET_DIRECTORY fuzz_robot_toml
                            PROPERTIES COMPILE_OPTIONS -Wno-double-promotion)
