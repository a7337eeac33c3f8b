# Test suites, one folder each. Host suites use GoogleTest; the target suite runs on QEMU mps2-an386.
if(CMAKE_CROSSCOMPILING)
  set(suites target)
else()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(suites core protocol hal sim app integration vcan hil viz package tools baselines)
  # Host tests that cross-compile for the Cortex-M4F need arm-none-eabi-g++ (tools/install-deps --cross). Where it
  # is missing they are still listed, and ctest reports them skipped with this reason; the cross build itself
  # (preset cortex-m4) cannot be configured without it.
  find_program(VERTEBRA_ARM_CXX arm-none-eabi-g++)
  function(vertebra_cross_test)
    cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME" "COMMAND")
    if(VERTEBRA_ARM_CXX)
      add_test(NAME ${arg_NAME} COMMAND ${arg_COMMAND})
    else()
      add_test(NAME ${arg_NAME} COMMAND ${CMAKE_COMMAND} -E echo
               "skipped: arm-none-eabi-g++ was not found when this tree was configured (tools/install-deps --cross)")
      set_tests_properties(${arg_NAME} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: arm-none-eabi-g")
    endif()
  endfunction()
endif()
foreach(suite ${suites})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
