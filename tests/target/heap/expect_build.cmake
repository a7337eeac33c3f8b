# Builds one target of the build tree and checks the outcome.
#   -DBUILD_DIR=<build tree>  -DTARGET=<target>
#   -DEXPECT=success|failure
#   -DEXPECT_OUTPUT=<regex>   must match the build output (for failure: the reason, e.g. the undefined symbol)
cmake_policy(VERSION 3.25)
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
set(output "${out}${err}")
if(EXPECT STREQUAL "success")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${TARGET}: expected the build to succeed, it failed:\n${output}")
  endif()
else()
  if(status EQUAL 0)
    message(FATAL_ERROR "${TARGET}: expected the build to fail, it succeeded:\n${output}")
  endif()
endif()
if(DEFINED EXPECT_OUTPUT AND NOT output MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "${TARGET}: build output does not match '${EXPECT_OUTPUT}':\n${output}")
endif()
message(STATUS "${TARGET}: build ${EXPECT}, as expected")
