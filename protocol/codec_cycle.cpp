// Codecs of the per-cycle messages: SYNC, REWARD, SENSOR, MOTOR, SAMPLE.
#include "protocol/codec.hpp"
#include "protocol/codec_detail.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::protocol {

using detail::check_frame;
using detail::out_of_range;
using detail::start_frame;

namespace {

// A goal bearing is an angle, or "none".
constexpr bool bearing_raw_valid(std::int16_t raw) { return raw == kNoBearing || angle_raw_in_range(raw); }

}  // namespace

CodecResult encode(const Sync& message, CanFrame& out) {
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kSync, kPlantNodeId, kSyncLength, frame);
  if (!started.ok()) return started;
  le::put_u32(frame.data, message.cycle);
  frame.data[4] = static_cast<std::uint8_t>((message.episode_start ? kSyncEpisodeStart : 0u) |
                                            (message.learning_enabled ? kSyncLearningEnabled : 0u));
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, Sync& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kSync, kSyncLength, node);
  if (!checked.ok()) return checked;
  const std::uint8_t flags = frame.data[4];
  if ((flags & ~kSyncFlagsMask) != 0) return out_of_range(4);
  out.cycle = le::get_u32(frame.data);
  out.episode_start = (flags & kSyncEpisodeStart) != 0;
  out.learning_enabled = (flags & kSyncLearningEnabled) != 0;
  return CodecResult::success();
}

CodecResult encode(const Reward& message, CanFrame& out) {
  if (!speed_raw_in_range(message.reward)) return out_of_range(4);
  // previous: every int16 is valid (a speed, or kNoPreviousReward, the one raw value speeds leave out).
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kReward, kPlantNodeId, kRewardLength, frame);
  if (!started.ok()) return started;
  le::put_u32(frame.data, message.cycle);
  le::put_i16(frame.data + 4, message.reward);
  le::put_i16(frame.data + 6, message.previous);
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, Reward& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kReward, kRewardLength, node);
  if (!checked.ok()) return checked;
  const std::int16_t reward = le::get_i16(frame.data + 4);
  if (!speed_raw_in_range(reward)) return out_of_range(4);
  const std::int16_t previous = le::get_i16(frame.data + 6);
  out.cycle = le::get_u32(frame.data);
  out.reward = reward;
  out.previous = previous;
  return CodecResult::success();
}

CodecResult encode(const Sensor& message, CanFrame& out) {
  if (!angle_raw_in_range(message.horizontal)) return out_of_range(2);
  if (!angle_raw_in_range(message.vertical)) return out_of_range(4);
  if (!bearing_raw_valid(message.bearing)) return out_of_range(6);
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kSensor, message.node, kSensorLength, frame);
  if (!started.ok()) return started;
  le::put_u16(frame.data, message.cycle);
  le::put_i16(frame.data + 2, message.horizontal);
  le::put_i16(frame.data + 4, message.vertical);
  le::put_i16(frame.data + 6, message.bearing);
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, Sensor& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kSensor, kSensorLength, node);
  if (!checked.ok()) return checked;
  const std::int16_t horizontal = le::get_i16(frame.data + 2);
  const std::int16_t vertical = le::get_i16(frame.data + 4);
  if (!angle_raw_in_range(horizontal)) return out_of_range(2);
  const std::int16_t bearing = le::get_i16(frame.data + 6);
  if (!angle_raw_in_range(vertical)) return out_of_range(4);
  if (!bearing_raw_valid(bearing)) return out_of_range(6);
  out = Sensor{node, le::get_u16(frame.data), horizontal, vertical, bearing};
  return CodecResult::success();
}

CodecResult encode(const Motor& message, CanFrame& out) {
  if (!angle_raw_in_range(message.horizontal)) return out_of_range(2);
  if (!angle_raw_in_range(message.vertical)) return out_of_range(4);
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kMotor, message.node, kMotorLength, frame);
  if (!started.ok()) return started;
  le::put_u16(frame.data, message.cycle);
  le::put_i16(frame.data + 2, message.horizontal);
  le::put_i16(frame.data + 4, message.vertical);
  frame.data[6] = message.limp ? kMotorLimp : 0u;
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, Motor& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kMotor, kMotorLength, node);
  if (!checked.ok()) return checked;
  const std::int16_t horizontal = le::get_i16(frame.data + 2);
  const std::int16_t vertical = le::get_i16(frame.data + 4);
  const std::uint8_t flags = frame.data[6];
  if (!angle_raw_in_range(horizontal)) return out_of_range(2);
  if (!angle_raw_in_range(vertical)) return out_of_range(4);
  if ((flags & ~kMotorFlagsMask) != 0) return out_of_range(6);
  out = Motor{node, le::get_u16(frame.data), horizontal, vertical, (flags & kMotorLimp) != 0};
  return CodecResult::success();
}

namespace {

constexpr bool sample_flags_valid(bool no_rule, bool specific_rule) { return !(no_rule && specific_rule); }

// SAMPLE's nibbles: a level 0..kSampleMaxLevel, or kSampleNibbleNone for kAbsentLevel.
constexpr bool sample_level_or_absent(std::uint8_t level) { return level <= kSampleMaxLevel || level == kAbsentLevel; }
constexpr std::uint8_t level_nibble(std::uint8_t level) { return level == kAbsentLevel ? kSampleNibbleNone : level; }
constexpr std::uint8_t nibble_level(std::uint8_t nibble) { return nibble == kSampleNibbleNone ? kAbsentLevel : nibble; }
constexpr std::uint8_t pack_nibbles(std::uint8_t low, std::uint8_t high) {
  return static_cast<std::uint8_t>((low & 0x0Fu) | ((high & 0x0Fu) << 4u));
}
constexpr std::uint8_t low_nibble(std::uint8_t byte) { return static_cast<std::uint8_t>(byte & 0x0Fu); }
constexpr std::uint8_t high_nibble(std::uint8_t byte) { return static_cast<std::uint8_t>(byte >> 4u); }
// Input k's nibble of the two bytes from data[first] on (input 0 in the low nibble of data[first]).
constexpr std::uint8_t nibble(const std::uint8_t* data, std::uint8_t first, std::uint8_t k) {
  const std::uint8_t byte = data[first + k / 2];
  return k % 2 == 0 ? low_nibble(byte) : high_nibble(byte);
}

}  // namespace

CodecResult encode(const Sample& message, CanFrame& out) {
  if (message.output > kSampleMaxLevel) return out_of_range(2);
  for (std::uint8_t k = 0; k < kMaxInputs; ++k) {
    if (!sample_level_or_absent(message.inputs[k])) return out_of_range(static_cast<std::uint8_t>(3 + k / 2));
  }
  if (message.has_previous) {
    if (message.previous_output > kSampleMaxLevel) return out_of_range(2);
    for (std::uint8_t k = 0; k < kMaxInputs; ++k) {
      if (!sample_level_or_absent(message.previous_inputs[k])) {
        return out_of_range(static_cast<std::uint8_t>(5 + k / 2));
      }
    }
  }
  if (!sample_flags_valid(message.no_rule, message.specific_rule)) return out_of_range(7);
  CanFrame frame;
  const CodecResult started = start_frame(MessageType::kSample, message.node, kSampleLength, frame);
  if (!started.ok()) return started;
  le::put_u16(frame.data, message.cycle);
  const std::uint8_t previous_output = message.has_previous ? message.previous_output : kSampleNibbleNone;
  frame.data[2] = pack_nibbles(message.output, previous_output);
  frame.data[3] = pack_nibbles(level_nibble(message.inputs[0]), level_nibble(message.inputs[1]));
  frame.data[4] = pack_nibbles(level_nibble(message.inputs[2]), level_nibble(message.inputs[3]));
  if (message.has_previous) {
    frame.data[5] = pack_nibbles(level_nibble(message.previous_inputs[0]), level_nibble(message.previous_inputs[1]));
    frame.data[6] = pack_nibbles(level_nibble(message.previous_inputs[2]), level_nibble(message.previous_inputs[3]));
  } else {
    frame.data[5] = pack_nibbles(kSampleNibbleNone, kSampleNibbleNone);
    frame.data[6] = pack_nibbles(kSampleNibbleNone, kSampleNibbleNone);
  }
  frame.data[7] = static_cast<std::uint8_t>((message.no_rule ? kSampleNoRule : 0u) |
                                            (message.exploration ? kSampleExploration : 0u) |
                                            (message.specific_rule ? kSampleSpecificRule : 0u));
  out = frame;
  return CodecResult::success();
}

CodecResult decode(const CanFrame& frame, Sample& out) {
  std::uint8_t node = 0;
  const CodecResult checked = check_frame(frame, MessageType::kSample, kSampleLength, node);
  if (!checked.ok()) return checked;
  Sample sample;
  sample.node = node;
  sample.cycle = le::get_u16(frame.data);
  sample.output = low_nibble(frame.data[2]);
  if (sample.output == kSampleNibbleNone) return out_of_range(2);  // a module always has an output
  for (std::uint8_t k = 0; k < kMaxInputs; ++k) {
    sample.inputs[k] = nibble_level(nibble(frame.data, 3, k));
  }
  const std::uint8_t previous_output = high_nibble(frame.data[2]);
  sample.has_previous = previous_output != kSampleNibbleNone;
  if (sample.has_previous) {
    sample.previous_output = previous_output;
    for (std::uint8_t k = 0; k < kMaxInputs; ++k) {
      sample.previous_inputs[k] = nibble_level(nibble(frame.data, 5, k));
    }
  } else if (frame.data[5] != 0xFF || frame.data[6] != 0xFF) {
    // No previous sample: its inputs must say none too, so that a frame has one reading only.
    return out_of_range(frame.data[5] != 0xFF ? 5 : 6);
  }
  const std::uint8_t flags = frame.data[7];
  sample.no_rule = (flags & kSampleNoRule) != 0;
  sample.exploration = (flags & kSampleExploration) != 0;
  sample.specific_rule = (flags & kSampleSpecificRule) != 0;
  if ((flags & ~kSampleFlagsMask) != 0 || !sample_flags_valid(sample.no_rule, sample.specific_rule)) {
    return out_of_range(7);
  }
  out = sample;
  return CodecResult::success();
}

}  // namespace vertebra::protocol
