# The production-style module image: linked in the module MCU layout (64 KiB flash, 24 KiB RAM with a 2 KiB stack
# reserve: over budget fails the link) with the heap wrapped away (any heap use fails the link); its size is
# printed after every link. Until the module app exists it runs the core's learner for one module of a synthetic
# 6-module robot.
add_executable(vertebra_module_image main.cpp)
target_link_libraries(vertebra_module_image PRIVATE vertebra_synthetic_robot)
vertebra_firmware(vertebra_module_image)
vertebra_target_image(vertebra_module_image MODULE NO_HEAP PRINT_SIZE)
