// The module's storage flash on the mps2-an386. QEMU's board has no flash controller: its "flash" (SSRAM1, 4 MiB
// at 0) is RAM. Two 80 KiB sectors at 1 MiB, well past any image, stand in for the flash pages a module keeps
// its learner image in (at most 74,868 bytes for app::Cap; on an STM32G474: 2 x 40 pages of 2 KiB in the upper
// part of its 512 KiB, outside the 64 KiB firmware budget),
// with NOR rules enforced by hal::EmulatedFlash. QEMU zeroes that memory at start, where an unused part's flash is
// erased: erase_storage_flash() makes it so. The content lasts as long as the emulator runs, so a restart of
// the node inside one run (init() once more) finds what the previous one saved.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/emulated_flash.hpp"
#include "hal/two_sector_storage.hpp"

namespace vertebra::board {

inline constexpr std::uintptr_t kStorageFlashBase = 0x00100000u;
inline constexpr std::size_t kStorageSectorBytes = 80u * 1024u;
inline constexpr std::size_t kStorageSectors = 2;
inline constexpr std::size_t kStorageProgramUnit = 8;  // an STM32G4 programs double words

using StorageFlash = hal::EmulatedFlash;
using BoardStorage = hal::TwoSectorStorage<StorageFlash>;

// The sectors' memory. The address is the board's memory map, not an object: the one place this cast is the point.
inline std::uint8_t* storage_memory() { return reinterpret_cast<std::uint8_t*>(kStorageFlashBase); }

// The device over that memory (an image keeps one, static, and a BoardStorage on it).
inline StorageFlash make_storage_flash() {
  return StorageFlash(storage_memory(), kStorageSectors, kStorageSectorBytes, kStorageProgramUnit);
}

// What an unused part's flash is: every sector erased.
inline bool erase_storage_flash(StorageFlash& flash) {
  for (std::size_t i = 0; i < flash.sector_count(); ++i) {
    if (flash.erase(i) != hal::StorageStatus::kOk) return false;
  }
  return true;
}

}  // namespace vertebra::board
