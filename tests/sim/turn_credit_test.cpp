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

// Walks backwards towards the goal (travel along y, heading -y), then turns round on the spot of its course
// (the heading swings through +x to +y over 20 periods while the travel stays along y), then walks on facing
// the goal. Returns the credit paid over the run.
double credit_turning_round(double heading_weight) {
  TurnCredit credit(2.0, 6, heading_weight);
  credit.reset({0.0, 0.0, 0.0});
  Vec3 com;
  double paid = 0.0;
  constexpr double kPi = 3.14159265358979323846;
  for (int k = 0; k < 50; ++k) {
    const double angle = k < 10 ? -kPi / 2 : (k < 30 ? -kPi / 2 + kPi * (k - 9) / 20.0 : kPi / 2);
    com = com + Vec3{0.0, 0.02, 0.0};
    paid += credit.period(com, kAlongY, Vec3{std::cos(angle), std::sin(angle), 0.0}, kPeriod) * kPeriod;
  }
  return paid;
}

TEST(TurnCredit, TheHeadingsWeightPaysABodyTurningRoundWhileItsCourseAlreadyPointsAtTheGoal) {
  // The course alone (w = 0) pays nothing: the travel points at the goal all along. With the heading's weight
  // w the turn is paid L w (cos 0 - cos 180) = 2 L w.
  EXPECT_NEAR(credit_turning_round(0.0), 0.0, 1e-9);
  EXPECT_NEAR(credit_turning_round(0.5), 2.0, 1e-9);
  EXPECT_NEAR(credit_turning_round(1.0), 4.0, 1e-9);
  EXPECT_NEAR(credit_turning_round(3.0), 4.0, 1e-9);  // clamped to 1
  // Without the heading, the weight changes nothing.
  TurnCredit with(2.0, 6, 1.0);
  TurnCredit without(2.0, 6);
  with.reset({0.0, 0.0, 0.0});
  without.reset({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(with.heading_weight(), 1.0);
  EXPECT_DOUBLE_EQ(without.heading_weight(), 0.0);
}

TEST(TurnCredit, AMultipedsPotentialIsItsHeadingByDefaultASnakesItsCourse) {
  EXPECT_DOUBLE_EQ(default_turn_credit_heading(RobotKind::kMultiped), 1.0);
  EXPECT_DOUBLE_EQ(default_turn_credit_heading(RobotKind::kSnake), 0.0);
}

TEST(TurnCredit, ThePlantPaysTheHeadingsPotentialWhenTheMissionWeighsIt) {
  auto plant = Plant::create(test::shipped("multiped6"), 1);
  ASSERT_TRUE(plant.ok());
  Mission mission;
  mission.goal = *goal_from_heading_deg(60.0);
  mission.turn_credit_m = 0.25;
  mission.turn_credit_heading = 1.0;
  plant->set_mission(mission);
  // The same credit computed beside the plant from the heading it reports, and the course's for comparison.
  TurnCredit expected(0.25, mission.turn_window_periods, 1.0);
  TurnCredit course(0.25, mission.turn_window_periods);
  expected.reset(plant->com());
  course.reset(plant->com());
  double differs = 0.0;
  for (int k = 0; k < 40; ++k) {
    test::set_gait_targets(*plant, Gait::defaults(GaitKind::kMetachronal));
    const StepResult step = plant->advance();
    const double credit = expected.period(step.com, plant->goal().direction, plant->heading(), step.period);
    EXPECT_NEAR(step.paid_mps, step.reward_mps + credit, 1e-9) << "period " << k;
    differs = std::max(differs, std::abs(credit - course.period(step.com, plant->goal().direction, step.period)));
  }
  EXPECT_GT(differs, 1e-6);  // the heading's potential is not the course's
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
