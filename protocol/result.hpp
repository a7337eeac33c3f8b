// What an encoder or decoder reports. Every codec returns a CodecResult; on any status but kOk the output
// (frame or struct) is left untouched.
#pragma once

#include <cstdint>

namespace vertebra::protocol {

enum class CodecStatus : std::uint8_t {
  kOk = 0,
  kMalformedFrame,  // not a classic standard frame: identifier > 0x7FF or DLC > 8
  kUnknownId,       // identifier outside the message set
  kWrongType,       // a known identifier, but of another message type than this decoder's
  kWrongLength,     // DLC differs from the message's (or, for paged/multiplexed frames, the page's) length
  kOutOfRange,      // a field (or a node id on encode) outside its documented range
};

inline constexpr std::uint8_t kNoOffset = 0xFF;

struct CodecResult {
  CodecStatus status = CodecStatus::kOk;
  // For kOutOfRange: the payload byte where the offending field starts (on encode of a node id: kNoOffset).
  std::uint8_t offset = kNoOffset;

  constexpr bool ok() const { return status == CodecStatus::kOk; }
  static constexpr CodecResult success() { return {}; }
  static constexpr CodecResult failure(CodecStatus status, std::uint8_t offset = kNoOffset) {
    return {status, offset};
  }
  friend constexpr bool operator==(const CodecResult&, const CodecResult&) = default;
};

constexpr const char* to_string(CodecStatus status) {
  switch (status) {
    case CodecStatus::kOk: return "ok";
    case CodecStatus::kMalformedFrame: return "malformed frame (identifier > 0x7FF or DLC > 8)";
    case CodecStatus::kUnknownId: return "unknown identifier";
    case CodecStatus::kWrongType: return "wrong message type for this decoder";
    case CodecStatus::kWrongLength: return "wrong data length";
    case CodecStatus::kOutOfRange: return "value out of range";
  }
  return "invalid status";
}

}  // namespace vertebra::protocol
