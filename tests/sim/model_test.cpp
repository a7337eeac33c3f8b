// Model construction: counts of bodies and joints, dimensions, masses, the resting pose, the angle conventions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

// `v` (world) expressed in the frame of a body with orientation q.
Vec3 to_body(const Quat& q, Vec3 v) {
  // Rotation by the conjugate quaternion: v' = v + 2 w (u x v)' ... written out as the rotation matrix's transpose.
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  return {r[0][0] * v.x + r[1][0] * v.y + r[2][0] * v.z, r[0][1] * v.x + r[1][1] * v.y + r[2][1] * v.z,
          r[0][2] * v.x + r[1][2] * v.y + r[2][2] * v.z};
}

// Position of body b relative to body a, in a's frame.
Vec3 relative(const Plant& plant, int a, int b) {
  const Pose pa = plant.body_pose(a);
  return to_body(pa.orientation, plant.body_pose(b).position - pa.position);
}

Plant make(const RobotConfig& config) {
  auto plant = Plant::create(config, 7);
  EXPECT_TRUE(plant.ok()) << (plant.ok() ? "" : plant.error().message);
  return std::move(plant).value();
}

void hold(Plant& plant, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds / plant.config().control.period); ++k) plant.advance();
}

TEST(SnakeModel, SixBoxesFiveUniversalJoints) {
  const RobotConfig config = test::shipped("snake6");
  const Plant plant = make(config);
  EXPECT_EQ(plant.body_count(), 6);
  EXPECT_EQ(plant.joint_count(), 5);
  EXPECT_EQ(plant.actuator_count(), 5);
  ASSERT_EQ(plant.shapes().size(), 6u);
  for (const BoxShape& shape : plant.shapes()) {
    EXPECT_DOUBLE_EQ(shape.size.x, 0.10);
    EXPECT_DOUBLE_EQ(shape.size.y, 0.05);
    EXPECT_DOUBLE_EQ(shape.size.z, 0.04);
  }
  for (int i = 0; i < plant.body_count(); ++i) EXPECT_DOUBLE_EQ(plant.body(i).mass, 0.2);
  EXPECT_EQ(plant.body(0).name, "segment1");
  EXPECT_NEAR(plant.total_mass(), 1.2, 1e-12);
  EXPECT_NEAR(plant.body_length(), 6 * 0.10 + 5 * 0.005, 1e-12);
}

TEST(SnakeModel, RestsStraightOnTheGroundAfterSettling) {
  const Plant plant = make(test::shipped("snake6"));
  for (int i = 0; i < plant.body_count(); ++i) {
    const Vec3 p = plant.body_pose(i).position;
    EXPECT_NEAR(p.x, -0.105 * i, 1e-3) << "segment " << i + 1;
    EXPECT_NEAR(p.y, 0.0, 1e-3);
    EXPECT_NEAR(p.z, 0.02, 1e-3);
  }
  EXPECT_NEAR(plant.heading().x, 1.0, 1e-6);
  EXPECT_GE(plant.contact_count(), 6);
  EXPECT_DOUBLE_EQ(plant.time(), 0.0);
}

TEST(SnakeModel, SegmentsOverrideChangesTheCounts) {
  RobotConfig config = test::shipped("snake6");
  config.set_module_count(10);
  const Plant plant = make(config);
  EXPECT_EQ(plant.body_count(), 10);
  EXPECT_EQ(plant.joint_count(), 9);
  EXPECT_NEAR(plant.total_mass(), 2.0, 1e-12);
}

// Without gravity the servos carry no load, so the joints reach their targets and only the conventions are tested.
RobotConfig weightless(const std::string& name) {
  RobotConfig config = test::shipped(name);
  config.world.gravity = 0.0;
  return config;
}

TEST(SnakeModel, PositiveAnglesTurnTheTailSideLeftAndUp) {
  Plant plant = make(weightless("snake6"));
  const double half_pitch = 0.105 / 2.0;  // joint to segment centre
  plant.set_targets(0, 0.5, 0.0);
  hold(plant, 1.0);
  EXPECT_NEAR(plant.angles(0).h, 0.5, 0.01);
  EXPECT_NEAR(relative(plant, 0, 1).y, half_pitch * std::sin(0.5), 0.003);  // segment 2 on segment 1's left

  plant.set_targets(0, 0.0, 0.5);
  hold(plant, 1.0);
  EXPECT_NEAR(plant.angles(0).v, 0.5, 0.01);
  EXPECT_NEAR(relative(plant, 0, 1).z, half_pitch * std::sin(0.5), 0.003);  // segment 2 points up
}

// snake6 with the joints behind the head turned about the long axis (a pitch-yaw module of a modular snake): h
// now bends in the vertical plane and v in the horizontal one.
TEST(ModularModel, AxesRollTurnsTheJointsPlanes) {
  RobotConfig config = weightless("snake6");
  ASSERT_TRUE(config.general());
  config.body.modules.front().count = 1;
  ModuleConfig rolled = config.body.modules.front();
  rolled.count = 5;
  rolled.axes_roll = std::numbers::pi / 2.0;
  config.body.modules.push_back(rolled);
  Plant plant = make(config);
  const double half_pitch = 0.105 / 2.0;
  plant.set_targets(0, 0.5, 0.0);
  hold(plant, 1.0);
  EXPECT_NEAR(plant.angles(0).h, 0.5, 0.01);
  EXPECT_NEAR(relative(plant, 0, 1).z, half_pitch * std::sin(0.5), 0.003);  // segment 2 points up
  EXPECT_NEAR(relative(plant, 0, 1).y, 0.0, 0.003);

  plant.set_targets(0, 0.0, 0.5);
  hold(plant, 1.0);
  EXPECT_NEAR(plant.angles(0).v, 0.5, 0.01);
  EXPECT_NEAR(relative(plant, 0, 1).y, -half_pitch * std::sin(0.5), 0.003);  // segment 2 on segment 1's right
}

// A module's own joint limits and servo apply to its joint (the one to the module before it), the robot's to
// the others.
TEST(ModularModel, AModulesOwnLimitsAndServo) {
  RobotConfig config = test::shipped("snake6");
  config.body.modules.front().count = 3;
  ModuleConfig stiff = config.body.modules.front();
  stiff.count = 1;
  stiff.horizontal_limit = 0.5;
  stiff.servo_max_torque = 3.0;
  config.body.modules.push_back(stiff);  // module 4: its joint is joint 3 (index 2), between modules 3 and 4
  ModuleConfig rest = config.body.modules.front();
  rest.count = 2;
  config.body.modules.push_back(rest);
  Plant plant = make(config);
  plant.set_targets(2, 5.0, -5.0);
  plant.set_targets(1, 5.0, -5.0);
  EXPECT_DOUBLE_EQ(plant.targets(2).h, 0.5);
  EXPECT_DOUBLE_EQ(plant.targets(2).v, -1.2);
  EXPECT_DOUBLE_EQ(plant.targets(1).h, 1.2);
  for (int i = 0; i < plant.actuator_count(); ++i) {
    EXPECT_DOUBLE_EQ(plant.actuator(i).servo.max_torque, plant.actuator(i).command == 2 ? 3.0 : 1.0)
        << plant.actuator(i).name;
  }
  hold(plant, 1.5);
  EXPECT_LE(plant.angles(2).h, 0.5 + 0.02);  // its own stop holds
  EXPECT_GT(plant.angles(1).h, 0.9);
}

TEST(SnakeModel, TargetsAreClampedToTheJointLimits) {
  Plant plant = make(test::shipped("snake6"));
  plant.set_targets(2, 5.0, -5.0);
  EXPECT_DOUBLE_EQ(plant.targets(2).h, 1.2);
  EXPECT_DOUBLE_EQ(plant.targets(2).v, -1.2);
  plant.set_targets(99, 0.3, 0.3);  // ignored
  plant.set_targets(-1, 0.3, 0.3);
  EXPECT_DOUBLE_EQ(plant.targets(99).h, 0.0);
  hold(plant, 1.5);
  EXPECT_LE(plant.angles(2).h, 1.2 + 0.02);  // the stop holds
}

TEST(MultipedModel, TrunkAndTwelveLegs) {
  const RobotConfig config = test::shipped("multiped6");
  const Plant plant = make(config);
  EXPECT_EQ(plant.body_count(), 13);
  EXPECT_EQ(plant.joint_count(), 6);
  EXPECT_EQ(plant.actuator_count(), 12);
  EXPECT_EQ(plant.shapes().size(), 6u + 12u * 2u);
  EXPECT_EQ(plant.body(0).name, "trunk");
  EXPECT_DOUBLE_EQ(plant.body(0).mass, 1.2);
  for (int i = 1; i < plant.body_count(); ++i) EXPECT_DOUBLE_EQ(plant.body(i).mass, 0.05);
  EXPECT_NEAR(plant.total_mass(), 1.8, 1e-12);
  EXPECT_NEAR(plant.body_length(), 0.625, 1e-12);
  // Each module's box, then each leg's thigh and shin.
  EXPECT_DOUBLE_EQ(plant.shapes()[0].size.y, 0.06);
  EXPECT_DOUBLE_EQ(plant.shapes()[6].size.y, 0.05);             // thigh of leg 1L
  EXPECT_DOUBLE_EQ(plant.shapes()[7].size.z, 0.06 + 0.015 / 2);  // shin of leg 1L
  for (int a = 0; a < plant.actuator_count(); ++a) {
    EXPECT_EQ(plant.actuator(a).command, a / 2);
    EXPECT_DOUBLE_EQ(plant.actuator(a).phase, a % 2 == 0 ? 1.0 : -1.0);
  }
}

TEST(MultipedModel, StandsOnItsFeet) {
  const Plant plant = make(test::shipped("multiped6"));
  const Vec3 trunk = plant.body_pose(0).position;
  EXPECT_NEAR(trunk.z, 0.06, 0.005);         // joint axes at shin_length above the ground
  EXPECT_GT(trunk.z - 0.04 / 2.0, 0.03);     // the belly is clear of the ground
  EXPECT_GE(plant.contact_count(), 12);      // every foot touches
  EXPECT_NEAR(plant.heading().x, 1.0, 1e-3);
}

TEST(MultipedModel, PositiveCommandSwingsTheLeftFootForwardAndUpTheRightInCounterphase) {
  Plant plant = make(weightless("multiped6"));
  const Vec3 left_before = relative(plant, 0, 1);
  const Vec3 right_before = relative(plant, 0, 2);
  plant.set_targets(0, 0.4, 0.3);
  hold(plant, 1.0);
  const JointAngles left = plant.actuator_angles(0);
  const JointAngles right = plant.actuator_angles(1);
  EXPECT_NEAR(left.h, 0.4, 0.01);
  EXPECT_NEAR(left.v, 0.3, 0.01);
  EXPECT_NEAR(right.h, -0.4, 0.01);
  EXPECT_NEAR(right.v, -0.3, 0.01);
  EXPECT_NEAR(plant.angles(0).h, left.h, 1e-12);  // joint 0 is module 1's left leg

  const Vec3 left_after = relative(plant, 0, 1);
  const Vec3 right_after = relative(plant, 0, 2);
  EXPECT_GT(left_after.x - left_before.x, 0.01);    // left foot forwards
  EXPECT_GT(left_after.z - left_before.z, 0.005);   // and up
  EXPECT_LT(right_after.x - right_before.x, -0.01); // right foot backwards
  EXPECT_LT(right_after.z - right_before.z, -0.005);// and down
}

TEST(MultipedModel, ModulesOverride) {
  RobotConfig config = test::shipped("multiped6");
  config.set_module_count(3);
  const Plant plant = make(config);
  EXPECT_EQ(plant.body_count(), 7);
  EXPECT_EQ(plant.joint_count(), 3);
  EXPECT_EQ(plant.actuator_count(), 6);
}

TEST(Plant, RejectsAnInvalidConfig) {
  RobotConfig config = test::shipped("snake6");
  config.control.period = 0.0123;
  auto plant = Plant::create(config, 1);
  ASSERT_FALSE(plant.ok());
  EXPECT_NE(plant.error().message.find("control.period"), std::string::npos);
}

}  // namespace
}  // namespace vertebra::sim
