// The robot profiles' alphabets and wiring: the seed's levels alphabets and the cycle alphabets
// (robot_profile.hpp), including the constexpr sine the cycle alphabets are computed with.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "firmware/app/robot_profile.hpp"

namespace vertebra::app::test {
namespace {

constexpr double kPi = 3.14159265358979;

TEST(Profile, CycleSineMatchesTheLibrarySine) {
  double worst = 0.0;
  for (int i = -2000; i <= 2000; ++i) {
    const float x = static_cast<float>(i) * 0.01f;  // -20 .. 20 rad: several turns either way
    worst = std::max(worst, std::fabs(static_cast<double>(cycle_sin(x)) - std::sin(static_cast<double>(x))));
  }
  EXPECT_LT(worst, 2e-6);
  static_assert(cycle_sin(0.0f) == 0.0f);
}

TEST(Profile, SnakeLevelsAlphabetIsEvenlySpacedAngles) {
  const RobotProfile p = snake_profile(5, 3, 0.8f);
  EXPECT_EQ(p.alphabet_kind, AlphabetKind::kLevels);
  ASSERT_EQ(p.outputs, 3);
  EXPECT_FLOAT_EQ(p.alphabet[0].horizontal, -0.8f);
  EXPECT_FLOAT_EQ(p.alphabet[1].horizontal, 0.0f);
  EXPECT_FLOAT_EQ(p.alphabet[2].horizontal, 0.8f);
  EXPECT_EQ(p.validate(), ProfileError::kOk);
}

TEST(Profile, SnakeCycleAlphabetListsThePhasesOfASine) {
  const RobotProfile p = snake_cycle_profile(5, 8, 1.0f, 3);
  EXPECT_EQ(p.alphabet_kind, AlphabetKind::kCycle);
  ASSERT_EQ(p.outputs, 8);
  for (std::uint8_t y = 0; y < 8; ++y) {
    EXPECT_NEAR(p.alphabet[y].horizontal, std::sin(2.0 * kPi * y / 8.0), 1e-5) << int{y};
    EXPECT_EQ(p.alphabet[y].vertical, 0.0f) << int{y};
  }
  // Phases 1 and 3 share a target: the index, not the angle, tells the way the joint goes.
  EXPECT_NEAR(p.alphabet[1].horizontal, p.alphabet[3].horizontal, 1e-5);
  EXPECT_EQ(p.validate(), ProfileError::kOk);
  // The seed's wiring: followers hear the previous neuron's output, the head its own and its bending angle.
  EXPECT_EQ(p.inputs[0].source, InputSource::kFeederOutput);
  EXPECT_EQ(p.inputs[0].scope, InputScope::kFollowers);
  EXPECT_EQ(p.inputs[1].source, InputSource::kOwnOutput);
  EXPECT_EQ(p.inputs[1].scope, InputScope::kHead);
  EXPECT_EQ(p.inputs[2].source, InputSource::kOwnAngleH);
  EXPECT_EQ(p.inputs[2].quantizer.levels(), 3);
  const auto net = p.network();
  EXPECT_EQ(net.neuron[0].inputs[1].levels(), 8);  // own output: one level per phase
  EXPECT_FALSE(net.neuron[0].inputs[0].present());
  EXPECT_FALSE(net.neuron[3].inputs[1].present());
}

TEST(Profile, SnakeCycleWithoutBendingAngle) {
  const RobotProfile p = snake_cycle_profile(5, 6, 1.0f, 0);
  EXPECT_EQ(p.inputs[2].source, InputSource::kNone);
  EXPECT_EQ(p.validate(), ProfileError::kOk);
}

TEST(Profile, MultipedCycleAlphabetIsTheMetachronalLegTrajectory) {
  const double swing = 1.2;
  const double lift = 0.2;
  const double phase = 1.0472;
  const RobotProfile p = multiped_cycle_profile(6, 6, 1.2f, 0.2f, 1.0472f, 3, 3);
  EXPECT_EQ(p.alphabet_kind, AlphabetKind::kCycle);
  ASSERT_EQ(p.outputs, 6);
  std::set<std::pair<int, int>> cells;
  for (std::uint8_t y = 0; y < 6; ++y) {
    const double theta = 2.0 * kPi * y / 6.0;
    EXPECT_NEAR(p.alphabet[y].horizontal, swing * std::sin(theta), 1e-5) << int{y};
    EXPECT_NEAR(p.alphabet[y].vertical, lift * std::sin(theta + phase), 1e-5) << int{y};
    // Every phase's target falls in its own swing x lift cell, so a leg's position tells its phase.
    cells.insert({p.inputs[2].quantizer.quantize(p.alphabet[y].horizontal),
                  p.inputs[3].quantizer.quantize(p.alphabet[y].vertical)});
  }
  EXPECT_EQ(cells.size(), 6u);
  EXPECT_EQ(p.inputs[0].source, InputSource::kFeederAngleH);
  EXPECT_EQ(p.inputs[0].scope, InputScope::kFollowers);
  EXPECT_EQ(p.inputs[3].source, InputSource::kOwnAngleV);
  EXPECT_EQ(p.inputs[3].scope, InputScope::kHead);
  EXPECT_EQ(p.validate(), ProfileError::kOk);
}

// The step profiles' defaults: every module reads the goal bearing (5 sectors), and the two turn outputs follow
// the deviations; set_bearing_scope gives the bearing back to the head alone.
TEST(Profile, StepProfilesGiveEveryModuleTheBearing) {
  for (RobotProfile p : {snake_step_profile(5), multiped_step_profile(6)}) {
    EXPECT_EQ(p.inputs[3].source, InputSource::kGoalBearing);
    EXPECT_EQ(p.inputs[3].scope, InputScope::kAll);
    EXPECT_EQ(p.inputs[3].quantizer.levels(), 5);
    EXPECT_EQ(p.turn_outputs, 2);
    EXPECT_EQ(p.outputs, 7);
    for (std::uint8_t j = 0; j < p.modules; ++j) EXPECT_TRUE(p.input_present(j, 3)) << int{j};
    EXPECT_EQ(p.validate(), ProfileError::kOk);
    set_bearing_scope(p, InputScope::kHead);
    EXPECT_TRUE(p.input_present(0, 3));
    for (std::uint8_t j = 1; j < p.modules; ++j) EXPECT_FALSE(p.input_present(j, 3)) << int{j};
  }
  // A profile with no bearing input is left as it is.
  RobotProfile none = snake_step_profile(5, 6, 5, 1.0f, 0, 0);
  set_bearing_scope(none, InputScope::kHead);
  for (std::uint8_t j = 0; j < none.modules; ++j) EXPECT_FALSE(none.input_present(j, 3)) << int{j};
}

// phase_advance and phase_lag set the wave's frequency apart from its lag: with 2 and 1 a head that continues
// moves on two phases a period and a follower that continues lags its feeder by one.
TEST(Profile, AWaveStepSetsTheFrequencyApartFromTheLag) {
  RobotProfile p = snake_step_profile(5, 8, 5, 0.6f, 0, 0, false);
  const RobotProfile plain = p;
  using Levels = core::Levels<Cap>;
  constexpr std::uint8_t kAbsent = core::kAbsent;
  const Levels head = {kAbsent, 3, kAbsent, kAbsent};      // the head's own last phase
  const Levels follower = {3, kAbsent, kAbsent, kAbsent};  // the feeder's last phase
  // The default wave: head +1, a follower takes its feeder's phase.
  EXPECT_EQ(p.target_index(0, 0, head), 4);
  EXPECT_EQ(p.target_index(2, 0, follower), 3);
  p.phase_advance = 2;
  p.phase_lag = 1;
  EXPECT_EQ(p.validate(), ProfileError::kOk);
  EXPECT_EQ(p.target_index(0, 0, head), 5) << "the head moves on two phases";
  EXPECT_EQ(p.target_index(2, 0, follower), 4) << "the feeder is now at 5: one phase behind it";
  EXPECT_EQ(p.target_index(0, 1, head), 6) << "deviation +1";
  EXPECT_EQ(p.target_index(2, 2, follower), 3) << "deviation -1";
  EXPECT_EQ(p.target_index(2, 4, Levels{7, kAbsent, kAbsent, kAbsent}), 6) << "deviation -2, modulo the phases";
  // A lag of 0 is a standing wave, every joint in phase: allowed.
  p.phase_lag = 0;
  EXPECT_EQ(p.validate(), ProfileError::kOk);
  EXPECT_EQ(p.target_index(2, 0, follower), 5);
  // A saved rule means another thing under another wave step.
  EXPECT_NE(p.fingerprint(), plain.fingerprint());
  EXPECT_FALSE(same_profile(p, plain));
  // Out of range: no advance, a whole turn, a lag of a whole turn.
  for (const auto& [advance, lag] : {std::pair{0, 1}, std::pair{8, 1}, std::pair{1, 8}, std::pair{200, 1}}) {
    RobotProfile bad = plain;
    bad.phase_advance = static_cast<std::uint8_t>(advance);
    bad.phase_lag = static_cast<std::uint8_t>(lag);
    EXPECT_EQ(bad.validate(), ProfileError::kBadPhases) << advance << " " << lag;
  }
  // Other alphabets do not read them.
  RobotProfile cycle = snake_cycle_profile(5);
  const std::uint32_t before = cycle.fingerprint();
  cycle.phase_advance = 0;
  EXPECT_EQ(cycle.validate(), ProfileError::kOk);
  EXPECT_EQ(cycle.fingerprint(), before);
}

TEST(Profile, CycleAlphabetBeyondTheCapacityIsRefused) {
  const RobotProfile p = snake_cycle_profile(5, static_cast<std::uint8_t>(Cap::kOutputs + 1), 1.0f, 3);
  EXPECT_EQ(p.validate(), ProfileError::kTooManyOutputs);
}

}  // namespace
// shape() is what the node configures its learner with (network() does not fit a module's stack): it must say
// exactly what network() says of every neuron.
TEST(Profile, ShapeIsTheNetworksShape) {
  for (const RobotProfile& p : {snake_profile(5), snake_cycle_profile(5), multiped_profile(6, 3, 0.5f, 2, 0.4f),
                                multiped_cycle_profile(6), snake_profile(23, 5, 0.8f)}) {
    const core::NetworkShape<Cap> a = p.shape();
    const core::NetworkShape<Cap> b = p.network().shape();
    EXPECT_EQ(a.neurons, b.neurons);
    EXPECT_EQ(a.reward_scale, b.reward_scale);
    for (std::size_t j = 0; j < Cap::kNeurons; ++j) {
      EXPECT_EQ(a.neuron[j].outputs, b.neuron[j].outputs) << j;
      EXPECT_EQ(a.neuron[j].levels, b.neuron[j].levels) << j;
    }
    EXPECT_TRUE(a.validate().ok());
  }
}

}  // namespace vertebra::app::test
