# QEMU mps2-an386 (Cortex-M4F): startup, vector table, fault reporting, semihosting, console, tick counter, the
# board's hal implementations (clock, loopback CAN port) and the linker scripts.
# vertebra_target_image() turns an executable target into a runnable image.

# The module MCU budget: 24 KiB RAM including a 2 KiB main stack reserve, 64 KiB flash.
set(VERTEBRA_MODULE_RAM_BYTES 24576 CACHE INTERNAL "module MCU RAM budget (bytes, stack reserve included)")
set(VERTEBRA_MODULE_FLASH_BYTES 65536 CACHE INTERNAL "module MCU flash budget (bytes)")
set(VERTEBRA_MODULE_STACK_BYTES 2048 CACHE INTERNAL "main stack reserve of a module image (bytes)")
# The node budget: the whole module firmware (app::ModuleNode with core::NodeCapacity: the learner and its
# 8,192-sample window, the reward-horizon ring and staged samples, the profile) on a module MCU of the STM32G474
# class, 128 KiB RAM, with the same flash budget and stack reserve (docs/target.md).
set(VERTEBRA_NODE_RAM_BYTES 131072 CACHE INTERNAL "node MCU RAM budget (bytes, stack reserve included)")

# Any heap use fails the link: these symbols are wrapped and no __wrap_* definition exists anywhere.
set(VERTEBRA_NO_HEAP_LINK_FLAGS
    -Wl,--wrap=malloc,--wrap=free,--wrap=calloc,--wrap=realloc,--wrap=_malloc_r,--wrap=_free_r,--wrap=_sbrk
    CACHE INTERNAL "link flags that make any heap use an undefined reference")

configure_file(linker/module_mcu.ld.in ${CMAKE_CURRENT_BINARY_DIR}/module_mcu.ld @ONLY)
# The same template with the node's RAM size.
function(vertebra_configure_node_script)
  set(VERTEBRA_MODULE_RAM_BYTES ${VERTEBRA_NODE_RAM_BYTES})
  configure_file(linker/module_mcu.ld.in ${CMAKE_CURRENT_BINARY_DIR}/node_mcu.ld @ONLY)
endfunction()
vertebra_configure_node_script()
set(VERTEBRA_MPS2_LINKER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/linker CACHE INTERNAL "")
set(VERTEBRA_MPS2_QEMU_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/linker/qemu_mps2_an386.ld CACHE INTERNAL "")
set(VERTEBRA_MPS2_MODULE_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/module_mcu.ld CACHE INTERNAL "")
set(VERTEBRA_MPS2_NODE_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/node_mcu.ld CACHE INTERNAL "")

add_library(vertebra_board_mps2_an386 OBJECT
  board.cpp
  board_clock.cpp
  console.cpp
  faults.cpp
  runtime.cpp
  semihosting.cpp
  stack_guard.cpp
  stack_paint.cpp
  startup.cpp
  text_format.cpp
  tick_counter.cpp
  uart.cpp)
target_include_directories(vertebra_board_mps2_an386 PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_board_mps2_an386 PUBLIC vertebra_hal vertebra_core)
vertebra_firmware(vertebra_board_mps2_an386)

# The serial CAN link (UART 0 with its receive interrupt, SysTick as the idle tick): it defines the external
# interrupt and SysTick handlers, so only the images that talk to a bus over the UART link it.
add_library(vertebra_board_mps2_serial_can OBJECT serial_can/uart0_serial.cpp)
target_include_directories(vertebra_board_mps2_serial_can PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_board_mps2_serial_can PUBLIC vertebra_hal vertebra_protocol)
vertebra_firmware(vertebra_board_mps2_serial_can)

# vertebra_target_image(<executable> [MODULE | NODE] [NO_HEAP] [PRINT_SIZE])
#   Links <executable> with the board's startup and a linker script:
#   default  the QEMU layout (4 MiB flash, 4 MiB RAM, 256 KiB stack): test images;
#   MODULE   the module MCU budget (64 KiB flash, 24 KiB RAM with a 2 KiB stack): an image over budget fails to link;
#   NODE     the node MCU budget (64 KiB flash, 32 KiB RAM with a 2 KiB stack), likewise;
#   NO_HEAP  adds VERTEBRA_NO_HEAP_LINK_FLAGS, so an image that reaches malloc/free/_sbrk fails to link;
#   PRINT_SIZE prints arm-none-eabi-size (text/data/bss) after every link.
#   A link map is written next to the image (<image>.map).
function(vertebra_target_image target)
  cmake_parse_arguments(arg "MODULE;NODE;NO_HEAP;PRINT_SIZE" "" "" ${ARGN})
  if(arg_MODULE)
    set(script ${VERTEBRA_MPS2_MODULE_SCRIPT})
  elseif(arg_NODE)
    set(script ${VERTEBRA_MPS2_NODE_SCRIPT})
  else()
    set(script ${VERTEBRA_MPS2_QEMU_SCRIPT})
  endif()
  target_link_libraries(${target} PRIVATE vertebra_board_mps2_an386)
  target_link_options(${target} PRIVATE
    -T${script} -L${VERTEBRA_MPS2_LINKER_DIR} -Wl,-Map=$<TARGET_FILE:${target}>.map)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${script} ${VERTEBRA_MPS2_LINKER_DIR}/sections.ld)
  if(arg_NO_HEAP)
    target_link_options(${target} PRIVATE ${VERTEBRA_NO_HEAP_LINK_FLAGS})
  endif()
  if(arg_PRINT_SIZE)
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${target}>
      COMMENT "Size of ${target} (bss includes the stack reserves)"
      VERBATIM)
  endif()
endfunction()

# Images that run the core need its library (firmware/core).
if(TARGET vertebra_core)
  add_subdirectory(synthetic)
  add_subdirectory(module_image)
endif()
if(TARGET vertebra_core AND TARGET vertebra_app)
  add_subdirectory(node_image)
  add_subdirectory(bus_node_image)
endif()
