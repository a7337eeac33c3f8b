// Random frames (seeded, so every run sees the same ones) never crash a decoder and always yield a status;
// a frame that decodes re-encodes to itself (each payload has exactly one encoding).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>

#include "protocol/codec.hpp"
#include "protocol/rule_record.hpp"
#include "tests/protocol/frame_helpers.hpp"

namespace vertebra::protocol {
namespace {

constexpr std::uint32_t kSeed = 20240501;
constexpr int kFramesPerMode = 40000;

struct Tally {
  int ok = 0;
  std::array<int, 6> by_status = {};
};

template <class M>
void check_decoder(const CanFrame& frame, Tally& tally) {
  M out{};
  const CodecResult result = decode(frame, out);
  ASSERT_LE(static_cast<int>(result.status), static_cast<int>(CodecStatus::kOutOfRange));
  ++tally.by_status[static_cast<std::size_t>(result.status)];
  if (!result.ok()) {
    ASSERT_NE(result.status, CodecStatus::kOk);
    return;
  }
  ++tally.ok;
  CanFrame again;
  const CodecResult encoded = encode(out, again);
  ASSERT_TRUE(encoded.ok()) << "decoded but does not re-encode: id 0x" << std::hex << frame.id;
  ASSERT_TRUE(testing::same_frame(frame, again)) << "re-encoding differs: id 0x" << std::hex << frame.id;
}

void check_all(const CanFrame& frame, Tally& tally) {
  check_decoder<Sync>(frame, tally);
  check_decoder<Reward>(frame, tally);
  check_decoder<Sensor>(frame, tally);
  check_decoder<Motor>(frame, tally);
  check_decoder<Sample>(frame, tally);
  check_decoder<StatusSummary>(frame, tally);
  check_decoder<StatusFrameErrors>(frame, tally);
  check_decoder<StatusLearningErrors>(frame, tally);
  check_decoder<StatusIoErrors>(frame, tally);
  check_decoder<StatusLiveness>(frame, tally);
  check_decoder<StatusRoleAndJoint>(frame, tally);
  check_decoder<StatusLostFrames>(frame, tally);
  check_decoder<StatusMendedFrames>(frame, tally);
  check_decoder<ServiceRequest>(frame, tally);
  check_decoder<ServiceResponse>(frame, tally);
  StatusPage page;
  (void)status_page(frame, page);
  (void)classify(frame.id);
}

CanFrame random_frame(std::mt19937& rng, bool known_ids_only) {
  CanFrame frame;
  if (known_ids_only) {
    // Valid identifiers: one of the message types, a node the type allows most of the time.
    const std::uint32_t functions[] = {kFunctionSync, kFunctionReward, kFunctionSensor, kFunctionMotor,
                                       kFunctionSample, kFunctionServiceRequest, kFunctionServiceResponse,
                                       kFunctionStatus};
    const std::uint32_t function = functions[rng() % 8];
    const std::uint32_t node = (rng() % 4 == 0) ? rng() % 64 : (function <= 2 ? kPlantNodeId : 1 + rng() % 60);
    frame.id = (function << 6) | node;
  } else {
    frame.id = rng() % 0x1000;  // includes identifiers above 0x7FF
  }
  frame.length = static_cast<std::uint8_t>(rng() % (known_ids_only ? 9 : 16));  // beyond 8 too
  for (auto& byte : frame.data) {
    // Bias towards small values so range-checked fields are often valid.
    const std::uint32_t r = rng();
    byte = static_cast<std::uint8_t>((r & 0x300) == 0 ? (r & 0x03) : (r & 0xFF));
  }
  return frame;
}

TEST(Fuzz, RandomFramesAlwaysGiveAStatus) {
  std::mt19937 rng(kSeed);
  Tally tally;
  for (int i = 0; i < kFramesPerMode; ++i) {
    check_all(random_frame(rng, false), tally);
    if (HasFatalFailure()) return;
  }
  for (int i = 0; i < kFramesPerMode; ++i) {
    check_all(random_frame(rng, true), tally);
    if (HasFatalFailure()) return;
  }
  // Every status must occur, or the generator is not exercising the decoders.
  for (std::size_t s = 0; s < tally.by_status.size(); ++s) {
    EXPECT_GT(tally.by_status[s], 0) << to_string(static_cast<CodecStatus>(s));
  }
  EXPECT_GT(tally.ok, 1000);
}

TEST(Fuzz, RandomRuleRecordsDecodeOrFailCleanly) {
  std::mt19937 rng(kSeed + 1);
  int ok = 0;
  for (int i = 0; i < 20000; ++i) {
    RuleBytes bytes;
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() % 3 == 0 ? rng() % 4 : rng() & 0xFF);
    RuleRecord rule;
    const CodecResult result = decode_rule_record(bytes, rule);
    if (!result.ok()) {
      EXPECT_EQ(result.status, CodecStatus::kOutOfRange);
      EXPECT_LT(result.offset, kRuleRecordSize);
      continue;
    }
    ++ok;
    RuleBytes again{};
    ASSERT_TRUE(encode_rule_record(rule, again).ok());
    ASSERT_EQ(again, bytes);
  }
  EXPECT_GT(ok, 10);
}

}  // namespace
}  // namespace vertebra::protocol
