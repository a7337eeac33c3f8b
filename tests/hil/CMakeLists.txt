# hil suite: host-in-the-loop over SocketCAN (docs/hil.md). The end-to-end tests run the `vertebra` executable
# (node, sim, hil, learn) and can-utils through tools/vcan-run, in one binary so that user-mode Linux boots once;
# they carry the label `vcan`. The decoder test and the wait and status-file tests need no CAN interface.
find_package(nlohmann_json REQUIRED)
set(hil_work_dir ${CMAKE_CURRENT_BINARY_DIR}/work)

function(vertebra_hil_gtest name)
  add_executable(hil_${name} ${ARGN})
  target_link_libraries(hil_${name} PRIVATE vertebra_hal_host vertebra_protocol nlohmann_json::nlohmann_json
                                            GTest::gtest_main)
  target_include_directories(hil_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(hil_${name} PRIVATE VERTEBRA_EXE="$<TARGET_FILE:vertebra>"
                                                 VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 VERTEBRA_TEST_WORK_DIR="${hil_work_dir}")
  add_dependencies(hil_${name} vertebra)
  vertebra_strict(hil_${name})
endfunction()

vertebra_hil_gtest(vcan_test hil_vcan_test.cpp)
target_link_libraries(hil_vcan_test PRIVATE vertebra_hil)  # the status-file reader
add_test(NAME hil.vcan
         COMMAND ${PROJECT_SOURCE_DIR}/tools/vcan-run --timeout 600 -- $<TARGET_FILE:hil_vcan_test>)
set_tests_properties(hil.vcan PROPERTIES LABELS "vcan;hil" TIMEOUT 700)

vertebra_hil_gtest(candump_decode_test candump_decode_test.cpp)
gtest_discover_tests(hil_candump_decode_test TEST_PREFIX "hil." PROPERTIES LABELS hil)

# The processes' waits, the relay's line waker and the status files (sim_host/hil): no CAN needed.
vertebra_hil_gtest(process_test io_wait_test.cpp line_waker_test.cpp status_file_test.cpp)
target_link_libraries(hil_process_test PRIVATE vertebra_hil)
gtest_discover_tests(hil_process_test TEST_PREFIX "hil." PROPERTIES LABELS hil)

# The bus node image under QEMU on the bus (label qemu; test preset host-qemu, tools/test's qemu step): needs the
# image of the cortex-m4 build. The outer test runs on the host and starts tools/vcan-run itself; the inner one
# is what it runs inside, as the plant of one QEMU node.
set(VERTEBRA_BUS_NODE_IMAGE
    ${PROJECT_SOURCE_DIR}/build/cortex-m4/firmware/boards/mps2_an386/bus_node_image/vertebra_bus_node_image.elf
    CACHE FILEPATH "The bus node image the qemu tests run (the cortex-m4 preset builds it)")
vertebra_hil_gtest(qemu_inner hil_qemu_inner.cpp)
vertebra_hil_gtest(qemu_test hil_qemu_test.cpp)
target_link_libraries(hil_qemu_test PRIVATE vertebra_hil)
target_compile_definitions(hil_qemu_test PRIVATE VERTEBRA_BUS_NODE_IMAGE="${VERTEBRA_BUS_NODE_IMAGE}"
                                                 VERTEBRA_QEMU_INNER="$<TARGET_FILE:hil_qemu_inner>")
add_dependencies(hil_qemu_test hil_qemu_inner)
add_test(NAME hil.qemu COMMAND $<TARGET_FILE:hil_qemu_test>)
set_tests_properties(hil.qemu PROPERTIES LABELS "qemu;vcan;hil" TIMEOUT 1500)
