# An example project that uses the installed Vertebra package (docs/library.md): a module learns which gait
# step pays on which ground, and a test checks what it learned.
#   cmake -S examples/rule_engine -B build/example -DCMAKE_PREFIX_PATH=<where Vertebra is installed>
#   cmake --build build/example && ctest --test-dir build/example
# The scenario is a static library of firmware-style code (no heap, no exceptions, no OS header), so the same
# project also cross-compiles with toolchain/arm-none-eabi-cortex-m4f.cmake against a Cortex-M4F install of
# Vertebra (ground_scenario_image: the scenario linked into a bare-metal program); the test is built for the host
# only.
cmake_minimum_required(VERSION 3.25)
project(vertebra_rule_engine_example LANGUAGES CXX)

find_package(Vertebra 0.1 REQUIRED COMPONENTS core protocol hal)

add_library(ground_scenario STATIC ground_scenario.cpp)
target_include_directories(ground_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ground_scenario PUBLIC Vertebra::core Vertebra::protocol Vertebra::hal)
target_compile_options(ground_scenario PRIVATE -Wall -Wextra -Wconversion -Werror
                       $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)

if(CMAKE_CROSSCOMPILING)
  add_executable(ground_scenario_image ground_scenario_image.cpp)
  target_link_libraries(ground_scenario_image PRIVATE ground_scenario)
else()
  enable_testing()
  add_executable(ground_scenario_test ground_scenario_test.cpp)
  target_link_libraries(ground_scenario_test PRIVATE ground_scenario)
  target_compile_options(ground_scenario_test PRIVATE -Wall -Wextra -Werror)
  add_test(NAME ground_scenario COMMAND ground_scenario_test)
endif()
