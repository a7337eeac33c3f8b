// NOR flash as a module MCU has it: a few sectors that are erased whole (every byte 0xFF) and then programmed in
// aligned units, each unit once per erase. hal::TwoSectorStorage (two_sector_storage.hpp) builds the Storage a
// module saves its learner image to on top of such a device. The board supplies the device: a flash controller
// driver on a real part, hal::EmulatedFlash over memory under QEMU and in host tests.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>

#include "hal/storage.hpp"

namespace vertebra::hal {

// sector_count(), sector_size(): the geometry; program_unit(): bytes one program operation writes (8 on an
// STM32G4, a double word); sector_size() is a multiple of it.
// erase(sector):                        every byte of the sector becomes 0xFF.
// program(sector, offset, data, size):  offset and size multiples of program_unit(), the bytes erased since.
// read(sector, offset, out, size):      any bytes.
// Each returns kOk, or kIoError when the device failed (or the arguments are outside the device).
template <class F>
concept FlashDevice = requires(F& flash, std::size_t n, const std::uint8_t* data, std::uint8_t* out) {
  { flash.sector_count() } -> std::same_as<std::size_t>;
  { flash.sector_size() } -> std::same_as<std::size_t>;
  { flash.program_unit() } -> std::same_as<std::size_t>;
  { flash.erase(n) } -> std::same_as<StorageStatus>;
  { flash.program(n, n, data, n) } -> std::same_as<StorageStatus>;
  { flash.read(n, n, out, n) } -> std::same_as<StorageStatus>;
};

}  // namespace vertebra::hal
