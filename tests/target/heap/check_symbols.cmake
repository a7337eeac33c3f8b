# Fails if an image contains (defines or references) any heap or exception-allocation symbol.
#   -DNM=<arm-none-eabi-nm>  -DIMAGE=<elf>
cmake_policy(VERSION 3.25)
execute_process(COMMAND ${NM} -C ${IMAGE} RESULT_VARIABLE status OUTPUT_VARIABLE symbols ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${IMAGE}: ${err}")
endif()
# Square brackets ("[clone .part.0]") would group list elements; semicolons would split them.
string(REPLACE "[" "(" symbols "${symbols}")
string(REPLACE "]" ")" symbols "${symbols}")
string(REPLACE ";" "," symbols "${symbols}")
string(REPLACE "\n" ";" lines "${symbols}")
list(LENGTH lines count)
if(count LESS 20)
  message(FATAL_ERROR "${IMAGE}: only ${count} symbols; is it the right file?")
endif()
set(found "")
foreach(line IN LISTS lines)
  # "<address> <type> <name>" or "         U <name>"
  if(line MATCHES " [A-Za-z] (__wrap_)?(malloc|free|calloc|realloc|_malloc_r|_free_r|_calloc_r|_realloc_r|_sbrk|_sbrk_r|sbrk|__cxa_allocate_exception|__cxa_throw)$"
     OR line MATCHES " [A-Za-z] operator (new|delete)")
    list(APPEND found "${line}")
  endif()
endforeach()
if(found)
  string(REPLACE ";" "\n  " found "${found}")
  message(FATAL_ERROR "${IMAGE} has heap or exception-allocation symbols:\n  ${found}")
endif()
message(STATUS "${IMAGE}: ${count} symbols, none of malloc/free/calloc/realloc/_sbrk/operator new/operator delete")
