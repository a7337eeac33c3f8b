# Package suite: the firmware libraries installed into a fresh prefix and used from there by the example project
# examples/rule_engine (find_package(Vertebra COMPONENTS core protocol hal)):
#   package.host_example       the `firmware` preset (firmware only: no simulator dependency is looked for)
#                              built and installed, then the example built against the install and its test run;
#   package.cortex_m4_example  the `firmware-cortex-m4` preset built and installed, then the example
#                              cross-compiled against it (its scenario library and a bare-metal link of it).
# Each configures its own small tree under this folder (about 10 s on two cores). Label `package`: the
# host-asan step of tools/test leaves them out (they build without sanitizers, so once is enough).
set(script ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.cmake)
add_test(NAME package.host_example
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/host
                 -DPLATFORM=host -P ${script})
set_tests_properties(package.host_example PROPERTIES LABELS package TIMEOUT 300)
vertebra_cross_test(NAME package.cortex_m4_example
                    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cortex-m4 -DPLATFORM=cortex-m4 -P ${script})
set_tests_properties(package.cortex_m4_example PROPERTIES LABELS package TIMEOUT 300)
