// Bits on the wire per frame and the bus load they make (classic CAN 2.0A base frames).
//
// An 11-bit-identifier data frame with n data bytes has 47 + 8n bits without stuffing:
//   SOF 1, identifier 11, RTR 1, IDE 1, r0 1, DLC 4, data 8n, CRC 15, CRC delimiter 1, ACK slot 1,
//   ACK delimiter 1, end of frame 7, intermission 3.
// Bit stuffing covers SOF through the CRC (34 + 8n bits); in the worst case the first stuff bit comes after
// 5 bits and each further one after 4 more (the stuff bit itself starts the next run), giving
// floor((34 + 8n - 1) / 4) stuff bits (Davis, Burns, Bril, Lukkien 2007, "Controller Area Network (CAN)
// schedulability analysis: Refuted, revisited and revised"). So n = 8 gives 111 + 24 = 135 bits, and in
// general worst_case_frame_bits(n) = 55 + 10n. vcan has no bit timing; load is computed from frames sent.
#pragma once

#include <array>
#include <cstdint>

#include "protocol/codec.hpp"
#include "protocol/ids.hpp"

namespace vertebra::protocol {

// A DLC above 8 (possible in the 4-bit field) still carries 8 data bytes on classic CAN.
constexpr std::uint32_t data_bytes_for_dlc(std::uint8_t dlc) { return dlc > kMaxDataLength ? kMaxDataLength : dlc; }

constexpr std::uint32_t unstuffed_frame_bits(std::uint8_t dlc) { return 47u + 8u * data_bytes_for_dlc(dlc); }

constexpr std::uint32_t worst_case_stuff_bits(std::uint8_t dlc) {
  return (34u + 8u * data_bytes_for_dlc(dlc) - 1u) / 4u;
}

constexpr std::uint32_t worst_case_frame_bits(std::uint8_t dlc) {
  return unstuffed_frame_bits(dlc) + worst_case_stuff_bits(dlc);
}

// Frames counted per message type, indexed by static_cast<size_t>(MessageType).
using TypeCounts = std::array<std::uint64_t, kMessageTypeCount>;

// Worst-case bits for these frame counts, each type at its max_length (unknown frames at 8 bytes).
constexpr std::uint64_t worst_case_bits(const TypeCounts& counts) {
  std::uint64_t bits = 0;
  for (std::uint8_t t = 0; t < kMessageTypeCount; ++t) {
    const auto type = static_cast<MessageType>(t);
    const std::uint8_t length = type == MessageType::kUnknown ? kMaxDataLength : max_length(type);
    bits += counts[t] * worst_case_frame_bits(length);
  }
  return bits;
}

// Worst-case bits of one control cycle: SYNC, REWARD, and per module SENSOR, MOTOR and SAMPLE.
constexpr std::uint64_t cycle_bits_worst_case(std::uint32_t modules) {
  return worst_case_frame_bits(kSyncLength) + worst_case_frame_bits(kRewardLength) +
         std::uint64_t{modules} * (worst_case_frame_bits(kSensorLength) + worst_case_frame_bits(kMotorLength) +
                                   worst_case_frame_bits(kSampleLength));
}

// Share of the bus's capacity (0..1, above 1 when overloaded) that `bits` use over `seconds`.
constexpr double bus_load(std::uint64_t bits, double seconds, std::uint32_t bitrate) {
  if (seconds <= 0.0 || bitrate == 0) return 0.0;
  return static_cast<double>(bits) / (seconds * static_cast<double>(bitrate));
}

// Frames of this DLC the bus can carry per second, back to back, in the worst case.
constexpr std::uint32_t max_frames_per_second(std::uint8_t dlc, std::uint32_t bitrate) {
  return bitrate / worst_case_frame_bits(dlc);
}

}  // namespace vertebra::protocol
