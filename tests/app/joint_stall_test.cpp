// The node's check that its joint follows its targets (firmware/app/joint_stall.hpp).
#include <gtest/gtest.h>

#include "firmware/app/joint_stall.hpp"

namespace vertebra::app::test {
namespace {

hal::JointReading at(float horizontal, float vertical = 0.0f) {
  hal::JointReading r;
  r.horizontal = horizontal;
  r.vertical = vertical;
  r.valid = true;
  return r;
}

TEST(JointStall, AJointThatDoesNotMoveTowardsItsTargetIsStalled) {
  JointStallCheck check;
  EXPECT_FALSE(check.on_decision(10, true, at(0.4f), {1.0f, 0.0f})) << "nothing to compare with yet";
  EXPECT_TRUE(check.on_decision(11, true, at(0.41f), {-1.0f, 0.0f})) << "asked 0.6 rad, moved 0.01";
  EXPECT_TRUE(check.on_decision(12, true, at(0.38f), {1.0f, 0.0f}));
  // Moving, even short of the target, is not a stall.
  EXPECT_FALSE(check.on_decision(13, true, at(0.6f), {0.6f, 0.0f}));
  // A step below kCommand is not checked: a joint at its target stays put.
  EXPECT_FALSE(check.on_decision(14, true, at(0.6f), {0.7f, 0.0f}));
  EXPECT_FALSE(check.on_decision(15, true, at(0.6f), {0.7f, 0.0f}));
}

TEST(JointStall, EitherAxisStalls) {
  JointStallCheck check;
  EXPECT_FALSE(check.on_decision(0, true, at(0.0f, 0.0f), {0.0f, 0.5f}));
  EXPECT_TRUE(check.on_decision(1, true, at(0.0f, 0.02f), {0.0f, -0.5f})) << "the vertical axis did not lift";
  EXPECT_FALSE(check.on_decision(2, true, at(0.0f, -0.3f), {0.0f, 0.0f}));
}

TEST(JointStall, OnlyConsecutiveDecisionsWithTheirOwnReadingsAreCompared) {
  JointStallCheck check;
  EXPECT_FALSE(check.on_decision(0, true, at(0.0f), {1.0f, 0.0f}));
  EXPECT_FALSE(check.on_decision(2, true, at(0.0f), {1.0f, 0.0f})) << "cycle 1 had no decision";
  EXPECT_FALSE(check.on_decision(3, false, at(0.0f), {1.0f, 0.0f})) << "no reading of cycle 3";
  EXPECT_FALSE(check.on_decision(4, true, at(0.0f), {1.0f, 0.0f})) << "cycle 3's reading was not its own";
  EXPECT_TRUE(check.on_decision(5, true, at(0.0f), {1.0f, 0.0f}));
  check.reset();
  EXPECT_FALSE(check.on_decision(6, true, at(0.0f), {1.0f, 0.0f})) << "forgotten at a restart";
  EXPECT_TRUE(check.on_decision(7, true, at(0.0f), {1.0f, 0.0f}));
}

}  // namespace
}  // namespace vertebra::app::test
