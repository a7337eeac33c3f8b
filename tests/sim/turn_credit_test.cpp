// Turn credit (sim_host/turn_credit.hpp): potential-based, so straight travel earns nothing, a turn towards the
// goal is paid L x the change in the course's cosine, and the plant pays it only under the goal reward.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_host/gait_runner.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/turn_credit.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

constexpr double kPeriod = 0.1;
const Vec3 kAlongY{0.0, 1.0, 0.0};

TEST(TurnCredit, StraightTravelEarnsNothingAndTheFirstWindowPaysNothing) {
  TurnCredit credit(2.0, 6);
  credit.reset({0.0, 0.0, 0.0});
  for (int k = 1; k <= 40; ++k) {
    const Vec3 com{0.03 * k, 0.05 * k, 0.0};  // a straight course at 31 degrees off the goal's
    EXPECT_NEAR(credit.period(com, kAlongY, kPeriod), 0.0, 1e-9) << "period " << k;
  }
  EXPECT_NEAR(credit.potential(), 2.0 * 0.05 / std::hypot(0.03, 0.05), 1e-12);
}

// Travels along x (across the goal's direction), then turns onto y (the goal's): the credit over the turn sums
// to L (cos 0 - cos 90) = L; the same turn away from the goal sums to -L.
double credit_over_a_turn(double turn_to_y) {
  TurnCredit credit(2.0, 6);
  credit.reset({0.0, 0.0, 0.0});
  Vec3 com;
  double paid = 0.0;
  for (int k = 0; k < 20; ++k) {
    com = com + Vec3{0.05, 0.0, 0.0};
    paid += credit.period(com, kAlongY, kPeriod) * kPeriod;
  }
  for (int k = 0; k < 20; ++k) {
    com = com + Vec3{0.0, 0.05 * turn_to_y, 0.0};
    paid += credit.period(com, kAlongY, kPeriod) * kPeriod;
  }
  return paid;
}

TEST(TurnCredit, ATurnTowardsTheGoalIsPaidLTimesTheChangeInTheCoursesCosine) {
  EXPECT_NEAR(credit_over_a_turn(1.0), 2.0, 1e-9);
  EXPECT_NEAR(credit_over_a_turn(-1.0), -2.0, 1e-9);
}

TEST(TurnCredit, ABodyThatBarelyMovesIsPaidLittleForItsCourse) {
  TurnCredit credit(2.0, 6);
  credit.reset({0.0, 0.0, 0.0});
  double most = 0.0;
  for (int k = 1; k <= 60; ++k) {
    // A twitch of 1 mm each way: its "course" swings about, but it goes nowhere.
    const Vec3 com{0.001 * std::cos(2.1 * k), 0.001 * std::sin(1.3 * k), 0.0};
    most = std::max(most, std::abs(credit.period(com, kAlongY, kPeriod)));
  }
  // At most L x (2 mm / 10 mm) of potential either way, per period.
  EXPECT_LE(most, 2.0 * 2.0 * 0.2 / kPeriod);
}

StepResult advance_serpenoid(Plant& plant) {
  test::set_gait_targets(plant, Gait::defaults(GaitKind::kSerpenoid));
  return plant.advance();
}

TEST(TurnCredit, ThePlantPaysItOnTopOfTheGoalRewardOnly) {
  for (const RewardKind kind : {RewardKind::kGoal, RewardKind::kHeading}) {
    auto plant = Plant::create(test::shipped("snake6"), 1);
    ASSERT_TRUE(plant.ok());
    Mission mission;
    mission.goal = *goal_from_heading_deg(60.0);
    mission.reward = kind;
    mission.turn_credit_m = 2.0;
    plant->set_mission(mission);
    // The same credit, computed beside the plant from the positions it reports.
    TurnCredit expected(2.0, mission.turn_window_periods);
    expected.reset(plant->com());
    double differs = 0.0;
    for (int k = 0; k < 60; ++k) {
      const StepResult step = advance_serpenoid(*plant);
      const double credit = expected.period(step.com, plant->goal().direction, step.period);
      if (kind == RewardKind::kGoal) {
        EXPECT_NEAR(step.paid_mps, step.reward_mps + credit, 1e-9) << "period " << k;
      } else {
        EXPECT_DOUBLE_EQ(step.paid_mps, step.reward_mps) << "period " << k;
      }
      differs = std::max(differs, std::abs(credit));
    }
    EXPECT_GT(differs, 0.0);  // the serpenoid's course does change in 6 s
  }
}

TEST(TurnCredit, WithNoLengthThePlantPaysTheRewardExactly) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  for (int k = 0; k < 30; ++k) {
    const StepResult step = advance_serpenoid(*plant);
    EXPECT_EQ(step.paid_mps, step.reward_mps);
  }
}

}  // namespace
}  // namespace vertebra::sim
