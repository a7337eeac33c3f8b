// hal::FlashDevice over plain memory with NOR flash rules enforced: programming refuses an unaligned or
// not-erased unit (as an STM32 flash controller does) instead of silently AND-ing bits. Used where there is no
// flash controller to drive: QEMU's mps2-an386 (its "flash" is RAM) and the host tests. It can be told to lose
// power after a number of programmed bytes, to test that an interrupted save leaves the previous blob.
// Freestanding.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/flash.hpp"

namespace vertebra::hal {

class EmulatedFlash {
 public:
  // `memory` must hold sectors * sector_size bytes and outlive the device; its content is kept (a reboot).
  EmulatedFlash(std::uint8_t* memory, std::size_t sectors, std::size_t sector_size, std::size_t program_unit)
      : memory_(memory), sectors_(sectors), sector_size_(sector_size), unit_(program_unit) {}

  std::size_t sector_count() const { return sectors_; }
  std::size_t sector_size() const { return sector_size_; }
  std::size_t program_unit() const { return unit_; }

  StorageStatus erase(std::size_t sector) {
    if (sector >= sectors_ || powered_off()) return StorageStatus::kIoError;
    std::uint8_t* p = memory_ + sector * sector_size_;
    for (std::size_t i = 0; i < sector_size_; ++i) p[i] = 0xFF;
    ++erases_;
    return StorageStatus::kOk;
  }

  StorageStatus program(std::size_t sector, std::size_t offset, const std::uint8_t* data, std::size_t size) {
    if (sector >= sectors_ || offset % unit_ != 0 || size % unit_ != 0 || offset > sector_size_ ||
        size > sector_size_ - offset) {
      return StorageStatus::kIoError;
    }
    std::uint8_t* p = memory_ + sector * sector_size_ + offset;
    for (std::size_t i = 0; i < size; ++i) {
      if (p[i] != 0xFF) return StorageStatus::kIoError;  // programming a unit twice needs an erase between
    }
    for (std::size_t unit = 0; unit < size; unit += unit_) {
      if (powered_off()) return StorageStatus::kIoError;
      for (std::size_t i = 0; i < unit_; ++i) p[unit + i] = data[unit + i];
      programmed_ += unit_;
    }
    return StorageStatus::kOk;
  }

  StorageStatus read(std::size_t sector, std::size_t offset, std::uint8_t* out, std::size_t size) const {
    if (sector >= sectors_ || offset > sector_size_ || size > sector_size_ - offset) return StorageStatus::kIoError;
    const std::uint8_t* p = memory_ + sector * sector_size_ + offset;
    for (std::size_t i = 0; i < size; ++i) out[i] = p[i];
    return StorageStatus::kOk;
  }

  // From now on, every operation fails once `bytes` more bytes have been programmed (a power cut mid-save).
  void lose_power_after(std::size_t bytes) {
    budget_ = bytes;
    armed_ = true;
    programmed_ = 0;
  }
  void restore_power() { armed_ = false; }
  std::size_t erases() const { return erases_; }

 private:
  bool powered_off() const { return armed_ && programmed_ >= budget_; }

  std::uint8_t* memory_;
  std::size_t sectors_;
  std::size_t sector_size_;
  std::size_t unit_;
  std::size_t programmed_ = 0;
  std::size_t budget_ = 0;
  bool armed_ = false;
  std::size_t erases_ = 0;
};

static_assert(FlashDevice<EmulatedFlash>);

}  // namespace vertebra::hal
