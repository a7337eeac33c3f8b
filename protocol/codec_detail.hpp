// Checks shared by the decoders and encoders (internal to protocol/).
#pragma once

#include <cstdint>

#include "protocol/can_frame.hpp"
#include "protocol/ids.hpp"
#include "protocol/result.hpp"

namespace vertebra::protocol::detail {

// Well-formed, known identifier, of type `expected`. On success `node` is the identifier's node.
constexpr CodecResult check_id(const CanFrame& frame, MessageType expected, std::uint8_t& node) {
  if (!is_well_formed(frame)) return CodecResult::failure(CodecStatus::kMalformedFrame);
  const Classified c = classify(frame.id);
  if (!c.known()) return CodecResult::failure(CodecStatus::kUnknownId);
  if (c.type != expected) return CodecResult::failure(CodecStatus::kWrongType);
  node = c.node;
  return CodecResult::success();
}

// check_id and a DLC of exactly `length`.
constexpr CodecResult check_frame(const CanFrame& frame, MessageType expected, std::uint8_t length,
                                  std::uint8_t& node) {
  const CodecResult id = check_id(frame, expected, node);
  if (!id.ok()) return id;
  if (frame.length != length) return CodecResult::failure(CodecStatus::kWrongLength);
  return CodecResult::success();
}

constexpr CodecResult out_of_range(std::uint8_t offset) {
  return CodecResult::failure(CodecStatus::kOutOfRange, offset);
}

// A frame with the identifier of (type, node) and `length` zeroed payload bytes; fails for a node the type
// does not allow.
constexpr CodecResult start_frame(MessageType type, std::uint8_t node, std::uint8_t length, CanFrame& frame) {
  const std::uint32_t id = make_id(type, node);
  if (id == kInvalidId) return out_of_range(kNoOffset);
  frame = CanFrame{};
  frame.id = id;
  frame.length = length;
  return CodecResult::success();
}

}  // namespace vertebra::protocol::detail
