// One control cycle as the node sees it: on SYNC(k) + SENSOR(k) (+ REWARD(k-1)) it sends exactly one MOTOR(k)
// with its output's joint targets, one SAMPLE(k) with that output and its quantized inputs, and a STATUS
// summary. The inputs follow the profile's wiring (the seed's Fig. 3 and Fig. 5):
//   snake follower x1 = the previous module's SAMPLE output of cycle k-1;
//   snake head x2 = its own output of k-1, x3 = its bending angle quantized on 9 bins over [-0.9, 0.9] rad;
//   multiped follower x1/x2 = the previous module's SENSOR(k) angles, swing on 3 bins over [-0.75, 0.75] rad,
//   lift on 2 bins over [-0.2, 0.6] rad; multiped head x3/x4 = its own angles on the same bins.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

constexpr std::uint32_t kTimeout = 20000;  // snake_profile's and multiped_profile's cycle_timeout_us

void expect_one_decision(const Sent& sent, const RobotProfile& profile, std::uint8_t module, std::uint32_t k) {
  ASSERT_EQ(sent.motors.size(), 1u) << "cycle " << k;
  ASSERT_EQ(sent.samples.size(), 1u) << "cycle " << k;
  ASSERT_EQ(sent.summaries.size(), 1u) << "cycle " << k;
  EXPECT_TRUE(sent.other.empty());
  const protocol::Motor& m = sent.motors[0];
  const protocol::Sample& s = sent.samples[0];
  EXPECT_EQ(m.node, module);
  EXPECT_EQ(m.cycle, protocol::cycle_low(k));
  EXPECT_FALSE(m.limp);
  EXPECT_EQ(s.node, module);
  EXPECT_EQ(s.cycle, protocol::cycle_low(k));
  ASSERT_LT(s.output, profile.outputs);
  EXPECT_EQ(m.horizontal, protocol::angle_to_raw(profile.alphabet[s.output].horizontal).raw);
  EXPECT_EQ(m.vertical, protocol::angle_to_raw(profile.alphabet[s.output].vertical).raw);
  const protocol::StatusSummary& st = sent.summaries[0];
  EXPECT_EQ(st.node, module);
  EXPECT_EQ(st.cycle, protocol::cycle_low(k));
  EXPECT_EQ(st.state, protocol::NodeState::kRunning);
}

TEST(NodeCycle, SnakeFollowerCopiesNothingButHearsItsPredecessor) {
  const RobotProfile profile = test_snake();
  Harness h(3);
  h.start(profile, 3);
  Sent s0 = h.cycle(3, 0, 0.1f, 0, true);
  expect_one_decision(s0, profile, 3, 0);
  // Cycle 0 opens the episode: there is no cycle -1 to take x1 from.
  EXPECT_EQ(s0.samples[0].inputs, kNoInputs);
  // Module 2's output of cycle k-1 becomes x1 in cycle k (module 2 follows with x1 = module 1's output).
  const std::uint8_t module2_outputs[] = {3, 0, 4, 1, 2};
  for (std::uint32_t k = 1; k <= 5; ++k) {
    h.sample(2, k - 1, module2_outputs[k - 1], snake_follower_levels(1));
    const Sent s = h.cycle(3, k, 0.0f, 100);
    expect_one_decision(s, profile, 3, k);
    EXPECT_EQ(s.samples[0].inputs, snake_follower_levels(module2_outputs[k - 1])) << "cycle " << k;
  }
  EXPECT_EQ(h.node().counters().decisions, 6u);
  EXPECT_EQ(h.node().counters().cycles, 6u);
  EXPECT_EQ(h.node().counters().cycle_jumps, 0u);
}

TEST(NodeCycle, SnakeFollowerWithoutItsPredecessorsSampleHasNoInput) {
  const RobotProfile profile = test_snake();
  Harness h(2);
  h.start(profile, 2);
  h.cycle(2, 0, 0.0f, 0, true);
  h.sample(3, 0, 4, snake_follower_levels(1));  // the successor's output is not this neuron's input
  const Sent s = h.cycle(2, 1, 0.0f, 0);
  expect_one_decision(s, profile, 2, 1);
  EXPECT_EQ(s.samples[0].inputs, kNoInputs);
}

TEST(NodeCycle, SnakeHeadFeedsBackItsOwnOutputAndItsBendingAngle) {
  const RobotProfile profile = test_snake();
  Harness h(1);
  h.start(profile, 1);
  // Bending angle -> level of 9 bins 0.2 rad wide from -0.9 rad (hand-computed, clear of the bin edges).
  const struct {
    float angle;
    std::uint8_t level;
  } angles[] = {{0.0f, 4}, {0.45f, 6}, {-0.25f, 3}, {-0.8f, 0}, {0.8f, 8}, {1.1f, 8}, {-1.15f, 0}, {0.55f, 7}};
  std::uint8_t previous = kAbsent;
  std::uint32_t k = 0;
  for (const auto& a : angles) {
    const Sent s = h.cycle(1, k, a.angle, 50, k == 0);
    expect_one_decision(s, profile, 1, k);
    EXPECT_EQ(s.samples[0].inputs, snake_head_levels(previous, a.level)) << "angle " << a.angle;
    EXPECT_EQ(h.node().last_output(), s.samples[0].output);
    previous = s.samples[0].output;
    ++k;
  }
}

TEST(NodeCycle, WaitsForTheRewardOfThePreviousCycle) {
  const RobotProfile profile = test_snake();
  Harness h(3);
  h.start(profile, 3);
  h.cycle(3, 0, 0.0f, 0, true);
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty()) << "acted before REWARD(0)";
  EXPECT_FALSE(h.node().decided());
  h.reward(0, 10);
  h.poll();
  expect_one_decision(h.take(), profile, 3, 1);
  EXPECT_EQ(h.node().counters().missing_rewards, 0u);
}

TEST(NodeCycle, WaitsForItsOwnSensor) {
  const RobotProfile profile = test_snake();
  Harness h(4);
  h.start(profile, 4);
  h.sync(0, true);
  h.sensor(3, 0, 0.2f);  // another module's angles are not this one's
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  h.sensor(4, 0, 0.2f);
  h.poll();
  expect_one_decision(h.take(), profile, 4, 0);
  EXPECT_EQ(h.node().counters().missing_sensors, 0u);
}

TEST(NodeCycle, ASensorOfAnotherCycleDoesNotCount) {
  const RobotProfile profile = test_snake();
  Harness h(1);
  h.start(profile, 1);
  h.cycle(1, 0, 0.0f, 0, true);
  h.sync(1);
  h.sensor(1, 0, 0.45f);  // stale: cycle 0's angles
  h.reward(0, 0);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  // At the timeout the node acts without the angle: x3 absent, the missing SENSOR counted.
  h.advance_us(kTimeout);
  h.poll();
  const Sent s = h.take();
  expect_one_decision(s, profile, 1, 1);
  EXPECT_EQ(s.samples[0].inputs[2], kAbsent);
  EXPECT_EQ(h.node().counters().missing_sensors, 1u);
}

TEST(NodeCycle, ExactlyOneDecisionPerCycleWhateverIsPolled) {
  const RobotProfile profile = test_snake();
  Harness h(2);
  h.start(profile, 2);
  const Sent s = h.cycle(2, 0, 0.0f, 0, true);
  expect_one_decision(s, profile, 2, 0);
  for (int i = 0; i < 5; ++i) {
    h.advance_us(kTimeout);
    h.sensor(2, 0, 0.1f);
    h.poll();
  }
  const Sent again = h.take();
  EXPECT_TRUE(again.motors.empty());
  EXPECT_TRUE(again.samples.empty());
  EXPECT_EQ(h.node().counters().decisions, 1u);
}

TEST(NodeCycle, MultipedFollowerReadsItsPredecessorsLeg) {
  const RobotProfile profile = test_multiped();
  Harness h(2);
  h.start(profile, 2);
  const struct {
    float h, v;
    std::uint8_t swing, lift;
  } legs[] = {{0.3f, 0.35f, 2, 1}, {-0.4f, 0.05f, 0, 0}, {0.0f, 0.4f, 1, 1}, {0.6f, -0.1f, 2, 0}, {-0.9f, 0.9f, 0, 1}};
  std::uint32_t k = 0;
  for (const auto& leg : legs) {
    h.sync(k, k == 0);
    h.sensor(1, k, leg.h, leg.v);
    h.sensor(2, k, -leg.h, 0.0f);  // its own leg is not its input
    if (k > 0) h.reward(k - 1, 0);
    h.poll();
    const Sent s = h.take();
    expect_one_decision(s, profile, 2, k);
    const Levels expected = {leg.swing, leg.lift, kAbsent, kAbsent};
    EXPECT_EQ(s.samples[0].inputs, expected) << "leg " << leg.h << ", " << leg.v;
    // The same levels as the profile's own quantizers give.
    EXPECT_EQ(profile.inputs[0].quantizer.quantize(leg.h), leg.swing);
    EXPECT_EQ(profile.inputs[1].quantizer.quantize(leg.v), leg.lift);
    ++k;
  }
  EXPECT_EQ(h.node().counters().missing_sensors, 0u);
}

TEST(NodeCycle, MultipedFollowerWaitsForItsPredecessorsSensor) {
  const RobotProfile profile = test_multiped();
  Harness h(3);
  h.start(profile, 3);
  h.sync(0, true);
  h.sensor(3, 0, 0.0f);
  h.sensor(1, 0, 0.3f, 0.3f);  // not its predecessor
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  h.advance_us(kTimeout - 1);
  h.poll();
  EXPECT_TRUE(h.take().motors.empty());
  h.advance_us(1);
  h.poll();
  const Sent s = h.take();
  expect_one_decision(s, profile, 3, 0);
  EXPECT_EQ(s.samples[0].inputs, kNoInputs);
  EXPECT_EQ(h.node().counters().missing_sensors, 1u);
}

TEST(NodeCycle, MultipedHeadReadsItsOwnLeg) {
  const RobotProfile profile = test_multiped();
  Harness h(1);
  h.start(profile, 1);
  h.sync(0, true);
  h.sensor(1, 0, 0.3f, 0.35f);
  h.poll();
  Sent s = h.take();
  expect_one_decision(s, profile, 1, 0);
  EXPECT_EQ(s.samples[0].inputs, (Levels{kAbsent, kAbsent, 2, 1}));
  h.sync(1);
  h.sensor(1, 1, -0.4f, 0.05f);
  h.reward(0, 0);
  h.poll();
  s = h.take();
  expect_one_decision(s, profile, 1, 1);
  EXPECT_EQ(s.samples[0].inputs, (Levels{kAbsent, kAbsent, 0, 0}));
}

TEST(NodeCycle, TargetsComeFromTheAlphabet) {
  // Over many cycles every output the node chooses is sent as that output's targets (checked in
  // expect_one_decision) and, with no laws yet, the outputs cover the alphabet.
  const RobotProfile profile = test_multiped();
  Harness h(1);
  h.start(profile, 1, 99);
  std::set<std::uint8_t> outputs;
  for (std::uint32_t k = 0; k < 60; ++k) {
    h.sync(k, k == 0, false);
    h.sensor(1, k, 0.0f, 0.0f);
    if (k > 0) h.reward(k - 1, 0);
    h.poll();
    const Sent s = h.take();
    ASSERT_EQ(s.samples.size(), 1u);
    ASSERT_EQ(s.motors.size(), 1u);
    EXPECT_EQ(s.motors[0].horizontal, protocol::angle_to_raw(profile.alphabet[s.samples[0].output].horizontal).raw);
    EXPECT_EQ(s.motors[0].vertical, protocol::angle_to_raw(profile.alphabet[s.samples[0].output].vertical).raw);
    EXPECT_TRUE(s.samples[0].no_rule || s.samples[0].exploration);
    outputs.insert(s.samples[0].output);
  }
  EXPECT_EQ(outputs.size(), profile.outputs);
}

TEST(NodeCycle, SameSeedSameOutputs) {
  auto run = [](std::uint64_t seed) {
    Harness h(2);
    h.start(test_snake(), 2, seed);
    std::vector<std::uint8_t> outputs;
    for (std::uint32_t k = 0; k < 40; ++k) {
      const Sent s = h.cycle(2, k, 0.0f, static_cast<std::int16_t>(k * 10), k == 0);
      outputs.push_back(s.samples.empty() ? 0xEE : s.samples[0].output);
      h.sample(1, k, static_cast<std::uint8_t>(k % 5), snake_head_levels(kAbsent, 4));
    }
    return outputs;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

}  // namespace
}  // namespace vertebra::app::test
