// The 16-bit cycle fields of SENSOR, MOTOR, SAMPLE and STATUS wrap every 65,536 cycles (6,553.6 s at a 0.1 s
// period) while SYNC and REWARD carry the whole 32-bit cycle. A node running across the wrap keeps pairing the
// frames with their cycle: one decision per cycle, every peer's SAMPLE and every REWARD used, nothing counted
// late, missing or as a jump, and the window growing by the robot's samples every cycle. A SAMPLE that is
// 65,536 cycles old carries the same low bits as the current cycle; the node cannot tell it from a current one
// (the bus delivers in order, so it never sees one), which the last part states.
#include <gtest/gtest.h>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

constexpr std::uint8_t kModule = 2;
constexpr std::uint8_t kJoints = 5;

// One cycle with every peer's SAMPLE: SYNC(k), SENSOR(k), REWARD(k-1), the node decides, then the others'
// SAMPLE(k). What the node sent, decoded.
Sent full_cycle(Harness& h, std::uint32_t k, bool first) {
  h.sync(k, first);
  h.sensor(kModule, k, 0.1f);
  if (!first) h.reward(k - 1, static_cast<std::int16_t>(100 + k % 50));
  h.poll();
  Sent sent = h.take();
  for (std::uint8_t j = 1; j <= kJoints; ++j) {
    if (j == kModule) continue;
    // The head's SAMPLE carries its own delayed output and its bending angle; a follower's, its feeder's output.
    h.sample(j, k, static_cast<std::uint8_t>((k + j) % 5), j == 1 ? snake_head_levels(0, 4) : snake_follower_levels(0));
  }
  h.poll();
  const Sent later = h.take();
  sent.summaries.insert(sent.summaries.end(), later.summaries.begin(), later.summaries.end());
  return sent;
}

TEST(NodeCycleWrap, ANodeRunsAcrossTheSixteenBitWrap) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  constexpr std::uint32_t kFirst = 65536u - 40u;
  constexpr std::uint32_t kLast = 65536u + 40u;
  std::size_t window = 0;
  for (std::uint32_t k = kFirst; k <= kLast; ++k) {
    const Sent s = full_cycle(h, k, k == kFirst);
    ASSERT_EQ(s.motors.size(), 1u) << "cycle " << k;
    ASSERT_EQ(s.samples.size(), 1u) << "cycle " << k;
    EXPECT_EQ(s.motors[0].cycle, protocol::cycle_low(k)) << k;
    EXPECT_EQ(s.samples[0].cycle, protocol::cycle_low(k)) << k;
    EXPECT_EQ(h.node().cycle(), k);
    if (k >= kFirst + 2) {
      // Cycle k-1 was rewarded in this cycle (horizon 1): its five samples entered the window.
      EXPECT_EQ(h.node().learner().window_size(), window + kJoints) << "cycle " << k;
    }
    window = h.node().learner().window_size();
  }
  const NodeCounters& c = h.node().counters();
  EXPECT_EQ(c.cycles, kLast - kFirst + 1);
  EXPECT_EQ(c.decisions, kLast - kFirst + 1);
  EXPECT_EQ(c.cycle_jumps, 0u);
  EXPECT_EQ(c.late_frames, 0u);
  EXPECT_EQ(c.missing_rewards, 0u);
  EXPECT_EQ(c.missing_samples, 0u);
  EXPECT_EQ(c.missing_sensors, 0u);
  EXPECT_EQ(c.missed_decisions, 0u);
  EXPECT_EQ(c.malformed_frames, 0u);
  EXPECT_EQ(c.rejected_samples, 0u);
}

// A SAMPLE of the cycle before, sent after the wrap, is late; so is one of cycle 65,535 sent in cycle 1 of the
// next lap (the low bits differ). The node pairs by the low 16 bits only.
TEST(NodeCycleWrap, StaleSamplesAcrossTheWrapAreLate) {
  Harness h(kModule);
  h.start(test_snake(), kModule);
  (void)full_cycle(h, 65534u, true);
  (void)full_cycle(h, 65535u, false);
  (void)full_cycle(h, 65536u, false);
  (void)full_cycle(h, 65537u, false);
  const std::uint32_t late = h.node().counters().late_frames;
  h.sample(3, 65535u, 1, snake_follower_levels(0));  // two cycles old: low bits 0xFFFF, current 0x0001
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, late + 1);
}

}  // namespace
}  // namespace vertebra::app::test
