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
