// The provisioning record (firmware/app/provisioning_record.hpp): its byte layout, an exact round trip of the
// firmware's own profiles and of one that sets every field (unused array entries, odd float bits, a quantizer
// in every state), and every refusal, each on a record altered in one place; a refused record never changes
// the caller's Provisioning. The shipped robot files and the host's writer: provisioning_file_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "firmware/app/provisioning_record.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/crc32.hpp"
#include "node_harness.hpp"
#include "provisioning_support.hpp"

namespace vertebra::app::test {
namespace {

using Quantizer = core::Quantizer<Cap::kLevels>;

// Offsets of the layout comment's fields.
constexpr std::size_t kModuleAt = 10;
constexpr std::size_t kSeedAt = 11;
constexpr std::size_t kProfileAt = 19;
constexpr std::size_t kAlphabetAt = 26;
constexpr std::size_t kInputsAt = 90;
constexpr std::size_t kLearnerAt = 314;
constexpr std::size_t kTimeoutAt = 351;
constexpr std::size_t kCrcAt = 362;

std::uint32_t get_u32(const Bytes& b, std::size_t at) {
  return std::uint32_t{b[at]} | (std::uint32_t{b[at + 1]} << 8) | (std::uint32_t{b[at + 2]} << 16) |
         (std::uint32_t{b[at + 3]} << 24);
}

// A profile that sets every field away from its default, with a thresholds quantizer, the turn outputs, pooled
// experience off, and unused alphabet entries holding -0 and a NaN with a payload.
RobotProfile every_feature_profile() {
  RobotProfile p = snake_step_profile(7, 6, 5, 0.9f, 4, 7, true);
  const float thresholds[] = {-0.5f, -0.1f, 0.2f, 0.6f};
  p.inputs[2].quantizer = Quantizer::thresholds(thresholds, 4);
  p.inputs[3].scope = InputScope::kFollowers;
  p.turn_deviation = -1;
  p.alphabet[6] = {0.25f, -0.5f};
  p.alphabet[7] = {std::bit_cast<float>(0x7FC01234u), -0.0f};
  p.learner.alpha = 0.02f;
  p.learner.min_support = 7;
  p.learner.d0 = 1;
  p.learner.d_max = 3;
  p.learner.test = core::TestKind::kFisher;
  p.learner.exploration = 0.03f;
  p.learner.min_decision_length = 2;
  p.learner.min_decision_inputs = 1;
  p.learner.decision = core::DecisionRule::kOptimistic;
  p.learner.optimism = 1.5f;
  p.learner.slice_budget = 12345;
  p.learner.sample_work_in_budget = false;
  p.learner.window = 4000;
  p.learner.fixed_threshold = true;
  p.learner.threshold = -321;
  p.learner.retrial_samples = 8192;
  p.learner.first_root = 3;
  p.cycle_timeout_us = 777777;
  p.reward_horizon = 4;
  p.error_page_every = 3;
  p.experience = Experience::kOwn;
  p.phase_advance = 2;
  p.phase_lag = 3;
  p.warmup_cycles = 0x1234;
  return p;
}

// The states a quantizer takes where nothing reads it: a uniform one on an output-source slot, an overflowed
// thresholds one (too many thresholds: levels 0) on an empty slot.
RobotProfile unused_states_profile() {
  RobotProfile p = snake_profile(5, 5, 0.8f);
  p.inputs[0].quantizer = Quantizer::uniform(-1.0f, 1.0f, 200);
  std::array<float, 20> many{};
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = static_cast<float>(i);
  p.inputs[3].quantizer = Quantizer::thresholds(many.data(), many.size());
  p.inputs[3].scope = InputScope::kHead;
  p.alphabet[5] = {-0.0f, std::numeric_limits<float>::infinity()};
  p.alphabet[6] = {std::bit_cast<float>(0xFF800001u), std::numeric_limits<float>::denorm_min()};
  return p;
}

TEST(Provisioning, LayoutIsTheDocumentedOne) {
  Provisioning p{3, 0x0123456789ABCDEFull, snake_step_profile(6)};
  p.profile.warmup_cycles = 0x0203;  // two different bytes, so that their order shows
  const Bytes b = encoded(p);
  ASSERT_EQ(b.size(), kProvisioningBytes);
  EXPECT_EQ(kProvisioningBytes, 366u);
  EXPECT_LE(kProvisioningBytes, kMaxProvisioningBytes);
  EXPECT_EQ(b[0], 'V');
  EXPECT_EQ(b[1], 'T');
  EXPECT_EQ(b[2], 'P');
  EXPECT_EQ(b[3], 'R');
  EXPECT_EQ(b[4], kProvisioningVersion);
  EXPECT_EQ(b[5], Cap::kOutputs);
  EXPECT_EQ(b[6], Cap::kInputs);
  EXPECT_EQ(b[7], Cap::kLevels - 1);
  EXPECT_EQ(b[8] | (b[9] << 8), 366);
  EXPECT_EQ(b[kModuleAt], 3);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(b[kSeedAt + i], (0x0123456789ABCDEFull >> (8 * i)) & 0xFFu);
  EXPECT_EQ(b[kProfileAt], 6);                      // modules
  EXPECT_EQ(b[kProfileAt + 1], p.profile.outputs);  // outputs
  EXPECT_EQ(b[kProfileAt + 2], static_cast<int>(AlphabetKind::kStep));
  EXPECT_EQ(b[kProfileAt + 3], 6);  // phases
  EXPECT_EQ(b[kProfileAt + 4], 2);  // turn outputs
  EXPECT_EQ(b[kProfileAt + 6], static_cast<std::uint8_t>(kSnakeLeftSign));
  EXPECT_EQ(get_u32(b, kAlphabetAt + 8), std::bit_cast<std::uint32_t>(p.profile.alphabet[1].horizontal));
  EXPECT_EQ(b[kInputsAt], static_cast<int>(InputSource::kFeederOutput));
  EXPECT_EQ(b[kInputsAt + 1], static_cast<int>(InputScope::kFollowers));
  const std::size_t bearing = kInputsAt + 3 * kProvisioningInputBytes;
  EXPECT_EQ(b[bearing], static_cast<int>(InputSource::kGoalBearing));
  EXPECT_EQ(b[bearing + 2], static_cast<int>(core::QuantizerKind::kUniform));
  EXPECT_EQ(b[bearing + 3], 5);
  EXPECT_EQ(get_u32(b, bearing + 8), std::bit_cast<std::uint32_t>(p.profile.inputs[3].quantizer.hi()));
  EXPECT_EQ(get_u32(b, kLearnerAt), std::bit_cast<std::uint32_t>(p.profile.learner.alpha));
  EXPECT_EQ(get_u32(b, kLearnerAt + 20), p.profile.learner.slice_budget);
  EXPECT_EQ(get_u32(b, kLearnerAt + 32), p.profile.learner.retrial_samples);
  EXPECT_EQ(b[kLearnerAt + 36], p.profile.learner.first_root);
  EXPECT_EQ(get_u32(b, kTimeoutAt), p.profile.cycle_timeout_us);
  EXPECT_EQ(b[kTimeoutAt + 4], p.profile.reward_horizon);
  EXPECT_EQ(b[kTimeoutAt + 5], p.profile.error_page_every);
  EXPECT_EQ(b[kTimeoutAt + 6], static_cast<int>(Experience::kPooled));
  EXPECT_EQ(b[kTimeoutAt + 7], p.profile.phase_advance);
  EXPECT_EQ(b[kTimeoutAt + 8], p.profile.phase_lag);
  EXPECT_EQ(b[kTimeoutAt + 9], 0x03);
  EXPECT_EQ(b[kTimeoutAt + 10], 0x02);
  EXPECT_EQ(get_u32(b, kCrcAt), hal::crc32(b.data(), kCrcAt));
}

TEST(Provisioning, TheFirmwaresOwnProfilesRoundTrip) {
  const std::vector<RobotProfile> profiles = {
      snake_profile(6),
      snake_cycle_profile(6, 6, 1.0f, 3, 5),
      snake_step_profile(6),
      snake_step_profile(24),
      multiped_profile(6),
      multiped_cycle_profile(6),
      multiped_step_profile(6),
      multiped_step_profile(12, 8, 6),
      test_snake(),
      test_multiped(),
  };
  for (const RobotProfile& profile : profiles) {
    ASSERT_EQ(profile.validate(), ProfileError::kOk);
    for (const std::uint8_t module : {std::uint8_t{1}, profile.modules}) {
      expect_round_trip({module, 0xFEDCBA9876543210ull + module, profile});
    }
  }
}

TEST(Provisioning, EveryFieldRoundTrips) {
  const RobotProfile p = every_feature_profile();
  ASSERT_EQ(p.validate(), ProfileError::kOk);
  // Every scalar differs from its default, so a field the record dropped would come back different.
  const RobotProfile d{};
  EXPECT_NE(p.modules, d.modules);
  EXPECT_NE(p.outputs, d.outputs);
  EXPECT_NE(p.alphabet_kind, d.alphabet_kind);
  EXPECT_NE(p.phases, d.phases);
  EXPECT_NE(p.turn_outputs, d.turn_outputs);
  EXPECT_NE(p.turn_deviation, d.turn_deviation);
  EXPECT_NE(p.left_sign, d.left_sign);
  EXPECT_NE(p.learner.alpha, d.learner.alpha);
  EXPECT_NE(p.learner.min_support, d.learner.min_support);
  EXPECT_NE(p.learner.d0, d.learner.d0);
  EXPECT_NE(p.learner.d_max, d.learner.d_max);
  EXPECT_NE(p.learner.test, d.learner.test);
  EXPECT_NE(p.learner.exploration, d.learner.exploration);
  EXPECT_NE(p.learner.min_decision_length, d.learner.min_decision_length);
  EXPECT_NE(p.learner.min_decision_inputs, d.learner.min_decision_inputs);
  EXPECT_NE(p.learner.decision, d.learner.decision);
  EXPECT_NE(p.learner.optimism, d.learner.optimism);
  EXPECT_NE(p.learner.slice_budget, d.learner.slice_budget);
  EXPECT_NE(p.learner.sample_work_in_budget, d.learner.sample_work_in_budget);
  EXPECT_NE(p.learner.window, d.learner.window);
  EXPECT_NE(p.learner.fixed_threshold, d.learner.fixed_threshold);
  EXPECT_NE(p.learner.threshold, d.learner.threshold);
  EXPECT_NE(p.learner.retrial_samples, d.learner.retrial_samples);
  EXPECT_NE(p.learner.first_root, d.learner.first_root);
  EXPECT_NE(p.cycle_timeout_us, d.cycle_timeout_us);
  EXPECT_NE(p.reward_horizon, d.reward_horizon);
  EXPECT_NE(p.error_page_every, d.error_page_every);
  EXPECT_NE(p.experience, d.experience);
  EXPECT_EQ(p.inputs[2].quantizer.kind(), core::QuantizerKind::kThresholds);

  const Provisioning back = expect_round_trip({7, 99, p});
  // The NaN's payload and the sign of the zero survive.
  EXPECT_EQ(std::bit_cast<std::uint32_t>(back.profile.alphabet[7].horizontal), 0x7FC01234u);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(back.profile.alphabet[7].vertical), 0x80000000u);
}

TEST(Provisioning, QuantizersWhereNothingReadsThemRoundTrip) {
  const RobotProfile p = unused_states_profile();
  ASSERT_EQ(p.validate(), ProfileError::kOk);
  ASSERT_EQ(p.inputs[3].quantizer.validate(), core::ConfigError::kTooManyLevels);  // the overflowed state
  const Provisioning back = expect_round_trip({1, 0, p});
  EXPECT_EQ(back.profile.inputs[3].quantizer.validate(), core::ConfigError::kTooManyLevels);
  EXPECT_EQ(back.profile.inputs[0].quantizer.levels(), 200);
}

// No byte of the record is left unread: changed (and the CRC made again), each either is refused or decodes to
// another provisioning.
TEST(Provisioning, EveryByteOfTheBodyReachesTheDecodedProvisioning) {
  for (const RobotProfile& profile : {every_feature_profile(), unused_states_profile()}) {
    const Provisioning p{2, 0x1122334455667788ull, profile};
    const Bytes b = encoded(p);
    for (std::size_t at = kProvisioningHeaderBytes; at < kCrcAt; ++at) {
      for (const std::uint8_t x : {std::uint8_t{0x01}, std::uint8_t{0x80}}) {
        Bytes changed = b;
        changed[at] = static_cast<std::uint8_t>(changed[at] ^ x);
        reseal(changed);
        Provisioning out{};
        if (decode_provisioning(changed.data(), changed.size(), out) != ProvisioningError::kOk) continue;
        EXPECT_FALSE(same_provisioning(out, p)) << "byte " << at << " ^ " << int{x} << " changed nothing";
      }
    }
  }
}

TEST(Provisioning, TruncatedAtEveryLengthIsTooShort) {
  const Bytes b = encoded({2, 5, snake_step_profile(6)});
  for (std::size_t n = 0; n < b.size(); ++n) {
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(b.data(), n, out), ProvisioningError::kTooShort) << n << " bytes";
    EXPECT_TRUE(same_provisioning(out, sentinel())) << n << " bytes";
  }
  Provisioning out = sentinel();
  EXPECT_EQ(decode_provisioning(nullptr, b.size(), out), ProvisioningError::kTooShort);
  EXPECT_TRUE(same_provisioning(out, sentinel()));
}

TEST(Provisioning, EverySingleBitFlipIsDetected) {
  const Bytes b = encoded({2, 5, snake_step_profile(6)});
  for (std::size_t at = 0; at < b.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes flipped = b;
      flipped[at] = static_cast<std::uint8_t>(flipped[at] ^ (1u << bit));
      Provisioning out = sentinel();
      const ProvisioningError e = decode_provisioning(flipped.data(), flipped.size(), out);
      const ProvisioningError expected = at < 4    ? ProvisioningError::kNoRecord
                                         : at == 4 ? ProvisioningError::kBadVersion
                                         : at < 8  ? ProvisioningError::kOtherCapacity
                                         : at < 10 ? ProvisioningError::kBadLength
                                                   : ProvisioningError::kBadCrc;
      EXPECT_EQ(e, expected) << "byte " << at << " bit " << bit;
      EXPECT_TRUE(same_provisioning(out, sentinel())) << "byte " << at << " bit " << bit;
    }
  }
}

TEST(Provisioning, AnErasedOrBlankPageHoldsNoRecord) {
  for (const std::uint8_t fill : {std::uint8_t{0xFF}, std::uint8_t{0x00}}) {
    const Bytes page(2048, fill);
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(page.data(), page.size(), out), ProvisioningError::kNoRecord);
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
  EXPECT_NE(std::string(to_string(ProvisioningError::kNoRecord)).find("no provisioning record"), std::string::npos);
}

TEST(Provisioning, ARecordAtTheStartOfAnErasedPageDecodes) {
  const Provisioning p{4, 77, multiped_step_profile(6)};
  Bytes page = encoded(p);
  page.resize(2048, 0xFF);
  Provisioning out = sentinel();
  ASSERT_EQ(decode_provisioning(page.data(), page.size(), out), ProvisioningError::kOk);
  EXPECT_TRUE(same_provisioning(out, p));
}

TEST(Provisioning, AnotherVersionIsRefusedWhateverItsCrc) {
  for (const std::uint8_t version : {std::uint8_t{0}, std::uint8_t{kProvisioningVersion + 1}, std::uint8_t{0xFF}}) {
    Bytes b = encoded({2, 5, snake_step_profile(6)});
    b[4] = version;
    reseal(b);
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out), ProvisioningError::kBadVersion) << int{version};
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
}

TEST(Provisioning, AnotherCapacityOrLengthIsRefused) {
  for (const std::size_t at : {std::size_t{5}, std::size_t{6}, std::size_t{7}}) {
    Bytes b = encoded({2, 5, snake_step_profile(6)});
    ++b[at];
    reseal(b);
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out), ProvisioningError::kOtherCapacity) << at;
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
  for (const int length : {0, 359, 362, 0xFFFF}) {
    Bytes b = encoded({2, 5, snake_step_profile(6)});
    b[8] = static_cast<std::uint8_t>(length & 0xFF);
    b[9] = static_cast<std::uint8_t>(length >> 8);
    b.resize(0x10000, 0xFF);  // enough bytes for any length: the length itself is wrong
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out), ProvisioningError::kBadLength) << length;
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
}

// An enum or flag byte out of range, with the CRC made again so that the range check, not the CRC, refuses it.
// The detail gives the field's offset (a quantizer's: its first byte, the kind).
TEST(Provisioning, AFieldOutOfRangeIsRefusedAndLocated) {
  struct Case {
    const char* field;
    std::size_t at;
    std::uint8_t value;
    std::size_t reported;
  };
  const std::size_t slot = kInputsAt + 2 * kProvisioningInputBytes;  // input 2, the head's bending angle
  const std::vector<Case> cases = {
      {"alphabet_kind", kProfileAt + 2, 3, kProfileAt + 2},
      {"inputs[0].source", kInputsAt, 8, kInputsAt},
      {"inputs[2].source", slot, 0xFF, slot},
      {"inputs[0].scope", kInputsAt + 1, 3, kInputsAt + 1},
      {"inputs[2].quantizer kind", slot + 2, 3, slot + 2},
      {"inputs[2].quantizer levels beyond the capacity", slot + 3, Cap::kLevels + 1, slot + 2},
      {"learner.test", kLearnerAt + 8, 2, kLearnerAt + 8},
      {"learner.decision", kLearnerAt + 15, 2, kLearnerAt + 15},
      {"learner.sample_work_in_budget", kLearnerAt + 24, 2, kLearnerAt + 24},
      {"learner.fixed_threshold", kLearnerAt + 29, 0xFF, kLearnerAt + 29},
      {"experience", kTimeoutAt + 6, 2, kTimeoutAt + 6},
  };
  const Provisioning p{2, 5, every_feature_profile()};
  ASSERT_EQ(p.profile.inputs[2].quantizer.kind(), core::QuantizerKind::kThresholds);
  for (const Case& c : cases) {
    Bytes b = encoded(p);
    b[c.at] = c.value;
    reseal(b);
    Provisioning out = sentinel();
    ProvisioningDetail detail;
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out, &detail), ProvisioningError::kBadField) << c.field;
    EXPECT_EQ(detail.offset, c.reported) << c.field;
    EXPECT_TRUE(same_provisioning(out, sentinel())) << c.field;
  }
}

// Bytes a quantizer's own factories cannot make are refused: the record then always encodes back to itself.
TEST(Provisioning, AQuantizerInAStateItsFactoriesCannotMakeIsRefused) {
  const std::size_t bearing = kInputsAt + 3 * kProvisioningInputBytes;  // uniform
  const std::size_t angle = kInputsAt + 2 * kProvisioningInputBytes;    // thresholds, 5 levels
  const std::size_t empty = kInputsAt + 3 * kProvisioningInputBytes;    // unused_states_profile: slot 3 overflowed
  struct Case {
    const char* what;
    RobotProfile profile;
    std::size_t at;
    std::uint8_t value;
  };
  RobotProfile absent_slot = snake_profile(5);  // slot 3 absent
  const std::vector<Case> cases = {
      {"uniform with a threshold", every_feature_profile(), bearing + 12, 0x3F},
      {"thresholds with a lo", every_feature_profile(), angle + 4, 0x01},
      {"thresholds with a threshold past its levels", every_feature_profile(), angle + 12 + 4 * 4 + 3, 0x3F},
      {"absent with levels", absent_slot, empty + 3, 1},
      {"absent with a hi", absent_slot, empty + 8, 1},
      {"overflowed with a threshold", unused_states_profile(), empty + 12, 1},
  };
  for (const Case& c : cases) {
    Bytes b = encoded({1, 5, c.profile});
    b[c.at] = c.value;
    reseal(b);
    Provisioning out = sentinel();
    ProvisioningDetail detail;
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out, &detail), ProvisioningError::kBadField) << c.what;
    EXPECT_EQ(detail.offset, (c.at - kInputsAt) / kProvisioningInputBytes * kProvisioningInputBytes + kInputsAt + 2)
        << c.what;
    EXPECT_TRUE(same_provisioning(out, sentinel())) << c.what;
  }
}

TEST(Provisioning, AModuleTheRobotDoesNotHaveIsRefused) {
  for (const std::uint8_t module : {std::uint8_t{0}, std::uint8_t{7}, std::uint8_t{0xFF}}) {
    const Bytes b = encoded({module, 5, snake_step_profile(6)});
    Provisioning out = sentinel();
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out), ProvisioningError::kBadModule) << int{module};
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
  // The same with the module byte changed in a valid record and the CRC made again.
  Bytes b = encoded({6, 5, snake_step_profile(6)});
  b[kModuleAt] = 0;
  reseal(b);
  Provisioning out = sentinel();
  EXPECT_EQ(decode_provisioning(b.data(), b.size(), out), ProvisioningError::kBadModule);
  EXPECT_TRUE(same_provisioning(out, sentinel()));
}

TEST(Provisioning, AProfileItsOwnValidationRefusesIsRefusedWithItsReason) {
  struct Case {
    ProfileError why;
    RobotProfile profile;
  };
  RobotProfile no_timeout = snake_step_profile(6);
  no_timeout.cycle_timeout_us = 0;
  RobotProfile no_horizon = snake_step_profile(6);
  no_horizon.reward_horizon = 0;
  RobotProfile no_modules = snake_step_profile(6);
  no_modules.modules = 0;
  RobotProfile too_many = snake_step_profile(6);
  too_many.modules = static_cast<std::uint8_t>(Cap::kNeurons + 1);
  RobotProfile bad_target = snake_step_profile(6);
  bad_target.alphabet[0].horizontal = 4.0f;
  RobotProfile bad_learner = snake_step_profile(6);
  bad_learner.learner.alpha = 0.0f;
  RobotProfile bad_first_root = snake_step_profile(6);
  bad_first_root.learner.first_root = bad_first_root.outputs;  // no root for it
  RobotProfile bad_wave = snake_step_profile(6);
  bad_wave.phase_advance = bad_wave.phases;  // a whole turn a period
  const std::vector<Case> cases = {
      {ProfileError::kBadTimeout, no_timeout}, {ProfileError::kBadRewardHorizon, no_horizon},
      {ProfileError::kNoModules, no_modules},  {ProfileError::kTooManyModules, too_many},
      {ProfileError::kBadTarget, bad_target},  {ProfileError::kBadLearnerParams, bad_learner},
      {ProfileError::kBadPhases, bad_wave},    {ProfileError::kBadLearnerParams, bad_first_root},
  };
  for (const Case& c : cases) {
    ASSERT_EQ(c.profile.validate(), c.why);
    const Bytes b = encoded({1, 5, c.profile});
    Provisioning out = sentinel();
    ProvisioningDetail detail;
    EXPECT_EQ(decode_provisioning(b.data(), b.size(), out, &detail), ProvisioningError::kBadProfile)
        << to_string(c.why);
    EXPECT_EQ(detail.profile, c.why);
    EXPECT_TRUE(same_provisioning(out, sentinel()));
  }
}

TEST(Provisioning, EncodeNeedsRoomForTheWholeRecord) {
  std::array<std::uint8_t, kMaxProvisioningBytes> buffer{};
  buffer.fill(0xA5);
  const Provisioning p{2, 5, snake_step_profile(6)};
  EXPECT_EQ(encode_provisioning(p, buffer.data(), kProvisioningBytes - 1), 0u);
  for (std::uint8_t byte : buffer) EXPECT_EQ(byte, 0xA5);
  EXPECT_EQ(encode_provisioning(p, nullptr, kMaxProvisioningBytes), 0u);
  EXPECT_EQ(encode_provisioning(p, buffer.data(), kProvisioningBytes), kProvisioningBytes);
  EXPECT_EQ(buffer[kProvisioningBytes], 0xA5);  // nothing past the record
}

TEST(Provisioning, EveryErrorHasItsOwnText) {
  std::set<std::string> texts;
  for (int e = 0; e <= static_cast<int>(ProvisioningError::kBadModule); ++e) {
    texts.insert(to_string(static_cast<ProvisioningError>(e)));
  }
  EXPECT_EQ(texts.size(), static_cast<std::size_t>(ProvisioningError::kBadModule) + 1);
  EXPECT_EQ(texts.count("invalid provisioning error"), 0u);
}

// The round trip is constexpr: it holds at compile time too (the header checks two profiles itself).
static_assert(provisioning_detail::round_trips({3, 11, snake_cycle_profile(5, 6, 1.0f, 3, 3)}));
static_assert(provisioning_detail::round_trips({2, 12, multiped_step_profile(6)}));

}  // namespace
}  // namespace vertebra::app::test
