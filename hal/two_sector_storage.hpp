// hal::Storage on two sectors of NOR flash (a hal::FlashDevice), so that a save cut short by a reset or a power
// loss leaves the previous blob loadable: each save goes to the sector that does not hold the current blob, and
// that sector's header, programmed last, is what makes the new blob valid.
//
// Sector layout (little-endian): [0..15] header, [16..] the blob.
//   header: magic "VSEC", sequence (uint32, one more than the previous save's), blob length (uint32),
//           CRC-32 of (sequence, blob, length).
// An erased header (0xFF...) is an empty sector. saved() takes the valid sector with the newer sequence; a sector
// whose header is there but whose CRC fails is corrupt: if the other sector is valid it is used, otherwise
// saved() answers kCorrupt. Appends are staged one program unit at a time (the tail padded with 0xFF at commit),
// so the caller may append pieces of any size. saved() checks both sectors (reading each blob once); read() uses
// that result until the next save or erase. Freestanding; the device's program unit must divide 16.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/crc32.hpp"
#include "hal/flash.hpp"
#include "hal/storage.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::hal {

template <FlashDevice Flash>
class TwoSectorStorage {
 public:
  static constexpr std::size_t kHeaderSize = 16;
  static constexpr std::uint32_t kMagic = 0x43455356u;  // "VSEC" little-endian
  static constexpr std::size_t kMaxUnit = 16;

  // Uses sectors `first` and `first + 1` of `flash`.
  TwoSectorStorage(Flash& flash, std::size_t first) : flash_(flash), first_(first) {}

  // False when the device cannot hold this layout (fewer than two sectors from `first`, or a program unit that
  // does not divide the header): every operation then fails with kIoError.
  bool usable() const {
    const std::size_t unit = flash_.program_unit();
    return first_ + 2 <= flash_.sector_count() && unit >= 1 && unit <= kMaxUnit && kHeaderSize % unit == 0 &&
           flash_.sector_size() > kHeaderSize && flash_.sector_size() % unit == 0;
  }

  std::size_t capacity() const { return usable() ? flash_.sector_size() - kHeaderSize : 0; }

  StorageStatus begin_save() {
    writing_ = false;
    if (!usable()) return StorageStatus::kIoError;
    const Scan s = rescan();
    target_ = s.active == 0 ? 1u : 0u;
    sequence_ = s.valid ? s.sequence + 1u : 1u;
    const StorageStatus erased = flash_.erase(first_ + target_);
    if (erased != StorageStatus::kOk) return erased;
    written_ = 0;
    staged_ = 0;
    crc_ = Crc32{};
    crc_.add_u32(sequence_);
    writing_ = true;
    return StorageStatus::kOk;
  }

  StorageStatus append(const std::uint8_t* data, std::size_t size) {
    if (!writing_) return StorageStatus::kNotWriting;
    if (size > capacity() - written_ - staged_) {
      writing_ = false;
      return StorageStatus::kTooLarge;
    }
    const std::size_t unit = flash_.program_unit();
    crc_.add(data, size);
    for (std::size_t i = 0; i < size; ++i) {
      staging_[staged_++] = data[i];
      if (staged_ == unit) {
        const StorageStatus s = flash_.program(first_ + target_, kHeaderSize + written_, staging_.data(), unit);
        if (s != StorageStatus::kOk) {
          writing_ = false;
          return s;
        }
        written_ += unit;
        staged_ = 0;
      }
    }
    return StorageStatus::kOk;
  }

  StorageStatus commit() {
    if (!writing_) return StorageStatus::kNotWriting;
    writing_ = false;
    scanned_ = false;  // the new sector (or, after a failure, nothing) decides from now on
    const std::size_t unit = flash_.program_unit();
    const std::size_t length = written_ + staged_;
    if (staged_ > 0) {
      for (std::size_t i = staged_; i < unit; ++i) staging_[i] = 0xFF;
      const StorageStatus s = flash_.program(first_ + target_, kHeaderSize + written_, staging_.data(), unit);
      if (s != StorageStatus::kOk) return s;
    }
    crc_.add_u32(static_cast<std::uint32_t>(length));
    std::array<std::uint8_t, kHeaderSize> header{};
    protocol::le::put_u32(&header[0], kMagic);
    protocol::le::put_u32(&header[4], sequence_);
    protocol::le::put_u32(&header[8], static_cast<std::uint32_t>(length));
    protocol::le::put_u32(&header[12], crc_.value());
    return flash_.program(first_ + target_, 0, header.data(), header.size());
  }

  LoadResult saved() {
    if (!usable()) return {StorageStatus::kIoError, 0};
    const Scan s = rescan();
    if (s.valid) return {StorageStatus::kOk, s.length};
    return {s.io_error ? StorageStatus::kIoError : s.corrupt ? StorageStatus::kCorrupt : StorageStatus::kEmpty, 0};
  }

  StorageStatus read(std::size_t offset, std::uint8_t* out, std::size_t size) {
    if (!usable()) return StorageStatus::kIoError;
    const Scan s = scanned_ ? scan_ : rescan();  // saved() checked it: reads do not re-read the blob
    if (!s.valid) return s.io_error ? StorageStatus::kIoError : s.corrupt ? StorageStatus::kCorrupt : StorageStatus::kEmpty;
    if (offset > s.length || size > s.length - offset) return StorageStatus::kOutOfRange;
    return flash_.read(first_ + s.active, kHeaderSize + offset, out, size);
  }

  StorageStatus erase() {
    writing_ = false;
    scanned_ = false;
    if (!usable()) return StorageStatus::kIoError;
    for (std::size_t i = 0; i < 2; ++i) {
      const StorageStatus s = flash_.erase(first_ + i);
      if (s != StorageStatus::kOk) return s;
    }
    return StorageStatus::kOk;
  }

 private:
  struct Scan {
    bool valid = false;
    bool corrupt = false;
    bool io_error = false;
    std::size_t active = 2;  // 0 or 1 when valid
    std::uint32_t sequence = 0;
    std::size_t length = 0;
  };

  enum class SectorState : std::uint8_t { kEmpty, kValid, kCorrupt, kIoError };

  // Reads sector i's header and checks its blob's CRC. Cost: one read of the blob.
  SectorState check(std::size_t i, std::uint32_t& sequence, std::size_t& length) const {
    std::array<std::uint8_t, kHeaderSize> header{};
    if (flash_.read(first_ + i, 0, header.data(), header.size()) != StorageStatus::kOk) return SectorState::kIoError;
    bool erased = true;
    for (std::uint8_t b : header) erased = erased && b == 0xFF;
    if (erased) return SectorState::kEmpty;
    if (protocol::le::get_u32(&header[0]) != kMagic) return SectorState::kCorrupt;
    sequence = protocol::le::get_u32(&header[4]);
    length = protocol::le::get_u32(&header[8]);
    if (length > capacity()) return SectorState::kCorrupt;
    Crc32 crc;
    crc.add_u32(sequence);
    std::array<std::uint8_t, 32> chunk{};
    for (std::size_t done = 0; done < length;) {
      const std::size_t n = length - done < chunk.size() ? length - done : chunk.size();
      if (flash_.read(first_ + i, kHeaderSize + done, chunk.data(), n) != StorageStatus::kOk) {
        return SectorState::kIoError;
      }
      crc.add(chunk.data(), n);
      done += n;
    }
    crc.add_u32(static_cast<std::uint32_t>(length));
    return crc.value() == protocol::le::get_u32(&header[12]) ? SectorState::kValid : SectorState::kCorrupt;
  }

  Scan rescan() {
    scan_ = scan();
    scanned_ = true;
    return scan_;
  }

  Scan scan() const {
    Scan s;
    for (std::size_t i = 0; i < 2; ++i) {
      std::uint32_t sequence = 0;
      std::size_t length = 0;
      switch (check(i, sequence, length)) {
        case SectorState::kEmpty: break;
        case SectorState::kCorrupt: s.corrupt = true; break;
        case SectorState::kIoError: s.io_error = true; break;
        case SectorState::kValid:
          // The newer of two valid sectors (sequence numbers compared modulo 2^32).
          if (!s.valid || static_cast<std::int32_t>(sequence - s.sequence) > 0) {
            s.valid = true;
            s.active = i;
            s.sequence = sequence;
            s.length = length;
          }
          break;
      }
    }
    return s;
  }

  Flash& flash_;
  std::size_t first_;
  bool writing_ = false;
  std::size_t target_ = 0;
  std::uint32_t sequence_ = 0;
  std::size_t written_ = 0;
  std::size_t staged_ = 0;
  std::array<std::uint8_t, kMaxUnit> staging_{};
  Crc32 crc_{};
  Scan scan_{};
  bool scanned_ = false;
};

}  // namespace vertebra::hal
