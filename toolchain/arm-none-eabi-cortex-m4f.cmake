# Cross toolchain: arm-none-eabi-g++ 12 (Debian gcc-arm-none-eabi, newlib, libstdc++-arm-none-eabi-newlib) for a
# Cortex-M4F module MCU, hard-float ABI with the single-precision FPU (fpv4-sp-d16).
#
# Images run on QEMU's mps2-an386 (a Cortex-M4F FPGA image); ctest runs every target executable through
# CMAKE_CROSSCOMPILING_EMULATOR, and semihosting carries the program's exit status out as QEMU's.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar CACHE FILEPATH "archiver")
set(CMAKE_RANLIB arm-none-eabi-ranlib CACHE FILEPATH "ranlib")
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "objcopy")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "size")
set(CMAKE_NM arm-none-eabi-nm CACHE FILEPATH "nm")

# There is no OS to run a test executable during configure: try_compile builds a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(VERTEBRA_TARGET_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
# Sections per function and object so --gc-sections drops whatever the image does not reach.
# -fno-math-errno: firmware never reads errno, and with it sqrtf is the FPU's vsqrt instead of a newlib call that
# sets errno through the re-entrancy structure (100 bytes of RAM and a function call per square root).
set(CMAKE_C_FLAGS_INIT "${VERTEBRA_TARGET_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-math-errno")
set(CMAKE_CXX_FLAGS_INIT "${VERTEBRA_TARGET_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-math-errno")
set(CMAKE_ASM_FLAGS_INIT "${VERTEBRA_TARGET_CPU_FLAGS}")
# The board supplies its own startup (no crt0, no crti/crtbegin), newlib-nano supplies memcpy and friends and the
# maths library; no syscall stubs are linked, so anything that reaches stdio or the OS fails the link.
set(CMAKE_EXE_LINKER_FLAGS_INIT "${VERTEBRA_TARGET_CPU_FLAGS} -nostartfiles --specs=nano.specs -Wl,--gc-sections")

set(CMAKE_EXECUTABLE_SUFFIX_C ".elf")
set(CMAKE_EXECUTABLE_SUFFIX_CXX ".elf")
set(CMAKE_EXECUTABLE_SUFFIX_ASM ".elf")

# ctest runs target executables here. The program's exit status comes back through semihosting
# (SYS_EXIT_EXTENDED); its output arrives on QEMU's standard error (semihosting console).
set(CMAKE_CROSSCOMPILING_EMULATOR
    qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native -kernel
    CACHE STRING "command that runs a target executable (the ELF path is appended)")

# Look for programs on the host, for headers and libraries only in the cross environment.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
