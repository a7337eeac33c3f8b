# Vertebra: a learning locomotion controller for modular robots.
#
# One tree, two kinds of build:
#   host  (presets host-debug, host-release): firmware libraries, host HAL, simulator, tools, tests;
#         (hal/ itself skips its host implementations in a cross build)
#   fuzz  (preset fuzz): clang, libFuzzer, ASan and UBSan; only the targets of tests/fuzz (tools/fuzz).
#   cross (preset cortex-m4): the firmware libraries, the QEMU mps2-an386 board and the target tests.
# Include paths are relative to the repository root ("firmware/core/rule.hpp"), so every #include names the
# folder that owns the header. Dependencies point one way:
#   protocol <- firmware/core <- firmware/app <- firmware/boards, hal/host <- sim_host
cmake_minimum_required(VERSION 3.25)
project(vertebra VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VERTEBRA_BUILD_TESTS "Build the test suites" ON)
option(VERTEBRA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; the `fuzz` preset)" OFF)

include(cmake/warnings.cmake)

if(VERTEBRA_BUILD_TESTS)
  enable_testing()
endif()

# Parts that build for every target.
foreach(part protocol hal firmware/core firmware/app)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(CMAKE_CROSSCOMPILING)
  foreach(part firmware/boards)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
else()
  foreach(part sim_host tools)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
endif()

if(VERTEBRA_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

if(VERTEBRA_FUZZ AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(tests/fuzz)
endif()
