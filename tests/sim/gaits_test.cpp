// Scripted gaits: the formulas, and the stated distances: serpenoid snake6 >= 5 m in 20 s on anisotropic
// friction and less than a quarter of that on isotropic friction; metachronal multiped6 >= 1 m in 20 s.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_host/gait_runner.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

GaitRunResult run(const RobotConfig& config, const Gait& gait, double seconds, std::uint64_t seed = 1) {
  auto plant = Plant::create(config, seed);
  EXPECT_TRUE(plant.ok());
  GaitRunOptions options;
  options.seconds = seconds;
  return run_gait(*plant, gait, options);
}

TEST(GaitFormula, SerpenoidWaveRunsHeadToTail) {
  Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  gait.values = {0.8, 1.0, 0.8, 0.2, std::numbers::pi / 2.0};
  const double t = 0.3;
  const double phase = 2.0 * std::numbers::pi * t - 2 * 0.8;
  EXPECT_NEAR(gait.target(2, t).h, 0.8 * std::sin(phase), 1e-12);
  EXPECT_NEAR(gait.target(2, t).v, 0.2 * std::cos(phase), 1e-12);
  // Joint 1 repeats joint 0 beta / (2 pi f) later.
  const double delay = 0.8 / (2.0 * std::numbers::pi);
  EXPECT_NEAR(gait.target(1, t + delay).h, gait.target(0, t).h, 1e-12);
  EXPECT_DOUBLE_EQ(gait.value("phase_lag"), 0.8);
}

TEST(GaitFormula, MetachronalLiftLeadsSwing) {
  Gait gait = Gait::defaults(GaitKind::kMetachronal);
  EXPECT_EQ(gait_parameters(GaitKind::kMetachronal)[0].name, "swing_amplitude");
  // At the cycle's start the foot is mid-swing moving forwards and fully lifted.
  EXPECT_NEAR(gait.target(0, 0.0).h, 0.0, 1e-12);
  EXPECT_NEAR(gait.target(0, 0.0).v, gait.value("lift_amplitude"), 1e-12);
}

TEST(SerpenoidGait, MovesSnake6ForwardOnAnisotropicFriction) {
  const GaitRunResult r = run(test::shipped("snake6"), Gait::defaults(GaitKind::kSerpenoid), 20.0);
  EXPECT_GE(r.distance_m, 5.0);
  EXPECT_NEAR(r.seconds, 20.0, 1e-6);
}

TEST(SerpenoidGait, IsotropicFrictionGivesClearlyLess) {
  RobotConfig config = test::shipped("snake6");
  const double anisotropic = run(config, Gait::defaults(GaitKind::kSerpenoid), 20.0).distance_m;
  config.friction.model = FrictionModel::kIsotropic;
  const double isotropic = run(config, Gait::defaults(GaitKind::kSerpenoid), 20.0).distance_m;
  EXPECT_LT(std::abs(isotropic), 0.25 * anisotropic);
}

TEST(SerpenoidGait, ReversedWaveMovesBackwards) {
  Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  gait.values[2] = -0.8;
  EXPECT_LT(run(test::shipped("snake6"), gait, 10.0).distance_m, -1.0);
}

TEST(SerpenoidGait, NoWaveNoMotion) {
  Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  gait.values[0] = 0.0;
  EXPECT_LT(std::abs(run(test::shipped("snake6"), gait, 5.0).distance_m), 0.01);
}

TEST(MetachronalGait, MovesMultiped6Forward) {
  auto plant = Plant::create(test::shipped("multiped6"), 1);
  ASSERT_TRUE(plant.ok());
  const double x0 = plant->com().x;
  GaitRunOptions options;
  options.seconds = 20.0;
  const GaitRunResult r = run_gait(*plant, Gait::defaults(GaitKind::kMetachronal), options);
  EXPECT_GE(r.distance_m, 1.0);
  EXPECT_GE(plant->com().x - x0, 1.0);  // forwards is +x, where the head pointed
}

TEST(Reward, IsTheComSpeedAlongTheStartHeadingWithTheHeadingReward) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  plant->set_mission({Goal{}, RewardKind::kHeading});
  const Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  for (int k = 0; k < 30; ++k) {
    test::set_gait_targets(*plant, gait);
    const Vec3 heading = plant->heading();
    const Vec3 start = plant->com();
    const StepResult step = plant->advance();
    EXPECT_NEAR(step.period, 0.1, 1e-12);
    EXPECT_NEAR(step.time, 0.1 * (k + 1), 1e-9);
    EXPECT_NEAR(step.reward_mps, dot(step.com - start, heading) / 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(step.heading_speed_mps, step.reward_mps);
    EXPECT_NEAR(norm(step.heading), 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(step.heading.z, 0.0);
  }
}

TEST(Reward, ByDefaultIsTheComSpeedAlongTheInitialHeading) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  EXPECT_EQ(plant->reward_kind(), RewardKind::kGoal);
  const Vec3 goal = plant->goal().direction;
  const Vec3 initial = plant->heading();
  EXPECT_NEAR(dot(goal, initial), 1.0, 1e-12);
  const Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  for (int k = 0; k < 30; ++k) {
    test::set_gait_targets(*plant, gait);
    const Vec3 start = plant->com();
    const StepResult step = plant->advance();
    const Vec3 d = step.com - start;
    // Along the goal direction fixed at the start, whatever the body's heading is now.
    EXPECT_NEAR(step.reward_mps, (d.x * goal.x + d.y * goal.y) / 0.1, 1e-12);
    EXPECT_DOUBLE_EQ(step.goal_speed_mps, step.reward_mps);
    EXPECT_NEAR(step.bearing_rad, plant->goal_bearing(), 1e-12);
  }
}

TEST(Reward, AGoalPointPaysTheSpeedOfApproachAndTheBearingPointsAtIt) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  Goal g;
  g.kind = Goal::Kind::kPoint;
  g.ahead_m = 0.0;
  g.left_m = 3.0;  // straight to the left of the start
  plant->set_mission({g, RewardKind::kGoal});
  EXPECT_NEAR(plant->goal_bearing(), 1.5707963, 1e-3);
  const double start_distance = goal_distance(plant->goal(), plant->com());
  EXPECT_NEAR(start_distance, 3.0, 1e-9);
  const Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  for (int k = 0; k < 20; ++k) {
    test::set_gait_targets(*plant, gait);
    const double before = goal_distance(plant->goal(), plant->com());
    const StepResult step = plant->advance();
    EXPECT_NEAR(step.reward_mps, (before - step.goal_distance_m) / 0.1, 1e-9);
  }
}

TEST(GaitRunner, ContinuousTargetsAlsoMoveTheSnake) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  GaitRunOptions options;
  options.seconds = 10.0;
  options.warmup = 2.0;
  options.continuous = true;
  const GaitRunResult r = run_gait(*plant, Gait::defaults(GaitKind::kSerpenoid), options);
  EXPECT_GE(r.measured_speed_mps, 0.25);
  EXPECT_NEAR(r.seconds, 10.0, 1e-6);
}

// With continuous targets the runner steps the physics itself; its periods are paid and described as the
// plant's own: towards a goal point, the reward is the speed of approach and the distance is the goal's.
TEST(GaitRunner, ContinuousTargetsArePaidForTheMission) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  Goal g;
  g.kind = Goal::Kind::kPoint;
  g.ahead_m = 3.0;
  plant->set_mission({g, RewardKind::kGoal});
  const Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  double before = goal_distance(plant->goal(), plant->com());
  for (int k = 0; k < 20; ++k) {
    const Vec3 start = plant->com();
    const Vec3 start_heading = plant->heading();
    const int steps = static_cast<int>(std::lround(0.1 / plant->step_size()));
    for (int s = 0; s < steps; ++s) {
      test::set_gait_targets(*plant, gait);
      plant->advance(plant->step_size());
    }
    const StepResult step = plant->period_result(start, start_heading, steps * plant->step_size());
    EXPECT_NEAR(step.goal_distance_m, goal_distance(plant->goal(), plant->com()), 1e-12);
    EXPECT_NEAR(step.reward_mps, (before - step.goal_distance_m) / step.period, 1e-9);
    EXPECT_NEAR(step.heading_speed_mps, dot(step.com - start, start_heading) / step.period, 1e-12);
    before = step.goal_distance_m;
  }
  GaitRunOptions options;
  options.seconds = 4.0;
  options.continuous = true;
  auto fresh = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(fresh.ok());
  fresh->set_mission({g, RewardKind::kGoal});
  const double start_distance = goal_distance(fresh->goal(), fresh->com());
  const GaitRunResult r = run_gait(*fresh, gait, options);
  // Progress towards the goal, paid period by period, adds up to the distance gained.
  EXPECT_NEAR(r.distance_m, start_distance - goal_distance(fresh->goal(), fresh->com()), 1e-9);
}

TEST(GaitRunner, QuantizeRoundsToEvenlySpacedLevels) {
  EXPECT_DOUBLE_EQ(quantize(0.3, 0.8, 5), 0.4);
  EXPECT_DOUBLE_EQ(quantize(0.1, 0.8, 5), 0.0);
  EXPECT_DOUBLE_EQ(quantize(-0.79, 0.8, 5), -0.8);
  EXPECT_DOUBLE_EQ(quantize(2.0, 0.8, 5), 0.8);
  EXPECT_DOUBLE_EQ(quantize(0.3, 0.8, 0), 0.3);  // off
  EXPECT_DOUBLE_EQ(quantize(0.3, 0.0, 5), 0.3);  // no amplitude to quantize in
}

// The learner's wiring: a head cycling through 5 levels in +/-0.8 rad over 6 control periods, each joint copying
// its predecessor one period late, is the quantized serpenoid with f = 1/(6 x 0.1 s), beta = 2 pi / 6.
TEST(GaitRunner, QuantizedDelayedWaveMovesTheSnakeWell) {
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  gait.values[1] = 1.0 / 0.6;
  gait.values[2] = 2.0 * std::numbers::pi / 6.0;
  GaitRunOptions options;
  options.seconds = 10.0;
  options.warmup = 2.0;
  options.levels = 5;
  const GaitRunResult r = run_gait(*plant, gait, options);
  EXPECT_GE(r.measured_speed_mps, 0.4);
  // Joint i's target is joint i-1's one period earlier, on the levels.
  const double t = 3.0;
  for (int j = 1; j < 5; ++j) {
    EXPECT_NEAR(quantize(gait.target(j, t).h, 0.8, 5), quantize(gait.target(j - 1, t - 0.1).h, 0.8, 5), 1e-9);
  }
}

}  // namespace
}  // namespace vertebra::sim
