# Runs a target image under the emulator and checks its exit status and its output.
#   -DEMULATOR=<emulator command, arguments separated by '|'>
#   -DIMAGE=<elf>           -DAPPEND=<text for QEMU's -append, optional>
#   -DEXPECT_STATUS=<n>     exact exit status expected
#   -DEXPECT_OUTPUT=<regex>[!!<regex>...]   each must match the combined stdout+stderr
#   -DREJECT_OUTPUT=<regex>[!!<regex>...]   none may match
#   -DTIMEOUT=<seconds>     default 60: a hang is a failure, not a stuck test run
cmake_policy(VERSION 3.25)
string(REPLACE "|" ";" emulator "${EMULATOR}")
set(command ${emulator} ${IMAGE})
if(DEFINED APPEND AND NOT APPEND STREQUAL "")
  list(APPEND command -append "${APPEND}")
endif()
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 60)
endif()
execute_process(COMMAND ${command}
  INPUT_FILE /dev/null
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT ${TIMEOUT})
set(output "${out}${err}")
message("${output}")
if(NOT status STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "${IMAGE}: exit status '${status}', expected ${EXPECT_STATUS}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT EXPECT_OUTPUT STREQUAL "")
  string(REPLACE "!!" ";" patterns "${EXPECT_OUTPUT}")
  foreach(pattern IN LISTS patterns)
    if(NOT output MATCHES "${pattern}")
      message(FATAL_ERROR "${IMAGE}: output does not match '${pattern}'")
    endif()
  endforeach()
endif()
if(DEFINED REJECT_OUTPUT AND NOT REJECT_OUTPUT STREQUAL "")
  string(REPLACE "!!" ";" patterns "${REJECT_OUTPUT}")
  foreach(pattern IN LISTS patterns)
    if(output MATCHES "${pattern}")
      message(FATAL_ERROR "${IMAGE}: output matches the rejected '${pattern}'")
    endif()
  endforeach()
endif()
message(STATUS "${IMAGE}: exit status ${status} and output as expected")
