# Builds and installs the firmware libraries from SOURCE_DIR with a firmware-only preset into WORK_DIR/prefix,
# then builds examples/rule_engine against that install alone (CMAKE_PREFIX_PATH; the source tree is not on
# its include path) and, for the host, runs its test.
#   cmake -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch> -DPLATFORM=host|cortex-m4 -P installed_example.cmake
if(PLATFORM STREQUAL "host")
  set(preset firmware)
  set(example_args "")
elseif(PLATFORM STREQUAL "cortex-m4")
  set(preset firmware-cortex-m4)
  set(example_args -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/toolchain/arm-none-eabi-cortex-m4f.cmake
                   -DCMAKE_BUILD_TYPE=MinSizeRel)
else()
  message(FATAL_ERROR "PLATFORM must be host or cortex-m4, not '${PLATFORM}'")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(step what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  message("${what}: done")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("configure the ${preset} preset" ${CMAKE_COMMAND} --preset ${preset} -B ${WORK_DIR}/vertebra)
# A firmware-only configure must not look for the simulator's libraries: no package directory of theirs and no
# pkg-config look-up (ODE, cairo and the viewer's libraries are found with pkg-config) in its cache.
file(STRINGS ${WORK_DIR}/vertebra/CMakeCache.txt looked
     REGEX "^(tomlplusplus|CLI11|nlohmann_json|GTest|benchmark|Python3)_DIR:|^pkgcfg_lib_|^PKG_CONFIG_EXECUTABLE:")
if(looked)
  message(FATAL_ERROR "the ${preset} preset looked for simulator dependencies: ${looked}")
endif()
step("build it" ${CMAKE_COMMAND} --build ${WORK_DIR}/vertebra -j 2)
step("install it into ${prefix}" ${CMAKE_COMMAND} --install ${WORK_DIR}/vertebra --prefix ${prefix})
foreach(file lib/cmake/Vertebra/VertebraConfig.cmake include/vertebra/firmware/core/learner.hpp
             include/vertebra/protocol/rule_record.hpp include/vertebra/hal/crc32.hpp)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install lacks ${file}")
  endif()
endforeach()
if(EXISTS ${prefix}/include/vertebra/hal/host)
  message(FATAL_ERROR "the install holds hal/host, the host implementations, which are not part of the package")
endif()

step("configure the example" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/rule_engine -B ${WORK_DIR}/example -G Ninja
     -DCMAKE_PREFIX_PATH=${prefix} ${example_args})
file(STRINGS ${WORK_DIR}/example/CMakeCache.txt found REGEX "^Vertebra_DIR:")
if(NOT found STREQUAL "Vertebra_DIR:PATH=${prefix}/lib/cmake/Vertebra")
  message(FATAL_ERROR "the example found another Vertebra: ${found}")
endif()
step("build the example" ${CMAKE_COMMAND} --build ${WORK_DIR}/example -j 2)
if(PLATFORM STREQUAL "host")
  step("run the example's test" ${CMAKE_CTEST_COMMAND} --test-dir ${WORK_DIR}/example --output-on-failure -V)
  message("${step_output}")
elseif(NOT EXISTS ${WORK_DIR}/example/ground_scenario_image.elf)
  message(FATAL_ERROR "the cross build made no ground_scenario_image.elf")
endif()
