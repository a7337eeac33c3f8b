// SYNC, REWARD, SENSOR, MOTOR, SAMPLE: byte layouts, round trips, boundary values and every decode error.
#include <gtest/gtest.h>

#include "protocol/codec.hpp"
#include "tests/protocol/frame_helpers.hpp"

namespace vertebra::protocol {
namespace {

using testing::make_frame;

constexpr std::uint32_t kSyncId = 0x040 + kPlantNodeId;
constexpr std::uint32_t kRewardId = 0x080 + kPlantNodeId;

template <class M>
M round_trip(const M& message) {
  CanFrame frame;
  const CodecResult encoded = encode(message, frame);
  EXPECT_TRUE(encoded.ok()) << to_string(encoded.status);
  M decoded{};
  const CodecResult result = decode(frame, decoded);
  EXPECT_TRUE(result.ok()) << to_string(result.status);
  return decoded;
}

template <class M>
CodecResult decode_as(const CanFrame& frame) {
  M out{};
  return decode(frame, out);
}

TEST(Sync, Layout) {
  CanFrame frame;
  ASSERT_TRUE(encode(Sync{0x01020304u, true, true}, frame).ok());
  EXPECT_EQ(frame.id, kSyncId);
  ASSERT_EQ(frame.length, kSyncLength);
  EXPECT_EQ(frame.data[0], 0x04);
  EXPECT_EQ(frame.data[1], 0x03);
  EXPECT_EQ(frame.data[2], 0x02);
  EXPECT_EQ(frame.data[3], 0x01);
  EXPECT_EQ(frame.data[4], 0x03);
  ASSERT_TRUE(encode(Sync{7, false, true}, frame).ok());
  EXPECT_EQ(frame.data[4], kSyncLearningEnabled);
}

TEST(Sync, RoundTripBoundaries) {
  for (std::uint32_t cycle : {0u, 1u, 65535u, 65536u, 0xFFFFFFFFu}) {
    for (int flags = 0; flags < 4; ++flags) {
      const Sync sync{cycle, (flags & 1) != 0, (flags & 2) != 0};
      EXPECT_EQ(round_trip(sync), sync);
    }
  }
}

TEST(Sync, DecodeErrors) {
  EXPECT_EQ(decode_as<Sync>(make_frame(kSyncId, {1, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Sync>(make_frame(kSyncId, {1, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  const CodecResult reserved = decode_as<Sync>(make_frame(kSyncId, {1, 0, 0, 0, 0x04}));
  EXPECT_EQ(reserved.status, CodecStatus::kOutOfRange);
  EXPECT_EQ(reserved.offset, 4);
  EXPECT_EQ(decode_as<Sync>(make_frame(0x041, {1, 0, 0, 0, 0})).status, CodecStatus::kUnknownId);
  EXPECT_EQ(decode_as<Sync>(make_frame(kRewardId, {1, 0, 0, 0, 0})).status, CodecStatus::kWrongType);
  CanFrame bad = make_frame(kSyncId, {1, 0, 0, 0, 0});
  bad.length = 9;
  EXPECT_EQ(decode_as<Sync>(bad).status, CodecStatus::kMalformedFrame);
  bad = make_frame(0x840, {1, 0, 0, 0, 0});
  EXPECT_EQ(decode_as<Sync>(bad).status, CodecStatus::kMalformedFrame);
}

TEST(Sync, FailedDecodeLeavesOutputUntouched) {
  Sync out{42, true, false};
  EXPECT_FALSE(decode(make_frame(kSyncId, {1, 0, 0, 0, 0x80}), out).ok());
  EXPECT_EQ(out, (Sync{42, true, false}));
}

TEST(Reward, LayoutAndBoundaries) {
  CanFrame frame;
  ASSERT_TRUE(encode(Reward{9, -2}, frame).ok());
  EXPECT_EQ(frame.id, kRewardId);
  ASSERT_EQ(frame.length, kRewardLength);
  EXPECT_EQ(frame.data[0], 9);
  EXPECT_EQ(frame.data[4], 0xFE);
  EXPECT_EQ(frame.data[5], 0xFF);
  EXPECT_EQ(frame.data[6], 0x00);  // no previous reward: -32768
  EXPECT_EQ(frame.data[7], 0x80);
  for (std::int16_t r : {std::int16_t{-32767}, std::int16_t{-1}, std::int16_t{0}, std::int16_t{3600},
                         std::int16_t{32767}}) {
    const Reward reward{0xFFFFFFFFu, r};
    EXPECT_EQ(round_trip(reward), reward);
    const Reward with_previous{0x10u, 5, r};
    EXPECT_EQ(round_trip(with_previous), with_previous);
  }
  ASSERT_TRUE(encode(Reward{9, -2, 0x1234}, frame).ok());
  EXPECT_EQ(frame.data[6], 0x34);
  EXPECT_EQ(frame.data[7], 0x12);
}

TEST(Reward, MinusOneUnitBeyondTheRangeIsRejected) {
  CanFrame frame = make_frame(kRewardId, {0, 0, 0, 0, 0, 0, 0, 0});
  const Reward below{1, -32768};
  const CodecResult encoded = encode(below, frame);
  EXPECT_EQ(encoded.status, CodecStatus::kOutOfRange);
  EXPECT_EQ(encoded.offset, 4);
  EXPECT_EQ(frame.id, kRewardId);  // untouched
  const CodecResult decoded = decode_as<Reward>(make_frame(kRewardId, {1, 0, 0, 0, 0x00, 0x80, 0, 0}));
  EXPECT_EQ(decoded.status, CodecStatus::kOutOfRange);
  EXPECT_EQ(decoded.offset, 4);
  EXPECT_EQ(decode_as<Reward>(make_frame(kRewardId, {1, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  // The frame before the repeat was added (6 bytes) is refused as of the wrong length, not misread.
  EXPECT_EQ(decode_as<Reward>(make_frame(kRewardId, {1, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Reward>(make_frame(kSyncId, {1, 0, 0, 0, 0})).status, CodecStatus::kWrongType);
}

TEST(Sensor, LayoutAndRoundTrip) {
  CanFrame frame;
  ASSERT_TRUE(encode(Sensor{5, 0xABCD, 12000, -12000, -31416}, frame).ok());
  EXPECT_EQ(frame.id, 0x0C5u);
  ASSERT_EQ(frame.length, kSensorLength);
  ASSERT_EQ(kSensorLength, 8);
  EXPECT_EQ(frame.data[0], 0xCD);
  EXPECT_EQ(frame.data[1], 0xAB);
  EXPECT_EQ(frame.data[2], 0xE0);  // 12000 = 0x2EE0
  EXPECT_EQ(frame.data[3], 0x2E);
  EXPECT_EQ(frame.data[4], 0x20);  // -12000 = 0xD120
  EXPECT_EQ(frame.data[5], 0xD1);
  EXPECT_EQ(frame.data[6], 0x48);  // -31416 = 0x8548
  EXPECT_EQ(frame.data[7], 0x85);
  for (std::uint8_t node : {kFirstModuleId, std::uint8_t{24}, kMaxModuleId}) {
    for (std::int16_t a : {static_cast<std::int16_t>(-kMaxAngleRaw), std::int16_t{0}, kMaxAngleRaw}) {
      for (std::int16_t bearing : {a, kNoBearing}) {
        const Sensor sensor{node, 65535, a, static_cast<std::int16_t>(-a), bearing};
        EXPECT_EQ(round_trip(sensor), sensor);
      }
    }
  }
}

TEST(Sensor, NoBearingIsItsOwnValue) {
  CanFrame frame;
  ASSERT_TRUE(encode(Sensor{3, 7, 0, 0}, frame).ok());  // a module without a compass
  EXPECT_EQ(frame.data[6], 0x00);
  EXPECT_EQ(frame.data[7], 0x80);
  Sensor out;
  ASSERT_TRUE(decode(frame, out).ok());
  EXPECT_EQ(out.bearing, kNoBearing);
}

TEST(Sensor, RangeErrors) {
  CanFrame frame;
  EXPECT_EQ(encode(Sensor{1, 0, kMaxAngleRaw + 1, 0}, frame), CodecResult::failure(CodecStatus::kOutOfRange, 2));
  EXPECT_EQ(encode(Sensor{1, 0, 0, -kMaxAngleRaw - 1}, frame), CodecResult::failure(CodecStatus::kOutOfRange, 4));
  EXPECT_EQ(encode(Sensor{0, 0, 0, 0}, frame).status, CodecStatus::kOutOfRange);  // node 0
  EXPECT_EQ(encode(Sensor{kPlantNodeId, 0, 0, 0}, frame).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(encode(Sensor{kMaxModuleId + 1, 0, 0, 0}, frame).status, CodecStatus::kOutOfRange);
  EXPECT_EQ(encode(Sensor{1, 0, 0, 0, kMaxAngleRaw + 1}, frame), CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_EQ(encode(Sensor{1, 0, 0, 0, -kMaxAngleRaw - 1}, frame), CodecResult::failure(CodecStatus::kOutOfRange, 6));
  // 31417 = 0x7AB9
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0xB9, 0x7A, 0, 0, 0, 0})),
            CodecResult::failure(CodecStatus::kOutOfRange, 2));
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0, 0, 0x00, 0x80, 0, 0})),
            CodecResult::failure(CodecStatus::kOutOfRange, 4));
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0, 0, 0, 0, 0xB9, 0x7A})),
            CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0, 0, 0, 0, 0x01, 0x80})),  // -32767: neither angle nor none
            CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C1, {0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x0C0, {0, 0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kUnknownId);
  EXPECT_EQ(decode_as<Sensor>(make_frame(0x101, {0, 0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongType);
}

TEST(Sensor, NodeComesFromTheIdentifier) {
  Sensor out;
  ASSERT_TRUE(decode(make_frame(0x0C0 + 17, {1, 0, 0, 0, 0, 0, 0, 0}), out).ok());
  EXPECT_EQ(out.node, 17);
  EXPECT_EQ(out.cycle, 1);
}

TEST(Motor, LayoutRoundTripAndErrors) {
  CanFrame frame;
  ASSERT_TRUE(encode(Motor{2, 3, -5, 6, true}, frame).ok());
  EXPECT_EQ(frame.id, 0x102u);
  ASSERT_EQ(frame.length, kMotorLength);
  EXPECT_EQ(frame.data[2], 0xFB);
  EXPECT_EQ(frame.data[3], 0xFF);
  EXPECT_EQ(frame.data[6], kMotorLimp);
  for (bool limp : {false, true}) {
    const Motor motor{kMaxModuleId, 0xFFFF, kMaxAngleRaw, static_cast<std::int16_t>(-kMaxAngleRaw), limp};
    EXPECT_EQ(round_trip(motor), motor);
  }
  EXPECT_EQ(encode(Motor{1, 0, -kMaxAngleRaw - 1, 0, false}, frame),
            CodecResult::failure(CodecStatus::kOutOfRange, 2));
  EXPECT_EQ(decode_as<Motor>(make_frame(0x101, {0, 0, 0, 0, 0, 0, 0x02})),
            CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_EQ(decode_as<Motor>(make_frame(0x101, {0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Motor>(make_frame(0x0C1, {0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongType);
}

TEST(Sample, LayoutAndRoundTrip) {
  Sample sample;
  sample.node = 4;
  sample.cycle = 0x0102;
  sample.output = 3;
  sample.inputs = {2, kAbsentLevel, kSampleMaxLevel, 0};
  sample.exploration = true;
  sample.specific_rule = true;
  CanFrame frame;
  ASSERT_TRUE(encode(sample, frame).ok());
  EXPECT_EQ(frame.id, 0x144u);
  ASSERT_EQ(frame.length, kSampleLength);
  EXPECT_EQ(frame.data[0], 0x02);
  EXPECT_EQ(frame.data[1], 0x01);
  EXPECT_EQ(frame.data[2], 0xF3);  // output 3, no previous sample
  EXPECT_EQ(frame.data[3], 0xF2);  // input 1 = 2, input 2 absent
  EXPECT_EQ(frame.data[4], 0x0E);  // input 3 = 14, input 4 = 0
  EXPECT_EQ(frame.data[5], 0xFF);  // no previous inputs
  EXPECT_EQ(frame.data[6], 0xFF);
  EXPECT_EQ(frame.data[7], kSampleExploration | kSampleSpecificRule);
  EXPECT_EQ(round_trip(sample), sample);
  sample.specific_rule = false;
  sample.no_rule = true;
  sample.output = kSampleMaxLevel;
  EXPECT_EQ(round_trip(sample), sample);
  // The previous cycle's sample, repeated.
  sample.has_previous = true;
  sample.previous_output = 6;
  sample.previous_inputs = {kAbsentLevel, 1, 11, kAbsentLevel};
  ASSERT_TRUE(encode(sample, frame).ok());
  EXPECT_EQ(frame.data[2], 0x6E);
  EXPECT_EQ(frame.data[5], 0x1F);
  EXPECT_EQ(frame.data[6], 0xFB);
  EXPECT_EQ(round_trip(sample), sample);
  // A sample without a previous one ignores the previous fields: they are not sent.
  sample.has_previous = false;
  ASSERT_TRUE(encode(sample, frame).ok());
  EXPECT_EQ(frame.data[2] >> 4, kSampleNibbleNone);
  Sample back;
  ASSERT_TRUE(decode(frame, back).ok());
  EXPECT_FALSE(back.has_previous);
  EXPECT_EQ(back.previous_inputs[2], kAbsentLevel);
}

TEST(Sample, RangeErrors) {
  Sample sample;
  sample.node = 1;
  CanFrame frame;
  sample.output = kSampleMaxLevel + 1;
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 2));
  sample.output = kAbsentLevel;  // a module always has an output
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 2));
  sample.output = 0;
  sample.inputs[2] = kSampleMaxLevel + 1;
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 4));
  sample.inputs[2] = 0;
  sample.has_previous = true;
  sample.previous_output = kSampleMaxLevel + 1;
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 2));
  sample.previous_output = 0;
  sample.previous_inputs[1] = 63;
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 5));
  sample.previous_inputs[1] = 0;
  sample.no_rule = true;
  sample.specific_rule = true;
  EXPECT_EQ(encode(sample, frame), CodecResult::failure(CodecStatus::kOutOfRange, 7));

  // Output nibble 15 is no output; with no previous sample its inputs must be none too.
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0xFF, 0, 0, 0xFF, 0xFF, 0})),
            CodecResult::failure(CodecStatus::kOutOfRange, 2));
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0xF0, 0, 0, 0x0F, 0xFF, 0})),
            CodecResult::failure(CodecStatus::kOutOfRange, 5));
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0xF0, 0, 0, 0xFF, 0xFE, 0})),
            CodecResult::failure(CodecStatus::kOutOfRange, 6));
  EXPECT_TRUE(decode_as<Sample>(make_frame(0x141, {0, 0, 0x10, 0, 0, 0, 0, 0})).ok());  // a previous sample
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0xF0, 0, 0, 0xFF, 0xFF, 0x08})),
            CodecResult::failure(CodecStatus::kOutOfRange, 7));
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0xF0, 0, 0, 0xFF, 0xFF, 0x05})),
            CodecResult::failure(CodecStatus::kOutOfRange, 7));
  EXPECT_EQ(decode_as<Sample>(make_frame(0x141, {0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kWrongLength);
  EXPECT_EQ(decode_as<Sample>(make_frame(0x17F, {0, 0, 0, 0, 0, 0, 0, 0})).status, CodecStatus::kUnknownId);
}

TEST(Codec, MaxLengths) {
  EXPECT_EQ(max_length(MessageType::kSync), 5);
  EXPECT_EQ(max_length(MessageType::kReward), 8);
  EXPECT_EQ(max_length(MessageType::kSensor), 8);
  EXPECT_EQ(max_length(MessageType::kMotor), 7);
  EXPECT_EQ(max_length(MessageType::kSample), 8);
  EXPECT_EQ(max_length(MessageType::kServiceRequest), 6);
  EXPECT_EQ(max_length(MessageType::kServiceResponse), 8);
  EXPECT_EQ(max_length(MessageType::kStatus), 8);
  EXPECT_EQ(max_length(MessageType::kUnknown), 0);
}

}  // namespace
}  // namespace vertebra::protocol
