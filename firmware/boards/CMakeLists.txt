# Boards the module firmware runs on (cross builds only). Each board folder provides startup, linker scripts and
# the board HAL; the QEMU mps2-an386 board also provides the helpers that turn a program into a runnable image.
add_subdirectory(mps2_an386)
