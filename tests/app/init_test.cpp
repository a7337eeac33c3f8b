// ModuleNode::init: module ids outside the robot and every kind of invalid profile are refused (the node stays
// in kError and does nothing); a good profile puts it in kRunning with the robot's network.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <string>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

TEST(NodeInit, BootsUntilInitialised) {
  Harness h(1);
  EXPECT_EQ(h.node().state(), protocol::NodeState::kBooting);
}

TEST(NodeInit, GoodProfilesRun) {
  for (std::uint8_t id = 1; id <= 5; ++id) {
    Harness h(id);
    ASSERT_EQ(h.node().init(snake_profile(5), id, 7), NodeInitError::kOk) << int{id};
    EXPECT_EQ(h.node().state(), protocol::NodeState::kRunning);
    EXPECT_EQ(h.node().module_id(), id);
    EXPECT_EQ(h.node().neuron(), id - 1);
    EXPECT_TRUE(h.node().learning());
    EXPECT_EQ(h.node().learner().neurons(), 5);
    EXPECT_EQ(h.node().learner().own_neuron(), id - 1);
  }
  Harness m(6);
  ASSERT_EQ(m.node().init(multiped_profile(6), 6, 7), NodeInitError::kOk);
  EXPECT_EQ(m.node().learner().outputs(5), 6);
}

TEST(NodeInit, ModuleIdOutsideTheRobotIsRefused) {
  for (const std::uint8_t id : {std::uint8_t{0}, std::uint8_t{6}, std::uint8_t{60}, std::uint8_t{255}}) {
    Harness h(1);
    EXPECT_EQ(h.node().init(test_snake(), id, 1), NodeInitError::kBadModuleId) << int{id};
    EXPECT_EQ(h.node().state(), protocol::NodeState::kError);
  }
}

struct BadProfile {
  const char* what;
  ProfileError expected;
  RobotProfile profile;
};

std::vector<BadProfile> bad_profiles() {
  std::vector<BadProfile> cases;
  auto add = [&cases](const char* what, ProfileError e, auto change) {
    RobotProfile p = test_snake();
    change(p);
    cases.push_back({what, e, p});
  };
  add("no modules", ProfileError::kNoModules, [](RobotProfile& p) { p.modules = 0; });
  add("more modules than neurons", ProfileError::kTooManyModules,
      [](RobotProfile& p) { p.modules = static_cast<std::uint8_t>(Cap::kNeurons + 1); });
  add("empty alphabet", ProfileError::kNoOutputs, [](RobotProfile& p) { p.outputs = 0; });
  add("alphabet beyond capacity", ProfileError::kTooManyOutputs,
      [](RobotProfile& p) { p.outputs = static_cast<std::uint8_t>(Cap::kOutputs + 1); });
  add("NaN target", ProfileError::kBadTarget,
      [](RobotProfile& p) { p.alphabet[2].horizontal = std::numeric_limits<float>::quiet_NaN(); });
  add("target beyond pi", ProfileError::kBadTarget, [](RobotProfile& p) { p.alphabet[4].vertical = 3.2f; });
  add("angle input without quantizer", ProfileError::kBadInput,
      [](RobotProfile& p) { p.inputs[2].quantizer = core::Quantizer<Cap::kLevels>{}; });
  add("quantizer with more levels than the capacity", ProfileError::kBadInput, [](RobotProfile& p) {
    p.inputs[2].quantizer =
        core::Quantizer<Cap::kLevels>::uniform(-1.0f, 1.0f, static_cast<std::uint8_t>(Cap::kLevels + 1));
  });
  add("quantizer with an empty range", ProfileError::kBadInput,
      [](RobotProfile& p) { p.inputs[2].quantizer = core::Quantizer<Cap::kLevels>::uniform(1.0f, 1.0f, 3); });
  add("alpha above 0.5", ProfileError::kBadLearnerParams, [](RobotProfile& p) { p.learner.alpha = 0.9f; });
  add("d0 above d_max", ProfileError::kBadLearnerParams, [](RobotProfile& p) {
    p.learner.d0 = 3;
    p.learner.d_max = 2;
  });
  add("exploration above 1", ProfileError::kBadLearnerParams, [](RobotProfile& p) { p.learner.exploration = 1.5f; });
  add("zero cycle timeout", ProfileError::kBadTimeout, [](RobotProfile& p) { p.cycle_timeout_us = 0; });
  add("zero reward horizon", ProfileError::kBadRewardHorizon, [](RobotProfile& p) { p.reward_horizon = 0; });
  add("reward horizon beyond the capacity", ProfileError::kBadRewardHorizon,
      [](RobotProfile& p) { p.reward_horizon = static_cast<std::uint8_t>(kMaxRewardHorizon + 1); });
  const auto step = [](RobotProfile& p) {
    p.alphabet_kind = AlphabetKind::kStep;
    p.phases = 3;
    p.outputs = 3;
  };
  add("a step alphabet with more outputs than phases", ProfileError::kBadPhases, [step](RobotProfile& p) {
    step(p);
    p.outputs = 4;
  });
  add("a step alphabet with one phase", ProfileError::kBadPhases, [step](RobotProfile& p) {
    step(p);
    p.phases = 1;
    p.outputs = 1;
  });
  add("a step alphabet where a neuron has no phase input", ProfileError::kBadPhases, [step](RobotProfile& p) {
    step(p);
    p.inputs[1] = InputSpec{};  // the head's own output
  });
  return cases;
}

// The ProfileError enumerators after kOk: to_string names each one and nothing beyond them.
std::size_t profile_error_count() {
  std::size_t n = 0;
  while (std::strcmp(to_string(static_cast<ProfileError>(n + 1)), "invalid profile error") != 0) ++n;
  return n;
}

TEST(NodeInit, EveryProfileErrorIsRefused) {
  std::set<ProfileError> seen;
  for (const BadProfile& c : bad_profiles()) {
    EXPECT_EQ(c.profile.validate(), c.expected) << c.what;
    seen.insert(c.expected);
    Harness h(1);
    EXPECT_EQ(h.node().init(c.profile, 1, 1), NodeInitError::kBadProfile) << c.what;
    EXPECT_EQ(h.node().state(), protocol::NodeState::kError) << c.what;
  }
  // Every error the profile can report is covered above.
  EXPECT_EQ(seen.size(), profile_error_count());
}

TEST(NodeInit, ProfileErrorsHaveDistinctMessages) {
  std::set<std::string> messages;
  for (std::size_t e = 0; e <= profile_error_count(); ++e) {
    const char* text = to_string(static_cast<ProfileError>(e));
    ASSERT_NE(text, nullptr);
    EXPECT_GT(std::strlen(text), 0u);
    messages.insert(text);
  }
  EXPECT_EQ(messages.size(), profile_error_count() + 1);
}

TEST(NodeInit, ARefusedNodeStaysSilent) {
  Harness h(1);
  RobotProfile p = test_snake();
  p.cycle_timeout_us = 0;
  ASSERT_EQ(h.node().init(p, 1, 1), NodeInitError::kBadProfile);
  h.sync(0, true);
  h.sensor(1, 0, 0.0f);
  h.poll();
  h.advance_us(1000000);
  h.poll();
  const Sent sent = h.take();
  EXPECT_TRUE(sent.motors.empty());
  EXPECT_TRUE(sent.samples.empty());
  EXPECT_TRUE(sent.summaries.empty());
}

TEST(NodeInit, ReinitAfterARefusalRuns) {
  Harness h(2);
  ASSERT_EQ(h.node().init(test_snake(), 9, 1), NodeInitError::kBadModuleId);
  h.start(test_snake(), 2);
  h.sync(0, true);
  h.sensor(2, 0, 0.0f);
  h.poll();
  EXPECT_EQ(h.take().motors.size(), 1u);
}

}  // namespace
}  // namespace vertebra::app::test
