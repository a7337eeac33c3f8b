// Codecs of the paged STATUS heartbeat.
#include "protocol/codec.hpp"
#include "protocol/codec_detail.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::protocol {

using detail::check_frame;
using detail::out_of_range;
using detail::start_frame;

namespace {

// Every page: [0] page, [1] a byte (the state on the summary page, the wiring on the liveness page, 0 elsewhere),
// [2..7] three uint16.
struct Page {
  std::uint8_t byte1 = 0;
  std::uint16_t values[3] = {};
};

CodecResult encode_page(std::uint8_t node, StatusPage page, const Page& content, CanFrame& out) {
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kStatus, node, kStatusLength, frame);
  if (!started.ok()) return started;
  frame.data[0] = static_cast<std::uint8_t>(page);
  frame.data[1] = content.byte1;
  for (std::uint8_t i = 0; i < 3; ++i) le::put_u16(frame.data + 2 + 2 * static_cast<std::size_t>(i), content.values[i]);
  out = frame;
  return CodecResult::success();
}

// Decodes a frame of `page`; byte 1 must be 0 unless `byte1_limit` allows more (the summary's state; the
// liveness page checks its wiring byte itself).
CodecResult decode_page(const CanFrame& frame, StatusPage page, std::uint8_t byte1_limit, std::uint8_t& node,
                        Page& content) {
  const CodecResult checked = check_frame(frame, MessageType::kStatus, kStatusLength, node);
  if (!checked.ok()) return checked;
  if (frame.data[0] != static_cast<std::uint8_t>(page)) return out_of_range(0);
  if (frame.data[1] > byte1_limit) return out_of_range(1);
  content.byte1 = frame.data[1];
  for (std::uint8_t i = 0; i < 3; ++i) content.values[i] = le::get_u16(frame.data + 2 + 2 * static_cast<std::size_t>(i));
  return CodecResult::success();
}

}  // namespace

CodecResult status_page(const CanFrame& frame, StatusPage& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kStatus, kStatusLength, node);
  if (!checked.ok()) return checked;
  if (frame.data[0] >= kStatusPageCount) return out_of_range(0);
  out = static_cast<StatusPage>(frame.data[0]);
  return CodecResult::success();
}

CodecResult encode(const StatusSummary& message, CanFrame& out) {
  const auto state = static_cast<std::uint8_t>(message.state);
  if (state >= kNodeStateCount) return out_of_range(1);
  return encode_page(message.node, StatusPage::kSummary,
                     Page{state, {message.common_rules, message.specific_rules, message.cycle}}, out);
}

CodecResult decode(const CanFrame& frame, StatusSummary& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kSummary, kNodeStateCount - 1, node, page);
  if (!result.ok()) return result;
  out = StatusSummary{node, static_cast<NodeState>(page.byte1), page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusFrameErrors& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kFrameErrors,
                     Page{0, {message.malformed_frames, message.unknown_frames, message.receive_overruns}}, out);
}

CodecResult decode(const CanFrame& frame, StatusFrameErrors& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kFrameErrors, 0, node, page);
  if (!result.ok()) return result;
  out = StatusFrameErrors{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusLearningErrors& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kLearningErrors,
                     Page{0, {message.missing_rewards, message.missing_samples, message.table_overflows}}, out);
}

CodecResult decode(const CanFrame& frame, StatusLearningErrors& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kLearningErrors, 0, node, page);
  if (!result.ok()) return result;
  out = StatusLearningErrors{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusIoErrors& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kIoErrors,
                     Page{0, {message.send_failures, message.storage_errors, message.late_frames}}, out);
}

CodecResult decode(const CanFrame& frame, StatusIoErrors& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kIoErrors, 0, node, page);
  if (!result.ok()) return result;
  out = StatusIoErrors{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusLiveness& message, CanFrame& out) {
  if (!is_module_id(message.feeder_module)) return out_of_range(1);
  const auto wiring =
      static_cast<std::uint8_t>(message.feeder_module | (message.plays_head ? kWiringPlaysHead : 0u));
  return encode_page(message.node, StatusPage::kLiveness,
                     Page{wiring, {message.peers_lost, message.peers_back, message.rewirings}}, out);
}

CodecResult decode(const CanFrame& frame, StatusLiveness& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kLiveness, 0xFF, node, page);
  if (!result.ok()) return result;
  const auto feeder = static_cast<std::uint8_t>(page.byte1 & kWiringFeederMask);
  constexpr auto kWiringReserved = static_cast<std::uint8_t>(0xFFu ^ (kWiringFeederMask | kWiringPlaysHead));
  const bool reserved = (page.byte1 & kWiringReserved) != 0;
  if (reserved || !is_module_id(feeder)) return out_of_range(1);
  out = StatusLiveness{node,           feeder,          (page.byte1 & kWiringPlaysHead) != 0,
                       page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusRoleAndJoint& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kRoleAndJoint,
                     Page{0, {message.role_changes, message.role_refusals, message.joint_stalls}}, out);
}

CodecResult decode(const CanFrame& frame, StatusRoleAndJoint& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kRoleAndJoint, 0, node, page);
  if (!result.ok()) return result;
  out = StatusRoleAndJoint{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusLostFrames& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kLostFrames,
                     Page{0, {message.implied_syncs, message.missing_sensors, message.estimated_phases}}, out);
}

CodecResult decode(const CanFrame& frame, StatusLostFrames& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kLostFrames, 0, node, page);
  if (!result.ok()) return result;
  out = StatusLostFrames{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

CodecResult encode(const StatusMendedFrames& message, CanFrame& out) {
  return encode_page(message.node, StatusPage::kMendedFrames,
                     Page{0, {message.mended_samples, message.mended_rewards, message.gapped_horizons}}, out);
}

CodecResult decode(const CanFrame& frame, StatusMendedFrames& out) {
  std::uint8_t node = 0;
  Page page;
  const CodecResult result = decode_page(frame, StatusPage::kMendedFrames, 0, node, page);
  if (!result.ok()) return result;
  out = StatusMendedFrames{node, page.values[0], page.values[1], page.values[2]};
  return CodecResult::success();
}

}  // namespace vertebra::protocol
