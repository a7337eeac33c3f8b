# Vertebra: a learning locomotion controller for modular robots.
#
# One tree, these kinds of build (CMakePresets.json):
#   host  (presets host-debug, host-asan, host-release): firmware libraries, host HAL, simulator, tools, tests,
#         and the example examples/custom_reward;
#         (hal/ itself skips its host implementations in a cross build)
#   fuzz  (preset fuzz): clang, libFuzzer, ASan and UBSan; only the targets of tests/fuzz (tools/fuzz).
#   cross (preset cortex-m4): the firmware libraries, the QEMU mps2-an386 board and the target tests.
#   firmware only (VERTEBRA_FIRMWARE_ONLY; presets firmware, firmware-cortex-m4): the libraries core, protocol,
#         hal and app and their install rules, nothing else; no simulator dependency is looked for.
# `cmake --install` installs the firmware libraries, their headers and the CMake package Vertebra
# (cmake/install.cmake): find_package(Vertebra COMPONENTS core protocol hal app).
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
option(VERTEBRA_FIRMWARE_ONLY "Only the firmware libraries (core, protocol, hal, app): no simulator, tools or tests" OFF)
if(VERTEBRA_FIRMWARE_ONLY)
  set(VERTEBRA_BUILD_TESTS OFF)
  set(VERTEBRA_FUZZ OFF)
endif()

include(cmake/warnings.cmake)
include(GNUInstallDirs)
# Installed headers keep their repository paths ("firmware/core/rule.hpp") under include/vertebra/.
set(VERTEBRA_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/vertebra)

if(VERTEBRA_BUILD_TESTS)
  enable_testing()
endif()

# Parts that build for every target.
foreach(part protocol hal firmware/core firmware/app)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(VERTEBRA_FIRMWARE_ONLY)
  # The libraries above are the whole build.
elseif(CMAKE_CROSSCOMPILING)
  foreach(part firmware/boards)
    if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
else()
  # examples/custom_reward: a program on the simulator library, so it builds (and is tested) with it.
  foreach(part sim_host tools examples/custom_reward)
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

include(cmake/install.cmake)
