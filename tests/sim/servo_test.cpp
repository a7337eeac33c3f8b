// The servo: the control law, and a joint of the simulated snake reaching a step target within a stated
// tolerance and time, no faster than the speed limit allows; the torque limit; a limp joint.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_host/plant.hpp"
#include "sim_host/servo.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

TEST(ServoLaw, ProportionalThenSpeedLimited) {
  const ServoConfig servo{10.0, 6.0, 1.0};
  EXPECT_DOUBLE_EQ(servo_command(servo, 0.3, 0.25, false).velocity, 0.5);
  EXPECT_DOUBLE_EQ(servo_command(servo, 0.25, 0.3, false).velocity, -0.5);
  EXPECT_DOUBLE_EQ(servo_command(servo, 1.0, 0.0, false).velocity, 6.0);
  EXPECT_DOUBLE_EQ(servo_command(servo, -1.0, 0.0, false).velocity, -6.0);
  EXPECT_DOUBLE_EQ(servo_command(servo, 1.0, 0.0, false).max_torque, 1.0);
  const MotorCommand off = servo_command(servo, 1.0, 0.0, true);
  EXPECT_DOUBLE_EQ(off.velocity, 0.0);
  EXPECT_DOUBLE_EQ(off.max_torque, 0.0);
  EXPECT_DOUBLE_EQ(clamp_target(2.0, 1.2), 1.2);
  EXPECT_DOUBLE_EQ(clamp_target(-2.0, 1.2), -1.2);
}

// The head joint: it turns the head segment, a load the 1 N m servo carries easily. (A middle joint drags half
// the body across the ground, 0.9 N m at mu 1.0, and is torque-limited: slower, as a real servo would be.)
constexpr int kJoint = 0;

// Advances whole physics steps until `seconds` and returns the head joint's angles.
JointAngles after(Plant& plant, double seconds) {
  while (plant.time() < seconds - 1e-9) plant.advance(plant.step_size());
  return plant.angles(kJoint);
}

// Stated: a 0.6 rad step of a horizontal joint settles within 0.03 rad in 0.5 s. A first-order servo with gain
// 10/s needs ln(0.6/0.03)/10 = 0.30 s unloaded; the head's inertia and ground friction take part of the rest.
TEST(ServoOnSnake, HorizontalStepSettlesWithinTolerance) {
  auto plant = Plant::create(test::shipped("snake6"), 3);
  ASSERT_TRUE(plant.ok());
  plant->set_targets(kJoint, 0.6, 0.0);
  EXPECT_GT(std::abs(0.6 - after(*plant, 0.1).h), 0.03);  // not instantaneous
  EXPECT_NEAR(after(*plant, 0.5).h, 0.6, 0.03);
  EXPECT_NEAR(after(*plant, 1.0).h, 0.6, 0.01);
}

TEST(ServoOnSnake, VerticalStepSettlesWithinTolerance) {
  auto plant = Plant::create(test::shipped("snake6"), 3);
  ASSERT_TRUE(plant.ok());
  plant->set_targets(kJoint, 0.0, 0.3);
  EXPECT_NEAR(after(*plant, 0.5).v, 0.3, 0.03);
}

TEST(ServoOnSnake, SpeedLimitBoundsTheRate) {
  auto plant = Plant::create(test::shipped("snake6"), 3);
  ASSERT_TRUE(plant.ok());
  plant->set_targets(kJoint, 1.0, 0.0);
  // At most max_speed (6 rad/s) x 0.05 s, plus the joint's own softness.
  EXPECT_LT(after(*plant, 0.05).h, 6.0 * 0.05 + 0.02);
  EXPECT_GT(after(*plant, 0.05).h, 0.1);
}

TEST(ServoOnSnake, TorqueLimitIsRespected) {
  RobotConfig config = test::shipped("snake6");
  config.servo.max_torque = 0.02;  // N m: lifting the head takes 0.2 kg x g x 0.05 m = 0.1 N m
  auto plant = Plant::create(config, 3);
  ASSERT_TRUE(plant.ok());
  plant->set_targets(kJoint, 0.0, 0.8);
  EXPECT_LT(std::abs(after(*plant, 1.0).v), 0.1);
}

TEST(ServoOnSnake, LimpJointDoesNotFollowItsTarget) {
  auto plant = Plant::create(test::shipped("snake6"), 3);
  ASSERT_TRUE(plant.ok());
  plant->set_limp(kJoint, true);
  EXPECT_TRUE(plant->limp(kJoint));
  plant->set_targets(kJoint, 0.8, 0.0);
  EXPECT_LT(std::abs(after(*plant, 1.0).h), 0.1);
  plant->set_limp(kJoint, false);
  EXPECT_NEAR(after(*plant, 2.0).h, 0.8, 0.03);
}

}  // namespace
}  // namespace vertebra::sim
