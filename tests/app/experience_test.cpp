// Pooled experience: REWARD(k-1) puts every module's SAMPLE(k-1) (this module's own included) into the learner's
// window with that reward, in neuron order, whatever order the SAMPLEs came in; a peer's missing SAMPLE is
// counted; with learning off (SYNC flag or service) nothing enters the window; with Experience::kOwn only the
// module's own sample does.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

struct PeerSample {
  std::uint8_t module;
  std::uint8_t output;
  Levels inputs;
};

// Cycle 0 (episode start) for module `own` of a 5-joint snake, then the peers' SAMPLE(0) in the given order.
Sent play_cycle0(Harness& h, std::uint8_t own, const std::vector<PeerSample>& peers) {
  const Sent s = h.cycle(own, 0, 0.0f, 0, true);
  for (const PeerSample& p : peers) h.sample(p.module, 0, p.output, p.inputs);
  h.poll();
  return s;
}

core::Levels<Cap> core_levels(const Levels& l) {
  core::Levels<Cap> out = core::absent_levels<Cap>();
  for (std::size_t k = 0; k < Cap::kInputs && k < l.size(); ++k) out[k] = l[k] == kAbsent ? core::kAbsent : l[k];
  return out;
}

TEST(NodeExperience, RewardPoolsEverySampleInNeuronOrder) {
  Harness h(3);
  h.start(test_snake(), 3);
  // Out of order, as a bus with other priorities might deliver them.
  const std::vector<PeerSample> peers = {{5, 1, snake_follower_levels(2)},
                                         {1, 4, snake_head_levels(kAbsent, 7)},
                                         {4, 0, snake_follower_levels(3)},
                                         {2, 2, snake_follower_levels(kAbsent)}};
  const Sent s0 = play_cycle0(h, 3, peers);
  ASSERT_EQ(s0.samples.size(), 1u);
  const protocol::Sample own = s0.samples[0];
  EXPECT_EQ(h.node().learner().window_size(), 0u) << "samples entered before their reward";

  const std::int16_t reward = -1234;
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.reward(0, reward);
  h.poll();
  ASSERT_EQ(h.node().learner().window_size(), 5u);
  for (std::uint8_t j = 0; j < 5; ++j) {
    const core::Sample<Cap> w = h.node().learner().window_sample(j);
    EXPECT_EQ(w.neuron, j);
    EXPECT_EQ(w.reward, reward) << "neuron " << int{j};
    if (j == 2) {
      EXPECT_EQ(w.output, own.output);
      EXPECT_EQ(w.levels, core_levels(own.inputs));
      continue;
    }
    const auto it = std::find_if(peers.begin(), peers.end(), [j](const PeerSample& p) { return p.module == j + 1; });
    ASSERT_NE(it, peers.end());
    EXPECT_EQ(w.output, it->output) << "neuron " << int{j};
    EXPECT_EQ(w.levels, core_levels(it->inputs)) << "neuron " << int{j};
  }
  EXPECT_EQ(h.node().counters().missing_samples, 0u);
  EXPECT_EQ(h.node().counters().rejected_samples, 0u);
  // The same reward again is late: cycle 0 is closed.
  h.reward(0, reward);
  h.poll();
  EXPECT_EQ(h.node().learner().window_size(), 5u);
  EXPECT_EQ(h.node().counters().late_frames, 1u);
}

TEST(NodeExperience, EveryModulesWindowIsTheSame) {
  // Two nodes of the same robot hearing the same cycle hold the same window (the peers' experience plus each
  // other's).
  Harness a(1);
  Harness b(4);
  a.start(test_snake(), 1, 11);
  b.start(test_snake(), 4, 22);
  const Sent sa = a.cycle(1, 0, 0.45f, 0, true);
  const Sent sb = b.cycle(4, 0, 0.0f, 0, true);
  ASSERT_EQ(sa.samples.size(), 1u);
  ASSERT_EQ(sb.samples.size(), 1u);
  const std::vector<PeerSample> others = {
      {2, 3, snake_follower_levels(kAbsent)}, {3, 1, snake_follower_levels(kAbsent)}, {5, 0, snake_follower_levels(kAbsent)}};
  for (const PeerSample& p : others) {
    a.sample(p.module, 0, p.output, p.inputs);
    b.sample(p.module, 0, p.output, p.inputs);
  }
  a.send(sb.samples[0]);
  b.send(sa.samples[0]);
  a.cycle(1, 1, 0.0f, 300);
  b.cycle(4, 1, 0.0f, 300);
  ASSERT_EQ(a.node().learner().window_size(), 5u);
  ASSERT_EQ(b.node().learner().window_size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(a.node().learner().window_sample(i), b.node().learner().window_sample(i)) << i;
  }
}

TEST(NodeExperience, OwnExperienceKeepsOnlyItsSamplesButPeersStillFeedItsInputs) {
  // The pooling's ablation (Experience::kOwn): the window takes the module's own samples alone; its feeder's
  // SAMPLE is still its delayed input x1, and the peers' samples it does not take are not counted missing.
  Harness h(3);
  RobotProfile profile = test_snake();
  profile.experience = Experience::kOwn;
  h.start(profile, 3);
  const Sent s0 = play_cycle0(h, 3, {{2, 2, snake_follower_levels(kAbsent)}, {1, 4, snake_head_levels(kAbsent, 7)}});
  ASSERT_EQ(s0.samples.size(), 1u);
  const Sent s1 = h.cycle(3, 1, 0.0f, 55);
  ASSERT_EQ(h.node().learner().window_size(), 1u);
  EXPECT_EQ(h.node().learner().window_sample(0).neuron, 2);
  EXPECT_EQ(h.node().learner().window_sample(0).output, s0.samples[0].output);
  EXPECT_EQ(h.node().learner().window_sample(0).reward, 55);
  EXPECT_EQ(h.node().counters().missing_samples, 0u);
  ASSERT_EQ(s1.samples.size(), 1u);
  EXPECT_EQ(s1.samples[0].inputs[0], 2) << "x1 is module 2's output of cycle 0, from its SAMPLE";
}

TEST(NodeExperience, AMissingPeerSampleIsCounted) {
  Harness h(2);
  h.start(test_snake(), 2);
  play_cycle0(h, 2, {{1, 4, snake_head_levels(kAbsent, 4)}, {3, 1, snake_follower_levels(kAbsent)}});
  h.cycle(2, 1, 0.0f, 77);
  EXPECT_EQ(h.node().counters().missing_samples, 2u);  // modules 4 and 5
  ASSERT_EQ(h.node().learner().window_size(), 3u);
  EXPECT_EQ(h.node().learner().window_sample(0).neuron, 0);
  EXPECT_EQ(h.node().learner().window_sample(1).neuron, 1);
  EXPECT_EQ(h.node().learner().window_sample(2).neuron, 2);
}

TEST(NodeExperience, ASampleTheLearnerCannotUseIsCountedNotStored) {
  Harness h(2);
  h.start(test_snake(), 2);
  // Module 3 claims x1 = 7 (the alphabet has 5 outputs) and module 4 an x3, which followers do not have: both
  // decode (the wire allows levels up to 63) but are not samples of this robot.
  play_cycle0(h, 2,
              {{1, 0, snake_head_levels(kAbsent, 4)},
               {3, 1, snake_follower_levels(7)},
               {4, 1, Levels{2, kAbsent, 3, kAbsent}},
               {5, 6, snake_follower_levels(1)}});
  h.cycle(2, 1, 0.0f, 5);
  EXPECT_EQ(h.node().counters().rejected_samples, 3u);
  EXPECT_EQ(h.node().counters().malformed_frames, 0u);
  EXPECT_EQ(h.node().learner().window_size(), 2u);
}

TEST(NodeExperience, SamplesOfAForeignModuleAreCounted) {
  Harness h(2);
  h.start(test_snake(), 2);
  h.cycle(2, 0, 0.0f, 0, true);
  h.sample(6, 0, 1, snake_follower_levels(1));  // a sixth joint this robot does not have
  h.sample(40, 0, 1, snake_follower_levels(1));
  h.poll();
  h.cycle(2, 1, 0.0f, 5);
  EXPECT_EQ(h.node().counters().foreign_samples, 2u);
  EXPECT_EQ(h.node().learner().window_size(), 1u);
}

TEST(NodeExperience, ASampleWithThisModulesIdIsNotTakenForItsOwn) {
  // Something else on the bus claiming to be this module does not overwrite what it decided.
  Harness h(2);
  h.start(test_snake(), 2);
  const Sent s = h.cycle(2, 0, 0.0f, 0, true);
  ASSERT_EQ(s.samples.size(), 1u);
  const std::uint8_t other = static_cast<std::uint8_t>((s.samples[0].output + 1) % 5);
  h.sample(2, 0, other, snake_follower_levels(kAbsent));
  h.poll();
  h.cycle(2, 1, 0.0f, 5);
  ASSERT_EQ(h.node().learner().window_size(), 1u);
  EXPECT_EQ(h.node().learner().window_sample(0).output, s.samples[0].output);
}

// Learning switched off by the plant: cycles still run (decisions, MOTOR), the window stays empty, no learning
// slice runs and STATUS says kLearningOff.
TEST(NodeExperience, LearningOffBySyncFlagStoresNothing) {
  Harness h(3);
  h.start(test_snake(), 3);
  for (std::uint32_t k = 0; k < 20; ++k) {
    const Sent s = h.cycle(3, k, 0.0f, 500, k == 0, false);
    ASSERT_EQ(s.motors.size(), 1u);
    ASSERT_EQ(s.summaries.size(), 1u);
    EXPECT_EQ(s.summaries[0].state, protocol::NodeState::kLearningOff);
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) h.sample(m, k, 1, m == 1 ? snake_head_levels(1, 4) : snake_follower_levels(1));
  }
  EXPECT_FALSE(h.node().learning());
  EXPECT_EQ(h.node().learner().window_size(), 0u);
  EXPECT_EQ(h.node().counters().learn_units, 0u);
  EXPECT_EQ(h.node().counters().decisions, 20u);
  // Switched back on, the next reward's samples enter.
  const Sent on = h.cycle(3, 20, 0.0f, 500, false, true);
  ASSERT_EQ(on.summaries.size(), 1u);
  EXPECT_EQ(on.summaries[0].state, protocol::NodeState::kRunning);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
  EXPECT_GT(h.node().counters().learn_units, 0u);
}

TEST(NodeExperience, LearningOffByServiceStoresNothing) {
  Harness h(3);
  h.start(test_snake(), 3);
  h.request(protocol::ServiceRequest::write_param(3, protocol::ParamId::kLearningEnabled, 0));
  h.poll();
  const Sent r = h.take();
  ASSERT_EQ(r.responses.size(), 1u);
  EXPECT_EQ(r.responses[0].status, protocol::ServiceError::kOk);
  for (std::uint32_t k = 0; k < 10; ++k) {
    const Sent s = h.cycle(3, k, 0.0f, 500, k == 0, true);
    ASSERT_EQ(s.summaries.size(), 1u);
    EXPECT_EQ(s.summaries[0].state, protocol::NodeState::kLearningOff);
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) h.sample(m, k, 1, m == 1 ? snake_head_levels(1, 4) : snake_follower_levels(1));
  }
  EXPECT_EQ(h.node().learner().window_size(), 0u);
  EXPECT_EQ(h.node().counters().learn_units, 0u);
  h.request(protocol::ServiceRequest::write_param(3, protocol::ParamId::kLearningEnabled, 1));
  h.poll();
  h.cycle(3, 10, 0.0f, 500);
  EXPECT_EQ(h.node().learner().window_size(), 5u);
}

// The body's start-up (RobotProfile::warmup_cycles): the samples of an episode's first W cycles never enter the
// window, and their rewards credit no later cycle; the node decides and sends as usual meanwhile, and its STATUS
// summary says kStartingUp. An episode start begins the start-up again; a jump in the cycle count (lost frames)
// does not.
TEST(NodeExperience, TheStartUpsCyclesAreNotLearnedFrom) {
  RobotProfile profile = test_snake();
  profile.reward_horizon = 3;
  profile.warmup_cycles = 4;
  Harness h(3);
  h.start(profile, 3);
  // REWARD(k - 1) arrives in cycle k with the raw reward 100 k: cycle k's reward is 100 (k + 1).
  auto play = [&](std::uint32_t k, bool episode_start = false) {
    const Sent s = h.cycle(3, k, 0.0f, static_cast<std::int16_t>(100 * k), episode_start);
    EXPECT_EQ(s.motors.size(), 1u) << "cycle " << k;
    ASSERT_EQ(s.summaries.size(), 1u);
    const bool start_up = k <= 3 || (k >= 20 && k <= 23);
    EXPECT_EQ(s.summaries[0].state, start_up ? protocol::NodeState::kStartingUp : protocol::NodeState::kRunning)
        << "cycle " << k;
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) {
      h.sample(m, k, 1, m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent));
    }
  };
  play(0, true);
  for (std::uint32_t k = 1; k <= 6; ++k) play(k);  // REWARD(5) in cycle 6 completes cycle 3's horizon, not 4's
  EXPECT_EQ(h.node().learner().window_size(), 0u) << "a start-up cycle's samples entered";
  play(7);  // REWARD(6): cycle 4, the first after the start-up, has its three rewards
  ASSERT_EQ(h.node().learner().window_size(), 5u);
  EXPECT_EQ(h.node().learner().window_sample(0).reward, 600) << "cycle 4: (500 + 600 + 700) / 3";
  EXPECT_EQ(h.node().counters().decisions, 8u);
  // Cycles lost in between (a jump from 7 to 10) do not start the start-up again: cycle 10's samples enter.
  for (std::uint32_t k = 10; k <= 13; ++k) play(k);
  EXPECT_EQ(h.node().learner().window_size(), 10u) << "cycles 5 and 6 were dropped by the jump, 10 entered";
  // An episode start does: cycles 20-23 are its start-up, 24 the first learned from.
  const std::size_t before = h.node().learner().window_size();
  play(20, true);
  for (std::uint32_t k = 21; k <= 26; ++k) play(k);
  EXPECT_EQ(h.node().learner().window_size(), before);
  play(27);
  EXPECT_EQ(h.node().learner().window_size(), before + 5);
}

// A reward horizon H > 1 credits each cycle with the mean of its own reward and the next H-1 ones: cycle k's
// samples enter the window once REWARD(k+H-1) is in; a reward that never comes drops the cycles waiting for it.
TEST(NodeExperience, ARewardHorizonCreditsTheMeanOfTheNextRewards) {
  RobotProfile profile = test_snake();
  profile.reward_horizon = 3;
  Harness h(3);
  h.start(profile, 3);
  const std::int16_t rewards[] = {100, 200, 601, -50, 7};
  std::vector<std::uint8_t> own_outputs;
  auto play = [&](std::uint32_t k) {
    const Sent s = h.cycle(3, k, 0.0f, k == 0 ? 0 : rewards[k - 1], k == 0);
    own_outputs.push_back(s.samples.empty() ? 0xEE : s.samples[0].output);
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) {
      h.sample(m, k, static_cast<std::uint8_t>(k % 5), m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent));
    }
  };
  play(0);
  play(1);  // REWARD(0)
  play(2);  // REWARD(1)
  EXPECT_EQ(h.node().learner().window_size(), 0u);
  play(3);  // REWARD(2): cycle 0 has its three rewards
  ASSERT_EQ(h.node().learner().window_size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const core::Sample<Cap> w = h.node().learner().window_sample(i);
    EXPECT_EQ(w.reward, 300) << "(100 + 200 + 601) / 3, rounded";
    EXPECT_EQ(w.output, i == 2 ? own_outputs[0] : 0) << i;
  }
  play(4);  // REWARD(3): cycle 1, (200 + 601 - 50) / 3 = 250.33
  ASSERT_EQ(h.node().learner().window_size(), 10u);
  EXPECT_EQ(h.node().learner().window_sample(5).reward, 250);
  EXPECT_EQ(h.node().learner().window_sample(6).output, 1);
  // Cycle 5 gets no REWARD(4) (lost): the node acts at the timeout. REWARD(5) ends cycle 2's horizon (2..4), which
  // joins with the two rewards it got, and completes cycle 3's (3..5) with two of its three; cycle 4, whose own
  // reward was lost, waits for REWARD(6).
  h.sync(5);
  h.sensor(3, 5, 0.0f);
  h.poll();
  h.advance_us(profile.cycle_timeout_us);
  h.poll();
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
  h.take();
  h.cycle(3, 6, 0.0f, 7);
  EXPECT_EQ(h.node().counters().broken_horizons, 0u);
  EXPECT_EQ(h.node().counters().gapped_horizons, 2u);
  ASSERT_EQ(h.node().learner().window_size(), 20u);
  EXPECT_EQ(h.node().learner().window_sample(10).reward, 276) << "cycle 2: (601 - 50) / 2, rounded";
  EXPECT_EQ(h.node().learner().window_sample(15).reward, -22) << "cycle 3: (-50 + 7) / 2, rounded";
  h.cycle(3, 7, 0.0f, 9);  // REWARD(6): cycle 4 has 7 and 9 of its horizon (4..6); cycle 5 has 7 and 9, waits
  ASSERT_EQ(h.node().learner().window_size(), 25u);
  EXPECT_EQ(h.node().learner().window_sample(20).reward, 8) << "cycle 4: (7 + 9) / 2";
  EXPECT_EQ(h.node().counters().gapped_horizons, 3u);
}

// Each REWARD repeats the reward before it: a node that lost REWARD(4) takes it from REWARD(5), and every cycle
// whose horizon holds cycle 4 is credited as if nothing had been lost (no gapped horizon; the same window as
// the peers that heard REWARD(4)).
TEST(NodeExperience, ALostRewardIsMendedFromTheNextOnesRepeat) {
  RobotProfile profile = test_snake();
  profile.reward_horizon = 3;
  Harness h(3);
  h.start(profile, 3);
  const std::int16_t rewards[] = {100, 200, 601, -50, 7, 9, 11};
  auto play = [&](std::uint32_t k, bool lose_reward) {
    h.sync(k, k == 0);
    h.sensor(3, k, 0.0f);
    if (k > 0 && !lose_reward) {
      h.send(protocol::Reward{k - 1, rewards[k - 1], k >= 2 ? rewards[k - 2] : protocol::kNoPreviousReward});
    }
    h.poll();
    if (lose_reward) {
      h.advance_us(profile.cycle_timeout_us);
      h.poll();
    }
    h.take();
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) {
      h.sample(m, k, static_cast<std::uint8_t>(k % 5), m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent));
    }
  };
  for (std::uint32_t k = 0; k <= 7; ++k) play(k, k == 5);  // cycle 5 gets no REWARD(4)
  EXPECT_EQ(h.node().counters().missing_rewards, 1u);
  EXPECT_EQ(h.node().counters().mended_rewards, 1u);
  EXPECT_EQ(h.node().counters().gapped_horizons, 0u);
  EXPECT_EQ(h.node().counters().broken_horizons, 0u);
  // Cycles 0..4 have complete horizons by REWARD(6): 5 cycles of 5 samples.
  ASSERT_EQ(h.node().learner().window_size(), 25u);
  EXPECT_EQ(h.node().learner().window_sample(10).reward, 186) << "cycle 2: (601 - 50 + 7) / 3";
  EXPECT_EQ(h.node().learner().window_sample(15).reward, -11) << "cycle 3: (-50 + 7 + 9) / 3, rounded";
  EXPECT_EQ(h.node().learner().window_sample(20).reward, 9) << "cycle 4: (7 + 9 + 11) / 3";
}

// Each SAMPLE repeats its module's SAMPLE of the cycle before: a node that lost module 4's SAMPLE(2) stages it
// from SAMPLE(3) (mended_samples), and its window is the one its peers got; its own SAMPLEs carry the repeat.
TEST(NodeExperience, ALostPeerSampleIsMendedFromTheNextOnesRepeat) {
  RobotProfile profile = test_snake();
  profile.reward_horizon = 3;
  Harness h(3);
  h.start(profile, 3);
  std::vector<protocol::Sample> mine;
  for (std::uint32_t k = 0; k <= 7; ++k) {
    h.sync(k, k == 0);
    h.sensor(3, k, 0.0f);
    if (k > 0) h.send(protocol::Reward{k - 1, 100, k >= 2 ? std::int16_t{100} : protocol::kNoPreviousReward});
    h.poll();
    const Sent sent = h.take();
    mine.insert(mine.end(), sent.samples.begin(), sent.samples.end());
    for (const std::uint8_t m : std::array<std::uint8_t, 4>{1, 2, 4, 5}) {
      if (m == 4 && k == 2) continue;  // lost
      protocol::Sample s;
      s.node = m;
      s.cycle = protocol::cycle_low(k);
      s.output = static_cast<std::uint8_t>((k + m) % 5);
      s.inputs = m == 1 ? snake_head_levels(kAbsent, 4) : snake_follower_levels(kAbsent);
      s.no_rule = true;
      if (k > 0) {
        s.has_previous = true;
        s.previous_output = static_cast<std::uint8_t>((k - 1 + m) % 5);
        s.previous_inputs = s.inputs;
      }
      h.send(s);
    }
  }
  EXPECT_EQ(h.node().counters().mended_samples, 1u);
  EXPECT_EQ(h.node().counters().missing_samples, 0u);
  // Cycles 0..4 have complete horizons by REWARD(6): 5 cycles of 5 samples, module 4's of cycle 2 among them.
  ASSERT_EQ(h.node().learner().window_size(), 25u);
  const core::Sample<Cap> mended = h.node().learner().window_sample(10 + 3);
  EXPECT_EQ(mended.neuron, 3);
  EXPECT_EQ(mended.output, (2 + 4) % 5);
  // The node's own SAMPLE(k) repeats its SAMPLE(k-1); the first has nothing to repeat.
  ASSERT_EQ(mine.size(), 8u);
  EXPECT_FALSE(mine[0].has_previous);
  for (std::size_t k = 1; k < mine.size(); ++k) {
    ASSERT_TRUE(mine[k].has_previous) << k;
    EXPECT_EQ(mine[k].previous_output, mine[k - 1].output) << k;
    EXPECT_EQ(mine[k].previous_inputs, mine[k - 1].inputs) << k;
  }
}

// With H = 1 a cycle whose REWARD was lost has nothing to be credited with: it is dropped.
TEST(NodeExperience, ALostRewardDropsItsCycleWhenTheHorizonIsOne) {
  RobotProfile profile = test_snake();
  ASSERT_EQ(profile.reward_horizon, 1);
  Harness h(3);
  h.start(profile, 3);
  h.cycle(3, 0, 0.0f, 0, true);
  h.cycle(3, 1, 0.0f, 100);
  ASSERT_EQ(h.node().learner().window_size(), 1u);
  h.sync(2);
  h.sensor(3, 2, 0.0f);
  h.poll();
  h.advance_us(profile.cycle_timeout_us);
  h.poll();  // REWARD(1) lost: cycle 1 closes unrewarded
  h.take();
  h.cycle(3, 3, 0.0f, 50);  // REWARD(2)
  EXPECT_EQ(h.node().learner().window_size(), 2u) << "cycles 0 and 2";
  EXPECT_EQ(h.node().counters().broken_horizons, 1u);
  EXPECT_EQ(h.node().counters().gapped_horizons, 0u);
}

}  // namespace
}  // namespace vertebra::app::test
