# Target tests: images for QEMU mps2-an386, run by ctest through CMAKE_CROSSCOMPILING_EMULATOR (semihosting carries
# each image's exit status out as QEMU's). Few images, many cases each: QEMU starts in ~0.1 s, linking dominates.

# The harness: registry, check macros, runner and main(); every test image links it.
add_library(vertebra_target_harness OBJECT harness/target_test.cpp harness/main.cpp)
target_include_directories(vertebra_target_harness PUBLIC ${PROJECT_SOURCE_DIR})
vertebra_firmware(vertebra_target_harness)

string(REPLACE ";" "|" target_emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
set(run_expect ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)

# A scenario built with the host compiler, whose report a target image must reproduce (compare_with_host.cmake).
# vertebra_host_reference(<name> <main.cpp> SOURCE_DIRS <dirs> HEADER_DIRS <dirs>): compiles main.cpp with every .cpp
# of SOURCE_DIRS (repository-relative), rebuilt when any .cpp/.hpp of SOURCE_DIRS or .hpp of HEADER_DIRS changes,
# into ${CMAKE_CURRENT_BINARY_DIR}/<name>_host_reference; sets <name>_reference to that path.
find_program(VERTEBRA_HOST_CXX NAMES g++ c++ clang++ DOC "host C++ compiler for the host reference programs")
function(vertebra_host_reference name main)
  cmake_parse_arguments(arg "" "" "SOURCE_DIRS;HEADER_DIRS" ${ARGN})
  set(sources "")
  set(depends "")
  foreach(dir IN LISTS arg_SOURCE_DIRS)
    file(GLOB dir_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
    file(GLOB dir_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.hpp)
    list(APPEND sources ${dir_sources})
    list(APPEND depends ${dir_sources} ${dir_headers})
  endforeach()
  foreach(dir IN LISTS arg_HEADER_DIRS)
    file(GLOB dir_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.hpp)
    list(APPEND depends ${dir_headers})
  endforeach()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}_host_reference)
  add_custom_command(OUTPUT ${out}
    COMMAND ${VERTEBRA_HOST_CXX} -std=c++20 -O2 -ffp-contract=off -fno-math-errno -Wall -Wextra -Werror
            -I${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${main} ${sources} -o ${out}
    DEPENDS ${main} ${depends}
    COMMENT "Building the ${name} scenario's host reference with ${VERTEBRA_HOST_CXX}"
    VERBATIM)
  add_custom_target(vertebra_${name}_host_reference ALL DEPENDS ${out})
  set(${name}_reference ${out} PARENT_SCOPE)
endfunction()

# vertebra_target_test(<name> SOURCES <files...> [LIBRARIES <libs...>]): a harness image registered with ctest.
function(vertebra_target_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE vertebra_target_harness ${arg_LIBRARIES})
  vertebra_firmware(${name})
  vertebra_target_image(${name})
  add_test(NAME target.${name} COMMAND ${name})
  set_tests_properties(target.${name} PROPERTIES TIMEOUT 120 LABELS target)
endfunction()

# --- Board and harness self-test -----------------------------------------------------------------------------------
vertebra_target_test(vertebra_target_selftest SOURCES selftest.cpp board_hal.cpp)

# A deliberately failing image: exactly five failed checks, each reported with file:line.
add_executable(vertebra_target_expect_failures expect_failures.cpp)
target_link_libraries(vertebra_target_expect_failures PRIVATE vertebra_target_harness)
vertebra_firmware(vertebra_target_expect_failures)
vertebra_target_image(vertebra_target_expect_failures)
add_test(NAME target.harness.failing_image_fails COMMAND vertebra_target_expect_failures)
set_tests_properties(target.harness.failing_image_fails PROPERTIES WILL_FAIL TRUE TIMEOUT 60 LABELS target)
add_test(NAME target.harness.failures_are_counted_and_located
  COMMAND ${CMAKE_COMMAND} -DEMULATOR=${target_emulator} -DIMAGE=$<TARGET_FILE:vertebra_target_expect_failures>
          -DEXPECT_STATUS=5
          "-DEXPECT_OUTPUT=expect_failures.cpp:13: check failed!!expect_failures.cpp:14: check failed!!left:  5!!expect_failures.cpp:15: check failed!!expect_failures.cpp:16: check failed!!\"abd\"!!expect_failures.cpp:21: check failed!!OK . ExpectFailures.PassingCaseStillRuns!!3 cases ran, 2 failed, 5 failed checks"
          "-DREJECT_OUTPUT=expect_failures.cpp:22:"
          -P ${run_expect})
set_tests_properties(target.harness.failures_are_counted_and_located PROPERTIES TIMEOUT 60 LABELS target)
add_test(NAME target.harness.filter_selects_cases
  COMMAND ${CMAKE_COMMAND} -DEMULATOR=${target_emulator} -DIMAGE=$<TARGET_FILE:vertebra_target_expect_failures>
          -DAPPEND=PassingCase -DEXPECT_STATUS=0 "-DEXPECT_OUTPUT=1 cases ran, 0 failed"
          -P ${run_expect})
set_tests_properties(target.harness.filter_selects_cases PROPERTIES TIMEOUT 60 LABELS target)

# Faults end the image with a report and board::kExitFault (254) or kExitAbort (252), never a hang.
add_executable(vertebra_target_fault_probe fault_probe.cpp)
vertebra_firmware(vertebra_target_fault_probe)
vertebra_target_image(vertebra_target_fault_probe)
foreach(probe IN ITEMS "udf|254|UsageFault!!UNDEFINSTR!!pc=0x"
                       "div0|254|UsageFault!!DIVBYZERO"
                       "overflow|254|MemManage!!stack"
                       "abort|252|abort\\(\\)")
  string(REPLACE "|" ";" probe "${probe}")
  list(GET probe 0 kind)
  list(GET probe 1 status)
  list(GET probe 2 expected)
  add_test(NAME target.board.fault_${kind}_is_reported
    COMMAND ${CMAKE_COMMAND} -DEMULATOR=${target_emulator} -DIMAGE=$<TARGET_FILE:vertebra_target_fault_probe>
            -DAPPEND=${kind} -DEXPECT_STATUS=${status} "-DEXPECT_OUTPUT=${expected}" -DTIMEOUT=30
            "-DREJECT_OUTPUT=no fault happened"
            -P ${run_expect})
  set_tests_properties(target.board.fault_${kind}_is_reported PROPERTIES TIMEOUT 60 LABELS target)
endforeach()

# --- Heap freedom ----------------------------------------------------------------------------------------------------
# Probes linked exactly like the production image (module layout, heap wrapped). They are not part of "all": the
# tests build them and expect the allocating ones to fail with an undefined __wrap_ symbol, the control to link.
set(expect_build ${CMAKE_CURRENT_SOURCE_DIR}/heap/expect_build.cmake)
foreach(probe IN ITEMS uses_malloc uses_new no_heap)
  add_executable(vertebra_heap_probe_${probe} EXCLUDE_FROM_ALL heap/${probe}.cpp)
  vertebra_firmware(vertebra_heap_probe_${probe})
  vertebra_target_image(vertebra_heap_probe_${probe} MODULE NO_HEAP)
endforeach()
foreach(probe IN ITEMS "uses_malloc|failure|undefined reference to `__wrap_malloc'"
                       "uses_new|failure|undefined reference to `__wrap_malloc'"
                       "no_heap|success|")
  string(REPLACE "|" ";" probe "${probe}")
  list(GET probe 0 name)
  list(GET probe 1 expect)
  list(GET probe 2 pattern)
  add_test(NAME target.heap.link_${name}_${expect}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DTARGET=vertebra_heap_probe_${name}
            -DEXPECT=${expect} "-DEXPECT_OUTPUT=${pattern}" -P ${expect_build})
  # The probes build in this tree: one build at a time.
  set_tests_properties(target.heap.link_${name}_${expect} PROPERTIES
    TIMEOUT 120 LABELS target RESOURCE_LOCK vertebra_build_tree)
endforeach()

# vertebra_budget_image_tests(<short name> <image target> <RAM budget>): the three checks of a production-style
# image: target.heap.<name>_has_no_heap_symbols, target.size.<name>_within_budget (RAM as given, the module flash
# and stack reserve), target.<name>_runs.
function(vertebra_budget_image_tests name image ram_budget)
  add_test(NAME target.heap.${name}_has_no_heap_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=$<TARGET_FILE:${image}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/heap/check_symbols.cmake)
  add_test(NAME target.size.${name}_within_budget
    COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DIMAGE=$<TARGET_FILE:${image}>
            -DRAM_BUDGET=${ram_budget} -DFLASH_BUDGET=${VERTEBRA_MODULE_FLASH_BYTES}
            -DSTACK_RESERVE=${VERTEBRA_MODULE_STACK_BYTES}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake)
  add_test(NAME target.${name}_runs COMMAND ${image})
  set_tests_properties(target.heap.${name}_has_no_heap_symbols target.size.${name}_within_budget
                       target.${name}_runs PROPERTIES TIMEOUT 120 LABELS target)
endfunction()

# The module image (firmware/boards/mps2_an386/module_image): the core, in the module MCU budget (24 KiB RAM,
# 64 KiB flash).
if(TARGET vertebra_module_image)
  vertebra_budget_image_tests(module_image vertebra_module_image ${VERTEBRA_MODULE_RAM_BYTES})
endif()

# The node image (firmware/boards/mps2_an386/node_image): the module node itself, in the node budget.
if(TARGET vertebra_node_image)
  vertebra_budget_image_tests(node_image vertebra_node_image ${VERTEBRA_NODE_RAM_BYTES})
endif()

# The bus node image (firmware/boards/mps2_an386/bus_node_image): the module node on the serial CAN link, in the
# node budget with no heap. It runs on the bus only (hil.qemu in the host build); here, with no provisioning
# record in its page, it must say so and stop.
if(TARGET vertebra_bus_node_image)
  add_test(NAME target.heap.bus_node_image_has_no_heap_symbols
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DIMAGE=$<TARGET_FILE:vertebra_bus_node_image>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/heap/check_symbols.cmake)
  add_test(NAME target.size.bus_node_image_within_budget
    COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DIMAGE=$<TARGET_FILE:vertebra_bus_node_image>
            -DRAM_BUDGET=${VERTEBRA_NODE_RAM_BYTES} -DFLASH_BUDGET=${VERTEBRA_MODULE_FLASH_BYTES}
            -DSTACK_RESERVE=${VERTEBRA_MODULE_STACK_BYTES}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_size.cmake)
  add_test(NAME target.bus_node_image_refuses_a_blank_provisioning_page COMMAND vertebra_bus_node_image)
  set_tests_properties(target.heap.bus_node_image_has_no_heap_symbols target.size.bus_node_image_within_budget
                       target.bus_node_image_refuses_a_blank_provisioning_page PROPERTIES TIMEOUT 120 LABELS target)
  set_tests_properties(target.bus_node_image_refuses_a_blank_provisioning_page PROPERTIES
                       PASS_REGULAR_EXPRESSION "no usable provisioning record at 0x00180000: no provisioning record")
endif()

# --- Instructions per control cycle ----------------------------------------------------------------------------------
# Heap wrapped like the module image, but in the QEMU layout: its instrumentation (a profile buffer) does not
# belong in the module budget, which the module image checks. tools/target-cycle-count runs it for the figures; the
# test only proves the measurement works (calibration under -icount shift=0, a short run): speed is reported in
# docs/target.md, not asserted.
if(TARGET vertebra_synthetic_robot)
  add_executable(vertebra_cycle_count cycle_count/cycle_count.cpp)
  target_link_libraries(vertebra_cycle_count PRIVATE vertebra_synthetic_robot)
  vertebra_firmware(vertebra_cycle_count)
  vertebra_target_image(vertebra_cycle_count NO_HEAP)
  set(icount_emulator ${CMAKE_CROSSCOMPILING_EMULATOR})
  list(INSERT icount_emulator 1 -icount shift=0)
  string(REPLACE ";" "|" icount_emulator "${icount_emulator}")
  add_test(NAME target.cycle_count_measures
    COMMAND ${CMAKE_COMMAND} -DEMULATOR=${icount_emulator} -DIMAGE=$<TARGET_FILE:vertebra_cycle_count>
            "-DAPPEND=cycles=100 expect-icount" -DEXPECT_STATUS=0
            "-DEXPECT_OUTPUT=icount shift=0 in effect!!instructions per cycle: mean [0-9]+, worst [0-9]+!!window=1024/1024"
            -DTIMEOUT=120 -P ${run_expect})
  set_tests_properties(target.cycle_count_measures PROPERTIES TIMEOUT 180 LABELS target)
endif()

# --- The core on the target: quantizer, window, statistics, law test, learner end to end --------------------------
if(TARGET vertebra_core)
  vertebra_target_test(vertebra_target_core
    SOURCES core/quantizer_window.cpp core/statistics.cpp core/learner.cpp
    LIBRARIES vertebra_core)

  # The planted-rule scenario once more, built with the host compiler: the target must report exactly what the host
  # does (the core's statistics are exact integers and its floating point is IEEE-reproducible by design).
  if(VERTEBRA_HOST_CXX)
    vertebra_host_reference(planted host_reference/main.cpp
      SOURCE_DIRS firmware/core HEADER_DIRS protocol tests/target/scenarios)
    add_test(NAME target.learner.planted_rules_match_host
      COMMAND ${CMAKE_COMMAND} -DEMULATOR=${target_emulator} -DIMAGE=$<TARGET_FILE:vertebra_target_core>
              -DHOST=${planted_reference} -DFILTER=Planted "-DBLOCKS=welch|fisher"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.cmake)
    set_tests_properties(target.learner.planted_rules_match_host PROPERTIES TIMEOUT 240 LABELS target)
  endif()
endif()

# --- The module node on the target: app::ModuleNode behind a loopback CAN port, a scripted plant -------------------
if(TARGET vertebra_core AND TARGET vertebra_app)
  vertebra_target_test(vertebra_target_node
    SOURCES node/node.cpp node/provisioning.cpp
    LIBRARIES vertebra_app vertebra_core vertebra_protocol)
  target_link_libraries(vertebra_target_node PRIVATE vertebra_board_mps2_an386)

  # The node scenario built with the host compiler: the target's report must be the host's, line for line.
  if(VERTEBRA_HOST_CXX)
    vertebra_host_reference(node host_reference/node_main.cpp
      SOURCE_DIRS firmware/core protocol
      HEADER_DIRS firmware/app hal firmware/boards/mps2_an386 firmware/boards/mps2_an386/synthetic tests/target/scenarios)
    add_test(NAME target.node.report_matches_host
      COMMAND ${CMAKE_COMMAND} -DEMULATOR=${target_emulator} -DIMAGE=$<TARGET_FILE:vertebra_target_node>
              -DHOST=${node_reference} -DFILTER=LearnsToCopy -DBLOCKS=run -DSCENARIO=node
              -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_with_host.cmake)
    set_tests_properties(target.node.report_matches_host PROPERTIES TIMEOUT 240 LABELS target)
  endif()
endif()
