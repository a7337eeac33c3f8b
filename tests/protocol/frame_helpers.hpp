// Small helpers shared by the protocol tests.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <ostream>

#include "protocol/can_frame.hpp"
#include "protocol/result.hpp"

namespace vertebra::protocol {

// Lets GoogleTest print a CodecResult in failure messages.
inline void PrintTo(const CodecResult& result, std::ostream* os) {
  *os << to_string(result.status);
  if (result.offset != kNoOffset) *os << " at byte " << int{result.offset};
}

}  // namespace vertebra::protocol

namespace vertebra::protocol::testing {

inline CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame frame;
  frame.id = id;
  frame.length = static_cast<std::uint8_t>(bytes.size());
  std::uint8_t i = 0;
  for (std::uint8_t b : bytes) frame.data[i++] = b;
  return frame;
}

inline bool same_frame(const CanFrame& a, const CanFrame& b) {
  if (a.id != b.id || a.length != b.length) return false;
  for (std::uint8_t i = 0; i < a.length; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

}  // namespace vertebra::protocol::testing
