// A classic CAN 2.0A frame as every layer of Vertebra sees it: 11-bit identifier, 0..8 data bytes.
// This is the one type shared by protocol codecs, HAL ports and the simulator; it carries no OS types so
// firmware and host code can both use it (the Linux `struct can_frame` stays inside hal/host/socketcan*).
#pragma once

#include <cstdint>

namespace vertebra::protocol {

inline constexpr std::uint32_t kMaxStandardId = 0x7FFu;  // 11-bit identifier space
inline constexpr std::uint8_t kMaxDataLength = 8u;       // classic CAN payload

struct CanFrame {
  std::uint32_t id = 0;    // 11-bit standard identifier (0..0x7FF)
  std::uint8_t length = 0; // DLC, 0..8
  std::uint8_t data[kMaxDataLength] = {};
};

// True when the frame is a well-formed classic standard frame (identifier and length in range).
constexpr bool is_well_formed(const CanFrame& frame) {
  return frame.id <= kMaxStandardId && frame.length <= kMaxDataLength;
}

}  // namespace vertebra::protocol
