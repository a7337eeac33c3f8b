# Protocol suite: identifiers, units, every codec (round trips, boundaries, each decode error), the rule
# record transfer, the SLCAN line codec, bus-load arithmetic, a seeded fuzz test, and the DBC check.
add_executable(protocol_tests
  ids_test.cpp
  units_test.cpp
  codec_cycle_test.cpp
  codec_status_test.cpp
  service_test.cpp
  rule_record_test.cpp
  slcan_test.cpp
  bus_load_test.cpp
  fuzz_test.cpp
  dbc_test.cpp)
target_include_directories(protocol_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(protocol_tests PRIVATE vertebra_protocol GTest::gtest_main)
target_compile_definitions(protocol_tests PRIVATE VERTEBRA_DBC_PATH="${PROJECT_SOURCE_DIR}/protocol/vertebra.dbc")
vertebra_strict(protocol_tests)
gtest_discover_tests(protocol_tests TEST_PREFIX "protocol." DISCOVERY_TIMEOUT 30)

# The committed DBC is exactly what protocol/gen_dbc.py writes.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME protocol.dbc_up_to_date
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/protocol/gen_dbc.py --check
                   ${PROJECT_SOURCE_DIR}/protocol/vertebra.dbc)
endif()
