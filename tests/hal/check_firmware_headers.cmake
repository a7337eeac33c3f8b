# Compiles every protocol/ and hal/ interface header on its own with arm-none-eabi-g++ for the Cortex-M4F and
# the firmware flags: proves they are freestanding (newlib has no socket, thread or filesystem headers, so any
# host include fails here). Run as: cmake -DCXX=arm-none-eabi-g++ -DSOURCE_DIR=<repo> -P this_file
file(GLOB headers RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/protocol/*.hpp ${SOURCE_DIR}/hal/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no headers found under ${SOURCE_DIR}/protocol and ${SOURCE_DIR}/hal")
endif()
set(failed "")
foreach(header ${headers})
  execute_process(
    COMMAND ${CXX} -std=c++20 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
            -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror -Wconversion -Wsign-conversion
            -Wcast-qual -Wundef -Wdouble-promotion -Wshadow -Wold-style-cast
            -I${SOURCE_DIR} -x c++ -fsyntax-only -include ${header} /dev/null
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0)
    message("${header}: does not compile for the Cortex-M4F:\n${err}")
    list(APPEND failed ${header})
  endif()
endforeach()
list(LENGTH headers count)
if(failed)
  message(FATAL_ERROR "headers failing the firmware build: ${failed}")
endif()
message("${count} protocol/hal headers compile for the Cortex-M4F")
