# vertebra_hal: the interfaces the module firmware sees (C++20 concepts, header-only, freestanding):
# can_port.hpp, joint_io.hpp, cycle_clock.hpp, storage.hpp, flash.hpp; and freestanding building blocks
# for boards: crc32.hpp, two_sector_storage.hpp (Storage on NOR flash), emulated_flash.hpp (flash over memory).
# The host implementations live in hal/host (target vertebra_hal_host) and never build for the MCU.
add_library(vertebra_hal INTERFACE)
add_library(vertebra::hal ALIAS vertebra_hal)
target_include_directories(vertebra_hal INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${VERTEBRA_INSTALL_INCLUDEDIR}>)
target_link_libraries(vertebra_hal INTERFACE vertebra_protocol)

if(NOT CMAKE_CROSSCOMPILING AND NOT VERTEBRA_FIRMWARE_ONLY)
  add_subdirectory(host)
endif()
