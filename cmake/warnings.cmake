# Compiler settings shared by every target. Warnings are errors everywhere.
#
# vertebra_strict(target)    : host and tool code (simulator, CLI, tests' own helpers).
# vertebra_firmware(target)  : code that must also run on a module MCU (protocol/, firmware/, hal interfaces):
#                              adds conversion warnings and forbids exceptions and RTTI, so the host build of the
#                              firmware is the same code the cross build compiles.

function(vertebra_strict target)
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PRIVATE)
  endif()
  target_compile_options(${target} ${scope}
    -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  # GCC 12 at -O2/-O3 reports a false -Wrestrict inside libstdc++'s std::string concatenation (GCC bug 105329,
  # fixed in GCC 13); with -Werror that breaks every optimised build of ordinary host code. Off for GCC 12 only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} ${scope} -Wno-restrict)
  endif()
endfunction()

function(vertebra_firmware target)
  vertebra_strict(${target})
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PRIVATE)
  endif()
  target_compile_options(${target} ${scope}
    -Wconversion -Wsign-conversion -Wcast-qual -Wundef
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
endfunction()
