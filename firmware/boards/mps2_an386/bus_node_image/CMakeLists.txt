# The bus node image: the module firmware on the CAN bus over the board's serial CAN link (UART 0, SLCAN), its
# identity from the provisioning page. Linked in the node MCU layout with the heap wrapped away, like the node
# image; `vertebra hil --nodes qemu` runs one per module (docs/hil.md).
add_executable(vertebra_bus_node_image main.cpp)
target_link_libraries(vertebra_bus_node_image PRIVATE vertebra_board_mps2_serial_can vertebra_app vertebra_core
                                                      vertebra_protocol)
vertebra_firmware(vertebra_bus_node_image)
vertebra_target_image(vertebra_bus_node_image NODE NO_HEAP PRINT_SIZE)
