# Boards the module firmware runs on (cross builds only). Each board folder provides startup, linker scripts and
# the board HAL; the QEMU mps2-an386 board also provides the helpers that turn a program into a runnable image.

# The hal interfaces (header-only concepts) are what a board implements and what firmware/app links; the top level
# adds hal/ to host builds only, so a cross build gets the interface target here (hal/ skips its host part itself).
if(NOT TARGET vertebra_hal AND EXISTS ${PROJECT_SOURCE_DIR}/hal/CMakeLists.txt)
  add_subdirectory(${PROJECT_SOURCE_DIR}/hal ${CMAKE_BINARY_DIR}/hal)
endif()

add_subdirectory(mps2_an386)
