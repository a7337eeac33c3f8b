# The node image: the module firmware (app::ModuleNode) linked in the node MCU layout (64 KiB flash, 128 KiB RAM
# with a 2 KiB stack reserve: over budget fails the link) with the heap wrapped away; its size is printed after
# every link. The module image next to it runs the core alone within the module MCU budget (24 KiB RAM, 64 KiB
# flash).
add_executable(vertebra_node_image main.cpp)
target_link_libraries(vertebra_node_image PRIVATE vertebra_app vertebra_core vertebra_protocol)
vertebra_firmware(vertebra_node_image)
vertebra_target_image(vertebra_node_image NODE NO_HEAP PRINT_SIZE)
