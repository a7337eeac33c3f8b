// Neighbour liveness (firmware/app/neighbour_liveness.hpp) through frames: a node that stops hearing its feeder's
// SAMPLE and STATUS frames re-wires to the nearest live module before it; a node with no live module before it
// plays the head (steps its own phase, reads the goal bearing); a module heard again is taken back. Also the
// node's answers to lost frames: a lost SYNC (REWARD(k) opens cycle k+1) and a lost feeder SAMPLE (the phase the
// wave brings).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <random>

#include "firmware/app/neighbour_liveness.hpp"
#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

constexpr std::uint8_t kPhases = 6;

// The snake wiring with the step alphabet, 5 modules: x1 = the feeder's last phase (followers), x2 = the head's
// own, x4 = the goal bearing in 3 sectors, read by the head alone (bearing_scope "head"; no turn outputs), so that
// a stand-in head is seen to take the bearing with the head's role.
RobotProfile step_snake() {
  RobotProfile p = snake_step_profile(5, 6, 5, 1.0f, 0, 3, false);
  set_bearing_scope(p, InputScope::kHead);
  return p;
}

// step_snake() with a wave step of its own (RobotProfile::phase_advance, phase_lag): the head moves on two phases
// a period and a follower lags its feeder by two. Advance and lag are equal, so that a follower that continues
// still commands its input and the scripted peers below stay right.
RobotProfile lagging_snake() {
  RobotProfile p = step_snake();
  p.phase_advance = 2;
  p.phase_lag = 2;
  return p;
}

Levels follower_levels(std::uint8_t x1) { return {x1, kAbsent, kAbsent, kAbsent}; }
Levels head_levels(std::uint8_t x2, std::uint8_t x4) { return {kAbsent, x2, kAbsent, x4}; }

// The phase module m (1-based) commands in cycle k in the scripted wave: a head phase that is not the plain
// +1 oscillation (so that who the input came from shows), delayed by one cycle per module.
std::uint8_t scripted_phase(std::uint8_t m, std::uint32_t k) {
  const std::uint32_t t = k + 100 - (m - 1u);
  return static_cast<std::uint8_t>((t * t + t / 3) % kPhases);
}

// The frames peers send after the node acted in cycle k: a SAMPLE from every live one (output 0, "continue":
// its phase input is the phase it commanded) and, when `status`, a STATUS summary.
void peers_report(Harness& h, std::uint8_t node, std::uint32_t k, const std::array<bool, 5>& alive,
                  bool status = true) {
  for (std::uint8_t m = 1; m <= 5; ++m) {
    if (m == node || !alive[m - 1u]) continue;
    const std::uint8_t p = scripted_phase(m, k);
    // The head commands its input + 1; a follower its input.
    h.sample(m, k, 0, m == 1 ? head_levels(static_cast<std::uint8_t>((p + kPhases - 1) % kPhases), 1)
                             : follower_levels(p));
    if (status) {
      protocol::StatusSummary s;
      s.node = m;
      s.state = protocol::NodeState::kRunning;
      s.cycle = protocol::cycle_low(k);
      h.send(s);
    }
  }
}

struct Cycle {
  protocol::Sample sample;
  protocol::Motor motor;
};

// One cycle of the node (module `node`): SYNC, its SENSOR (with a bearing), REWARD; it acts; then the peers.
Cycle play(Harness& h, std::uint8_t node, std::uint32_t k, const std::array<bool, 5>& alive, float bearing = 0.0f,
           bool status = true) {
  h.sync(k, k == 0);
  protocol::Sensor s{node, protocol::cycle_low(k), 0, 0};
  s.bearing = protocol::angle_to_raw(bearing).raw;
  h.send(s);
  if (k > 0) h.reward(k - 1, 100);
  h.poll();
  const Sent sent = h.take();
  EXPECT_EQ(sent.samples.size(), 1u) << "cycle " << k;
  EXPECT_EQ(sent.motors.size(), 1u) << "cycle " << k;
  Cycle c{};
  if (!sent.samples.empty()) c.sample = sent.samples[0];
  if (!sent.motors.empty()) c.motor = sent.motors[0];
  peers_report(h, node, k, alive, status);
  return c;
}

std::uint8_t back(std::uint8_t phase, int steps) {
  return static_cast<std::uint8_t>(((phase - steps) % kPhases + kPhases) % kPhases);
}

// Module 4 loses module 3, re-wires to module 2 and reads its phase moved back by the wave's lag, then takes
// module 3 back.
void expect_a_dead_feeder_skipped(const RobotProfile& p) {
  ASSERT_EQ(p.validate(), ProfileError::kOk);
  Harness h(4);
  h.start(p, 4);
  std::array<bool, 5> alive{true, true, true, true, true};
  for (std::uint32_t k = 0; k < 10; ++k) {
    const Cycle c = play(h, 4, k, alive);
    if (k > 0) {
      EXPECT_EQ(c.sample.inputs[0], scripted_phase(3, k - 1)) << "module 3's phase, cycle " << k;
    }
  }
  EXPECT_EQ(h.node().feeder(), 2);  // neuron 2 = module 3
  alive[2] = false;                 // module 3 dies after cycle 9
  // Cycles 10 and 11 follow two silent cycles of module 3 at most: still wired to it.
  play(h, 4, 10, alive);
  play(h, 4, 11, alive);
  EXPECT_EQ(h.node().counters().rewirings, 0u);
  for (std::uint32_t k = 12; k < 20; ++k) {
    const Cycle c = play(h, 4, k, alive);
    EXPECT_EQ(h.node().feeder(), 1) << "module 2, cycle " << k;
    // Module 2's last phase, the wave's lag back for the module skipped: the wave's phase at module 3's place.
    EXPECT_EQ(c.sample.inputs[0], back(scripted_phase(2, k - 1), p.phase_lag)) << "cycle " << k;
    const std::uint8_t phase = p.target_index(3, c.sample.output, {c.sample.inputs[0], kAbsent, kAbsent, kAbsent});
    EXPECT_EQ(c.motor.horizontal, protocol::angle_to_raw(p.alphabet[phase].horizontal).raw) << "cycle " << k;
  }
  EXPECT_EQ(h.node().counters().rewirings, 1u);
  EXPECT_EQ(h.node().counters().peers_lost, 1u);
  EXPECT_EQ(h.node().counters().role_changes, 0u);
  EXPECT_EQ(h.node().role(), 3);
  alive[2] = true;  // module 3 is back from cycle 20 on
  play(h, 4, 20, alive);
  const Cycle c = play(h, 4, 21, alive);
  EXPECT_EQ(h.node().feeder(), 2);
  EXPECT_EQ(c.sample.inputs[0], scripted_phase(3, 20));
  EXPECT_EQ(h.node().counters().rewirings, 2u);
  EXPECT_EQ(h.node().counters().peers_back, 1u);
}

TEST(NodeLiveness, AFollowerOfADeadModuleTakesTheModuleBeforeItAndTakesItBackWhenItSpeaksAgain) {
  expect_a_dead_feeder_skipped(step_snake());
}

// With a wave step of its own the skipped module's phase is the lag back.
TEST(NodeLiveness, ADeadFeedersPhaseIsMovedBackByTheWavesLag) { expect_a_dead_feeder_skipped(lagging_snake()); }

TEST(NodeLiveness, HeartbeatsAloneKeepAPeerAlive) {
  Harness h(3);
  h.start(step_snake(), 3);
  std::array<bool, 5> alive{true, true, true, true, true};
  for (std::uint32_t k = 0; k < 5; ++k) play(h, 3, k, alive);
  // Module 2's SAMPLEs stop but its STATUS goes on: it is alive (its lost phase is estimated, not re-wired).
  for (std::uint32_t k = 5; k < 12; ++k) {
    play(h, 3, k, {true, false, true, true, true}, 0.0f, false);
    protocol::StatusSummary s;
    s.node = 2;
    s.cycle = protocol::cycle_low(k);
    h.send(s);
  }
  EXPECT_EQ(h.node().counters().rewirings, 0u);
  EXPECT_EQ(h.node().feeder(), 1);
  EXPECT_GE(h.node().counters().estimated_phases, 6u);
}

TEST(NodeLiveness, WithTheHeadDeadTheNextModulePlaysTheHeadAndGivesTheRoleBack) {
  Harness h(2);
  h.start(step_snake(), 2);
  std::array<bool, 5> alive{true, true, true, true, true};
  for (std::uint32_t k = 0; k < 8; ++k) play(h, 2, k, alive);
  EXPECT_EQ(h.node().role(), 1);
  alive[0] = false;
  play(h, 2, 8, alive);
  play(h, 2, 9, alive);
  std::uint8_t last_phase = 0xFF;
  for (std::uint32_t k = 10; k < 24; ++k) {
    // The goal to the left (+2.5 rad): the head's bearing input, 3 sectors, reads "left" (2).
    const Cycle c = play(h, 2, k, alive, 2.5f);
    EXPECT_EQ(h.node().role(), 0) << "cycle " << k;
    EXPECT_EQ(c.sample.inputs[0], kAbsent) << "no feeder input as the head";
    EXPECT_EQ(c.sample.inputs[3], 2) << "the bearing, read from its own SENSOR";
    const RobotProfile p = step_snake();
    const std::uint8_t own = c.sample.inputs[1];
    if (last_phase != 0xFF) {
      EXPECT_EQ(own, last_phase) << "its own last phase, cycle " << k;
    }
    const std::uint8_t phase = p.target_index(0, c.sample.output, {kAbsent, own, kAbsent, 2});
    EXPECT_EQ(phase, (own + 1 + step_deviation(c.sample.output) + kPhases) % kPhases) << "steps its own phase";
    EXPECT_EQ(c.motor.horizontal, protocol::angle_to_raw(p.alphabet[phase].horizontal).raw);
    last_phase = phase;
  }
  EXPECT_EQ(h.node().counters().role_changes, 1u);
  EXPECT_EQ(h.node().counters().role_refusals, 0u);
  EXPECT_EQ(h.node().learner().own_neuron(), 0) << "its learner keeps the head's rules";
  alive[0] = true;
  play(h, 2, 24, alive);
  const Cycle c = play(h, 2, 25, alive);
  EXPECT_EQ(h.node().role(), 1);
  EXPECT_EQ(c.sample.inputs[0], scripted_phase(1, 24));
  EXPECT_EQ(c.sample.inputs[1], kAbsent);
  EXPECT_EQ(h.node().counters().role_changes, 2u);
  EXPECT_EQ(h.node().learner().own_neuron(), 1);
}

// A module behind the stand-in head learns from its SAMPLEs as the head's (neuron 0) and follows its phase.
TEST(NodeLiveness, TheStandInHeadsSamplesAreLearnedAsTheHeads) {
  RobotProfile profile = step_snake();
  profile.reward_horizon = 1;
  Harness h(3);
  h.start(profile, 3);
  for (std::uint32_t k = 0; k < 6; ++k) play(h, 3, k, {true, true, true, true, true});
  // Module 1 is silent from cycle 6 on; from SYNC(8) on every node takes it for dead, module 2 plays the head and
  // sends head-shaped SAMPLEs (x2 its own last phase, x4 the bearing).
  for (std::uint32_t k = 6; k < 8; ++k) play(h, 3, k, {false, true, true, true, true});
  const std::size_t before = h.node().learner().window_size();
  for (std::uint32_t k = 8; k < 14; ++k) {
    const Cycle c = play(h, 3, k, {false, false, true, true, true});
    EXPECT_EQ(h.node().feeder(), 1);
    h.sample(2, k, 0, head_levels(static_cast<std::uint8_t>(k % kPhases), 1));
    if (k > 8) {
      EXPECT_EQ(c.sample.inputs[0], k % kPhases) << "the stand-in head's phase of k-1: its x2 + 1";
    }
  }
  EXPECT_EQ(h.node().counters().rejected_samples, 0u);
  bool head_sample = false;
  for (std::size_t i = before; i < h.node().learner().window_size(); ++i) {
    const core::Sample<Cap> s = h.node().learner().window_sample(i);
    if (s.neuron == 0 && s.levels[1] != core::kAbsent) head_sample = true;
  }
  EXPECT_TRUE(head_sample);
}

TEST(NodeLiveness, ALostSyncIsOpenedByTheRewardThatFollowsIt) {
  Harness h(3);
  h.start(step_snake(), 3);
  for (std::uint32_t k = 0; k < 4; ++k) play(h, 3, k, {true, true, true, true, true});
  // SYNC(4) lost: SENSOR(4) and REWARD(3) come.
  h.sensor(3, 4, 0.0f);
  h.reward(3, 100);
  h.poll();
  const Sent sent = h.take();
  ASSERT_EQ(sent.motors.size(), 1u);
  EXPECT_EQ(sent.motors[0].cycle, 4);
  EXPECT_EQ(h.node().counters().implied_syncs, 1u);
  EXPECT_EQ(h.node().counters().missing_rewards, 0u);
  EXPECT_EQ(h.node().cycle(), 4u);
}

// SYNC(4) and the REWARD(3) that would imply it are both lost: the joint's SENSOR(4), which the plant sends only
// after SYNC(4), opens cycle 4, and the node acts at its timeout; the late SYNC(4) is then a repeat.
TEST(NodeLiveness, ALostSyncIsOpenedByTheJointsNextMeasurement) {
  const RobotProfile p = step_snake();
  Harness h(3);
  h.start(p, 3);
  for (std::uint32_t k = 0; k < 4; ++k) play(h, 3, k, {true, true, true, true, true});
  h.sensor(3, 4, 0.0f);
  h.poll();
  EXPECT_EQ(h.node().cycle(), 4u);
  EXPECT_EQ(h.node().counters().implied_syncs, 1u);
  h.advance_us(p.cycle_timeout_us);
  h.poll();
  const Sent sent = h.take();
  ASSERT_EQ(sent.motors.size(), 1u);
  EXPECT_EQ(sent.motors[0].cycle, 4);
  h.sync(4);
  h.poll();
  EXPECT_EQ(h.node().cycle(), 4u);
  EXPECT_EQ(h.node().counters().implied_syncs, 1u);
  EXPECT_EQ(h.node().counters().cycle_jumps, 0u);
  EXPECT_TRUE(h.take().motors.empty()) << "one decision per cycle";
  // The next cycles run as usual.
  play(h, 3, 5, {true, true, true, true, true});
  EXPECT_EQ(h.node().cycle(), 5u);
  EXPECT_EQ(h.node().counters().implied_syncs, 1u);
}

// On a host the joint has a socket of its own: SYNC(4) and SENSOR(4) can both come in after the node drained its
// port and before it reads its joint. The SENSOR then says nothing was lost: SYNC(4) is queued on the port, and
// the node opens cycle 4 with it rather than implying it.
TEST(NodeLiveness, ASyncThatCameInWhileTheJointWasReadIsNotCalledLost) {
  Harness h(3);
  h.start(step_snake(), 3);
  for (std::uint32_t k = 0; k < 4; ++k) play(h, 3, k, {true, true, true, true, true});
  h.joint().before_next_read([&h] {
    h.sync(4);
    h.sensor(3, 4, 0.0f);
  });
  h.poll();
  EXPECT_EQ(h.node().cycle(), 4u);
  EXPECT_EQ(h.node().counters().implied_syncs, 0u);
  EXPECT_EQ(h.node().counters().cycle_jumps, 0u);
  h.reward(3, 100);
  h.poll();
  const Sent sent = h.take();
  ASSERT_EQ(sent.motors.size(), 1u);
  EXPECT_EQ(sent.motors[0].cycle, 4);
  EXPECT_EQ(h.node().counters().implied_syncs, 0u);
  EXPECT_EQ(h.node().counters().missing_sensors, 0u);
}

// Module 3 loses its feeder's SAMPLE of cycle 5 and estimates it as its own last phase + the wave's lag.
void expect_a_lost_sample_replaced(const RobotProfile& p) {
  ASSERT_EQ(p.validate(), ProfileError::kOk);
  Harness h(3);
  h.start(p, 3);
  for (std::uint32_t k = 0; k < 5; ++k) play(h, 3, k, {true, true, true, true, true});
  // Module 2's SAMPLE of cycle 5 is lost; its STATUS comes.
  const Cycle c5 = play(h, 3, 5, {true, false, true, true, true});
  protocol::StatusSummary s;
  s.node = 2;
  s.cycle = protocol::cycle_low(5);
  h.send(s);
  const Cycle c6 = play(h, 3, 6, {true, true, true, true, true});
  const std::uint8_t own5 = p.target_index(2, c5.sample.output, {c5.sample.inputs[0], kAbsent, kAbsent, kAbsent});
  EXPECT_EQ(c6.sample.inputs[0], (own5 + p.phase_lag) % kPhases) << "its own last phase + the lag";
  EXPECT_EQ(h.node().counters().estimated_phases, 1u);
  EXPECT_EQ(h.node().counters().rewirings, 0u);
  const Cycle c7 = play(h, 3, 7, {true, true, true, true, true});
  EXPECT_EQ(c7.sample.inputs[0], scripted_phase(2, 6)) << "heard again";
}

TEST(NodeLiveness, ALostFeederSampleIsReplacedByThePhaseTheWaveBrings) { expect_a_lost_sample_replaced(step_snake()); }

// With a wave step of its own the estimate follows the lag.
TEST(NodeLiveness, ALostFeederSampleIsEstimatedWithTheWavesLag) { expect_a_lost_sample_replaced(lagging_snake()); }

// A module's learner that takes the head's role keeps the head's rules: its window stays, rules on inputs the
// head lacks go, and the search finds rules on the head's own inputs; given back, the head's rules go.
TEST(LearnerRole, ALearnerMadeForAFollowerTakesTheHeadsRules) {
  const RobotProfile p = step_snake();
  auto learner = std::make_unique<core::Learner<Cap>>();
  ASSERT_TRUE(learner->configure(p.shape(), p.learner, 1).ok());
  std::mt19937 rng(7);
  auto fill = [&](int n) {
    for (int i = 0; i < n; ++i) {
      core::Sample<Cap> head;
      head.neuron = 0;
      head.levels = core::absent_levels<Cap>();
      head.levels[1] = static_cast<std::uint8_t>(rng() % kPhases);
      head.output = static_cast<std::uint8_t>(rng() % 5);
      // The head is paid for deviation 1 at phase 2 only: a rule on its own input x2.
      head.reward = static_cast<std::int16_t>((head.levels[1] == 2 && head.output == 1 ? 3000 : 0) +
                                              static_cast<int>(rng() % 200));
      ASSERT_EQ(learner->add_sample(head), core::SampleStatus::kOk);
      core::Sample<Cap> follower;
      follower.neuron = 1;
      follower.levels = core::absent_levels<Cap>();
      follower.levels[0] = static_cast<std::uint8_t>(rng() % kPhases);
      follower.output = static_cast<std::uint8_t>(rng() % 5);
      follower.reward = static_cast<std::int16_t>((follower.levels[0] == 4 && follower.output == 2 ? 3000 : 0) +
                                                  static_cast<int>(rng() % 200));
      ASSERT_EQ(learner->add_sample(follower), core::SampleStatus::kOk);
      learner->learn_slice();
    }
  };
  auto names = [&](std::size_t input) {
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      if (learner->rule(i).premise.levels[input] != core::kNone) return true;
    }
    return false;
  };
  fill(600);
  EXPECT_TRUE(names(0)) << "the follower's rules on x1";
  EXPECT_FALSE(names(1));
  const std::size_t window = learner->window_size();
  ASSERT_TRUE(learner->set_own_neuron(0));
  EXPECT_EQ(learner->own_neuron(), 0);
  EXPECT_EQ(learner->window_size(), window);
  EXPECT_FALSE(names(0)) << "no rule on an input the head lacks";
  for (int i = 0; i < 200; ++i) learner->learn_slice();
  EXPECT_TRUE(names(1)) << "the head's rules on x2, from the window";
  ASSERT_TRUE(learner->set_own_neuron(1));
  EXPECT_FALSE(names(1));
  EXPECT_FALSE(learner->set_own_neuron(5)) << "outside the network";
  EXPECT_EQ(learner->own_neuron(), 1);
}

// The liveness view alone: dead after two whole silent cycles, alive at the first frame, the wiring around it.
TEST(NeighbourLiveness, TheViewAndItsWiring) {
  NeighbourLiveness<8> v;
  v.reset(5, 3);
  for (int i = 0; i < 3; ++i) {
    for (std::uint8_t j = 0; j < 5; ++j) v.heard(j);
    EXPECT_EQ(v.on_cycle().lost, 0);
  }
  EXPECT_EQ(v.feeder(3), 2);
  // Neurons 0 and 2 go silent: the cycle just opened passes without them, and the view keeps them alive; it
  // drops them when the second whole cycle without them ends.
  for (const std::uint8_t j : std::array<std::uint8_t, 3>{1, 3, 4}) v.heard(j);
  EXPECT_EQ(v.on_cycle().lost, 0);
  EXPECT_TRUE(v.alive(0));
  for (const std::uint8_t j : std::array<std::uint8_t, 3>{1, 3, 4}) v.heard(j);
  EXPECT_EQ(v.on_cycle().lost, 2);
  EXPECT_FALSE(v.alive(0));
  EXPECT_FALSE(v.alive(2));
  EXPECT_EQ(v.feeder(3), 1);
  EXPECT_EQ(v.role(3), 3);
  EXPECT_EQ(v.feeder(1), 1);
  EXPECT_EQ(v.role(1), 0);  // no live module before neuron 1: it plays the head
  EXPECT_TRUE(v.alive(3));  // its own entry, always
  v.heard(0);
  EXPECT_EQ(v.on_cycle().back, 1);
  EXPECT_EQ(v.role(1), 1);
  // Indices outside the robot are refused, not read.
  v.heard(200);
  EXPECT_FALSE(v.alive(200));
  EXPECT_EQ(v.feeder(200), 200);
  NeighbourLiveness<4> small;
  small.reset(9, 0);
  EXPECT_EQ(small.modules(), 4);
}

}  // namespace
}  // namespace vertebra::app::test
