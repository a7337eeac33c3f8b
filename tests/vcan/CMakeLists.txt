# vcan suite: tests that need SocketCAN interfaces. ctest runs each one through tools/vcan-run, which provides
# vcan0.. natively when the kernel has vcan and otherwise boots user-mode Linux (about 1.5 s per test binary,
# so cases are grouped into few binaries). All carry the label `vcan`: `ctest -L vcan` runs just these.
set(vcan_run ${PROJECT_SOURCE_DIR}/tools/vcan-run)

function(vertebra_vcan_gtest name)
  add_executable(vcan_${name} ${ARGN})
  target_link_libraries(vcan_${name} PRIVATE vertebra_hal_host GTest::gtest_main)
  target_include_directories(vcan_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  vertebra_strict(vcan_${name})
endfunction()

vertebra_vcan_gtest(socketcan_port_test socketcan_port_test.cpp)
find_package(Threads REQUIRED)
target_link_libraries(vcan_socketcan_port_test PRIVATE Threads::Threads)
add_test(NAME vcan.socketcan_port
         COMMAND ${vcan_run} --ifaces 3 --timeout 240 -- $<TARGET_FILE:vcan_socketcan_port_test>)

vertebra_vcan_gtest(can_utils_interop_test can_utils_interop_test.cpp)
add_test(NAME vcan.can_utils_interop
         COMMAND ${vcan_run} --timeout 240 -- $<TARGET_FILE:vcan_can_utils_interop_test>)

# vcan-run itself: exit status, output passthrough, timeout, interfaces, working directory and environment.
add_test(NAME vcan.vcan_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vcan_run_test.sh ${vcan_run})

set_tests_properties(vcan.socketcan_port vcan.can_utils_interop vcan.vcan_run PROPERTIES LABELS vcan TIMEOUT 300)

# Benchmark, not a test (docs/vcan.md): frame round trip and one-way rate between two processes.
add_executable(vcan_socketcan_roundtrip_bench socketcan_roundtrip_bench.cpp)
target_link_libraries(vcan_socketcan_roundtrip_bench PRIVATE vertebra_hal_host)
target_include_directories(vcan_socketcan_roundtrip_bench PRIVATE ${PROJECT_SOURCE_DIR})
vertebra_strict(vcan_socketcan_roundtrip_bench)
