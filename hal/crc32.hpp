// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320): the integrity check of stored blobs (FileStorage's
// file, the learner image) and the fingerprint of a configuration. Freestanding: the firmware uses it too.
// Check value: crc32("123456789") == 0xCBF43926.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace vertebra::hal {

// Incremental form: feed bytes in any pieces, value() is the CRC of all of them.
class Crc32 {
 public:
  constexpr void add(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) add_u8(data[i]);
  }
  constexpr void add_u8(std::uint8_t byte) {
    state_ ^= byte;
    for (int bit = 0; bit < 8; ++bit) state_ = (state_ >> 1) ^ (0xEDB88320u & (0u - (state_ & 1u)));
  }
  // Little-endian, so a fingerprint is the same on every machine.
  constexpr void add_u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) add_u8(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
  }
  constexpr void add_f32(float v) { add_u32(std::bit_cast<std::uint32_t>(v)); }
  constexpr std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
  Crc32 crc;
  crc.add(data, size);
  return crc.value();
}

static_assert(Crc32{}.value() == 0u);

}  // namespace vertebra::hal
