// Cycles that do not close properly: a REWARD that never comes (the node acts at cycle_timeout_us after SYNC on
// the ManualClock, counts the missing reward and drops that cycle's samples), a repeated SYNC (ignored), a jump
// in the cycle count and an episode start (both reset what was staged), and a SYNC that arrives before the node
// could act.
#include <gtest/gtest.h>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

constexpr std::uint32_t kTimeout = 20000;

void all_peers_sample(Harness& h, std::uint32_t k, std::uint8_t own, std::uint8_t output = 1) {
  for (std::uint8_t m = 1; m <= 5; ++m) {
    if (m == own) continue;
    h.sample(m, k, output, m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent));
  }
}

TEST(NodeTimeout, AMissingRewardIsWaitedForThenCounted) {
  Harness h(3);
  h.start(test_snake(), 3);
  ASSERT_EQ(h.node().profile().cycle_timeout_us, kTimeout);
  h.clock().set_us(1000000);
  h.cycle(3, 0, 0.0f, 0, true);
  all_peers_sample(h, 0, 3);
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  h.advance_us(kTimeout - 1);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty()) << "acted before the timeout";
  h.advance_us(1);
  h.poll();
  const Sent s = h.take();
  ASSERT_EQ(s.motors.size(), 1u);
  EXPECT_EQ(s.motors[0].cycle, 1);
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
  EXPECT_EQ(h.node().counters().missing_sensors, 0u);
  EXPECT_EQ(h.node().learner().window_size(), 0u) << "cycle 0's samples were kept without their reward";
  // Even so, cycle 0's outputs were heard: module 2's is x1.
  EXPECT_EQ(s.samples[0].inputs[0], 1);
  // The reward arriving after the node gave up on it is late and changes nothing.
  h.reward(0, 100);
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, 1u);
  EXPECT_EQ(h.node().learner().window_size(), 0u);
  // The next cycle is normal again: REWARD(1) pools cycle 1.
  all_peers_sample(h, 1, 3);
  const Sent next = h.cycle(3, 2, 0.0f, 200);
  EXPECT_EQ(next.motors.size(), 1u);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
}

TEST(NodeTimeout, TheTimeoutCountsFromSync) {
  Harness h(2);
  h.start(test_snake(), 2);
  h.cycle(2, 0, 0.0f, 0, true);
  h.advance_us(5 * kTimeout);  // time passing between cycles does not count
  h.sync(1);
  h.poll();
  h.advance_us(kTimeout / 2);
  h.sensor(2, 1, 0.0f);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  h.advance_us(kTimeout / 2);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
}

TEST(NodeTimeout, NoSensorAndNoRewardStillActsAtTheTimeout) {
  Harness h(4);
  h.start(test_snake(), 4);
  h.cycle(4, 0, 0.0f, 0, true);
  h.sync(1);
  h.poll();
  h.advance_us(kTimeout);
  h.poll();
  const Sent s = h.take();
  ASSERT_EQ(s.motors.size(), 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
  EXPECT_EQ(h.node().counters().missing_sensors, 1u);
}

TEST(NodeTimeout, ARepeatedSyncIsIgnored) {
  Harness h(3);
  h.start(test_snake(), 3);
  h.cycle(3, 0, 0.0f, 0, true);
  all_peers_sample(h, 0, 3);
  const Sent first = h.cycle(3, 1, 0.0f, 40);
  ASSERT_EQ(first.motors.size(), 1u);
  ASSERT_EQ(h.node().learner().window_size(), 5u);
  const NodeCounters before = h.node().counters();
  for (int i = 0; i < 3; ++i) {
    h.sync(1);
    h.sensor(3, 1, 0.0f);
    h.poll();
  }
  const Sent repeated = h.take();
  EXPECT_TRUE(repeated.motors.empty());
  EXPECT_TRUE(repeated.samples.empty());
  EXPECT_EQ(h.node().counters().cycles, before.cycles);
  EXPECT_EQ(h.node().counters().cycle_jumps, 0u);
  EXPECT_EQ(h.node().counters().missing_rewards, 0u);
  EXPECT_TRUE(h.node().decided());
  // Cycle 1 is still the open one: its samples are rewarded by REWARD(1) after SYNC(2).
  all_peers_sample(h, 1, 3);
  h.cycle(3, 2, 0.0f, 40);
  EXPECT_EQ(h.node().learner().window_size(), 10u);
}

TEST(NodeTimeout, ACycleJumpDropsWhatWasStaged) {
  Harness h(3);
  h.start(test_snake(), 3);
  h.cycle(3, 0, 0.0f, 0, true);
  all_peers_sample(h, 0, 3);
  h.cycle(3, 1, 0.0f, 10);
  all_peers_sample(h, 1, 3, 4);
  ASSERT_EQ(h.node().learner().window_size(), 5u);
  // SYNC(7) after SYNC(1): cycles were lost (or the plant restarted). Cycle 1 can never be rewarded.
  h.sync(7);
  h.sensor(3, 7, 0.0f);
  h.poll();
  const Sent s = h.take();
  ASSERT_EQ(s.motors.size(), 1u) << "the node must not wait for a reward nobody will send";
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_EQ(s.samples[0].cycle, 7);
  EXPECT_EQ(s.samples[0].inputs[0], kAbsent) << "module 2's output of cycle 1 is not cycle 6's";
  EXPECT_EQ(h.node().counters().cycle_jumps, 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
  h.reward(1, 10);
  h.reward(6, 10);
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, 2u);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
  // And it carries on from 7.
  all_peers_sample(h, 7, 3, 2);
  const Sent next = h.cycle(3, 8, 0.0f, 10);
  ASSERT_EQ(next.samples.size(), 1u);
  EXPECT_EQ(next.samples[0].inputs[0], 2);
  EXPECT_EQ(h.node().learner().window_size(), 10u);
}

TEST(NodeTimeout, ACycleCountGoingBackIsAJumpToo) {
  Harness h(2);
  h.start(test_snake(), 2);
  h.cycle(2, 100, 0.0f, 0, true);
  h.cycle(2, 101, 0.0f, 0);
  h.sync(50);
  h.sensor(2, 50, 0.0f);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
  EXPECT_EQ(h.node().counters().cycle_jumps, 1u);
  EXPECT_EQ(h.node().cycle(), 50u);
}

TEST(NodeTimeout, AnEpisodeStartResetsStagingWithoutCountingAnError) {
  Harness h(3);
  h.start(test_snake(), 3);
  h.cycle(3, 0, 0.0f, 0, true);
  all_peers_sample(h, 0, 3);
  h.cycle(3, 1, 0.0f, 10);
  all_peers_sample(h, 1, 3, 4);
  h.sync(2, true);
  h.sensor(3, 2, 0.0f);
  h.poll();
  const Sent s = h.take();
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_EQ(s.samples[0].inputs[0], kAbsent);
  EXPECT_EQ(h.node().counters().cycle_jumps, 0u);
  EXPECT_EQ(h.node().counters().missing_rewards, 0u);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
  h.reward(1, 10);  // the previous episode's last cycle: nothing to pair it with
  h.poll();
  EXPECT_EQ(h.node().counters().late_frames, 1u);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
}

TEST(NodeTimeout, TheFirstSyncHeardMidRunStartsCleanly) {
  // A node that boots while the robot runs hears SYNC(k) with no episode start: counted as a jump, acts at once.
  Harness h(2);
  h.start(test_snake(), 2);
  h.sync(500);
  h.sensor(2, 500, 0.0f);
  h.reward(499, 30);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
  EXPECT_EQ(h.node().counters().cycle_jumps, 1u);
  EXPECT_EQ(h.node().counters().late_frames, 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 0u);
}

TEST(NodeTimeout, TheNextSyncBeforeTheNodeActedIsAMissedDecision) {
  Harness h(2);
  h.start(test_snake(), 2);
  h.cycle(2, 0, 0.0f, 0, true);
  h.sync(1);
  h.poll();  // no SENSOR, no REWARD, and the clock does not move
  h.sync(2);
  h.sensor(2, 2, 0.0f);
  h.poll();
  EXPECT_EQ(h.node().counters().missed_decisions, 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);  // REWARD(0) never came
  // Cycle 2 waits for REWARD(1), which closes cycle 1 (in which this node did not act).
  EXPECT_TRUE(h.take().motors.empty());
  h.reward(1, 0);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
  EXPECT_EQ(h.node().counters().missing_samples, 5u);
}

}  // namespace
}  // namespace vertebra::app::test
