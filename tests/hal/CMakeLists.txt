# HAL suite: the in-process bus, the simulated joint's frames, the serial (SLCAN) CAN bus and the joint on it,
# clocks, storage, and the interfaces compiled as firmware code.
add_executable(hal_tests
  in_process_bus_test.cpp
  frame_faults_test.cpp
  simulated_joint_io_test.cpp
  serial_can_bus_test.cpp
  clocks_test.cpp
  storage_test.cpp
  two_sector_storage_test.cpp)
target_include_directories(hal_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(hal_tests PRIVATE vertebra_hal_host GTest::gtest_main)
vertebra_strict(hal_tests)
target_compile_options(hal_tests PRIVATE -Wconversion -Wsign-conversion)
gtest_discover_tests(hal_tests TEST_PREFIX "hal." DISCOVERY_TIMEOUT 30)

# The interface headers with the firmware flags, in their own object library (those flags forbid exceptions,
# which GoogleTest's own translation units use).
add_library(hal_firmware_interface_probe OBJECT firmware_interfaces_probe.cpp)
target_link_libraries(hal_firmware_interface_probe PRIVATE vertebra_hal)
vertebra_firmware(hal_firmware_interface_probe)
target_sources(hal_tests PRIVATE firmware_interfaces_test.cpp $<TARGET_OBJECTS:hal_firmware_interface_probe>)

# The interface and protocol headers compile for the Cortex-M4F with the firmware flags and no host header.
vertebra_cross_test(NAME hal.interfaces_compile_for_cortex_m4
                    COMMAND ${CMAKE_COMMAND} -DCXX=${VERTEBRA_ARM_CXX} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware_headers.cmake)

# Benchmark of the codecs and the in-process bus (not a test; see docs/protocol.md for figures).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_protocol_bus bench_bus.cpp)
  target_link_libraries(bench_protocol_bus PRIVATE vertebra_hal_host benchmark::benchmark)
  vertebra_strict(bench_protocol_bus)
endif()
