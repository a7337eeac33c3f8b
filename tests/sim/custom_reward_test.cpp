// A mission's custom reward (Mission::custom_reward, sim_host/goal.hpp): the plant pays what it returns, once
// per period, with the turn credit still on top under kGoal; it is handed the period and the start pose; and a
// plant without one pays what it always did.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sim_host/gaits.hpp"
#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

constexpr int kPeriods = 40;

StepResult advance_serpenoid(Plant& plant) {
  test::set_gait_targets(plant, Gait::defaults(GaitKind::kSerpenoid));
  return plant.advance();
}

Plant snake_with(const Mission& mission) {
  auto plant = Plant::create(test::shipped("snake6"), 3);
  // GoogleTest reports an exception as the test's failure.
  if (!plant.ok()) throw std::runtime_error(plant.error().message);
  plant->set_mission(mission);
  return std::move(*plant);
}

// Not any built-in reward: a mix of the period's figures that changes from period to period.
double made_up(const RewardInput& input) {
  return 0.5 * input.step.goal_speed_mps - 0.25 * input.step.heading_speed_mps + 0.01 * input.step.time;
}

TEST(CustomReward, ThePlantPaysWhatTheHookReturnsEveryPeriod) {
  for (const RewardKind kind : {RewardKind::kGoal, RewardKind::kHeading}) {
    std::vector<double> returned;
    Mission mission;
    mission.reward = kind;
    mission.custom_reward = [&returned](const RewardInput& input) {
      returned.push_back(made_up(input));
      return returned.back();
    };
    Plant plant = snake_with(mission);
    for (int k = 0; k < kPeriods; ++k) {
      const StepResult step = advance_serpenoid(plant);
      ASSERT_EQ(returned.size(), static_cast<std::size_t>(k + 1)) << "one call per period";
      EXPECT_EQ(step.reward_mps, returned.back()) << to_string(kind) << ", period " << k;
      EXPECT_EQ(step.paid_mps, returned.back()) << to_string(kind) << ", period " << k;
    }
  }
}

TEST(CustomReward, ItIsHandedThePeriodAsTheBuiltInRewardSawItAndTheStartPose) {
  Mission builtin;
  builtin.goal = *goal_from_heading_deg(30.0);
  Plant reference = snake_with(builtin);

  std::vector<RewardInput> seen;
  Mission custom = builtin;
  custom.custom_reward = [&seen](const RewardInput& input) {
    seen.push_back(input);
    return 0.0;
  };
  Plant plant = snake_with(custom);
  const Vec3 start = plant.com();
  const Vec3 start_heading = plant.heading();
  Vec3 period_start = start;
  for (int k = 0; k < kPeriods; ++k) {
    // The reward does not touch the physics: both plants move alike, so the built-in figures must match.
    const StepResult expected = advance_serpenoid(reference);
    advance_serpenoid(plant);
    const RewardInput& in = seen.back();
    EXPECT_EQ(in.step.reward_mps, expected.reward_mps) << "period " << k;
    EXPECT_EQ(in.step.goal_speed_mps, expected.goal_speed_mps) << "period " << k;
    EXPECT_EQ(in.step.com, expected.com) << "period " << k;
    EXPECT_EQ(in.step.time, expected.time) << "period " << k;
    EXPECT_EQ(in.period_start_com, period_start) << "period " << k;
    EXPECT_EQ(in.run_start_com, start);
    EXPECT_EQ(in.run_start_heading, start_heading);
    EXPECT_EQ(in.goal.direction, plant.goal().direction);
    period_start = in.step.com;
  }
}

TEST(CustomReward, TheTurnCreditIsStillPaidOnTopUnderTheGoalReward) {
  Mission builtin;
  builtin.goal = *goal_from_heading_deg(60.0);
  builtin.turn_credit_m = 2.0;
  Plant reference = snake_with(builtin);
  Mission custom = builtin;
  custom.custom_reward = made_up;
  Plant plant = snake_with(custom);
  double most_credit = 0.0;
  for (int k = 0; k < 60; ++k) {
    const StepResult expected = advance_serpenoid(reference);
    const StepResult step = advance_serpenoid(plant);
    const double credit = expected.paid_mps - expected.reward_mps;
    EXPECT_NEAR(step.paid_mps, step.reward_mps + credit, 1e-12) << "period " << k;
    most_credit = std::max(most_credit, std::abs(credit));
  }
  EXPECT_GT(most_credit, 0.0);  // the serpenoid's course does change in 6 s
}

TEST(CustomReward, AValueThatIsNotFiniteCountsAsZero) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    Mission mission;
    mission.custom_reward = [bad](const RewardInput&) { return bad; };
    Plant plant = snake_with(mission);
    const StepResult step = advance_serpenoid(plant);
    EXPECT_EQ(step.reward_mps, 0.0);
    EXPECT_EQ(step.paid_mps, 0.0);
  }
}

TEST(CustomReward, WithoutOneThePlantPaysTheBuiltInRewardAndSaysWhichItIs) {
  Plant plain = snake_with(Mission{});
  EXPECT_FALSE(plain.has_custom_reward());
  EXPECT_EQ(plain.reward_name(), "goal");
  for (int k = 0; k < 10; ++k) {
    const StepResult step = advance_serpenoid(plain);
    EXPECT_EQ(step.reward_mps, step.goal_speed_mps);
    EXPECT_EQ(step.paid_mps, step.reward_mps);
  }
  Mission heading;
  heading.reward = RewardKind::kHeading;
  EXPECT_EQ(snake_with(heading).reward_name(), "heading");
  EXPECT_EQ(reward_name(heading), "heading");

  Mission custom;
  custom.custom_reward = made_up;
  custom.custom_reward_name = "made_up";
  const Plant with = snake_with(custom);
  EXPECT_TRUE(with.has_custom_reward());
  EXPECT_EQ(with.reward_name(), "custom");
  EXPECT_EQ(with.custom_reward_name(), "made_up");
  EXPECT_EQ(reward_name(custom), "custom");
}

}  // namespace
}  // namespace vertebra::sim
