// SimulatedJointIo: SENSOR frames in, MOTOR frames out, with module j's identifiers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "protocol/codec.hpp"

namespace vertebra::hal {
namespace {

class SimulatedJointTest : public ::testing::Test {
 protected:
  void send_sensor(std::uint8_t module, std::uint16_t cycle, std::int16_t h, std::int16_t v) {
    CanFrame frame;
    ASSERT_TRUE(protocol::encode(protocol::Sensor{module, cycle, h, v}, frame).ok());
    ASSERT_EQ(plant_.send(frame), SendStatus::kOk);
  }

  protocol::Motor receive_motor() {
    CanFrame frame;
    protocol::Motor motor;
    EXPECT_TRUE(plant_.receive(frame));
    EXPECT_TRUE(protocol::decode(frame, motor).ok());
    return motor;
  }

  InProcessBus bus_;
  InProcessPort& plant_ = bus_.attach();
};

TEST_F(SimulatedJointTest, ReadsTheLatestSensorAboutItsModuleOnly) {
  auto joint = attach_simulated_joint(bus_, 3);
  JointReading r = joint.read();
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.fresh);

  send_sensor(2, 10, 1000, 1000);   // another module: filtered out
  send_sensor(3, 10, 12000, -500);
  send_sensor(3, 11, -31416, 250);  // the latest wins
  send_sensor(4, 11, 7, 7);
  r = joint.read();
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.fresh);
  EXPECT_EQ(r.cycle, 11);
  EXPECT_FLOAT_EQ(r.horizontal, -3.1416f);
  EXPECT_FLOAT_EQ(r.vertical, 0.025f);
  EXPECT_EQ(joint.counters().sensor_frames, 2u);

  r = joint.read();  // nothing new: same values, not fresh
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.fresh);
  EXPECT_EQ(r.cycle, 11);
  EXPECT_FLOAT_EQ(r.horizontal, -3.1416f);
}

TEST_F(SimulatedJointTest, MalformedSensorFramesAreCountedNotUsed) {
  auto joint = attach_simulated_joint(bus_, 5);
  CanFrame bad;
  bad.id = protocol::make_id(protocol::MessageType::kSensor, 5);
  bad.length = 4;  // SENSOR has 6 bytes
  plant_.send(bad);
  bad.length = 6;
  bad.data[3] = 0x7F;  // horizontal 0x7F00 > 31416
  plant_.send(bad);
  const JointReading r = joint.read();
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.fresh);
  EXPECT_EQ(joint.counters().malformed_frames, 2u);
}

TEST_F(SimulatedJointTest, TargetsBecomeMotorFramesWithTheModulesId) {
  auto joint = attach_simulated_joint(bus_, 6);
  EXPECT_EQ(joint.set_targets({0.8f, -0.25f}, 0x12345), JointStatus::kOk);
  const protocol::Motor motor = receive_motor();
  EXPECT_EQ(motor.node, 6);
  EXPECT_EQ(motor.cycle, 0x2345);
  EXPECT_EQ(motor.horizontal, 8000);
  EXPECT_EQ(motor.vertical, -2500);
  EXPECT_FALSE(motor.limp);
  EXPECT_EQ(joint.counters().motor_frames, 1u);
}

TEST_F(SimulatedJointTest, OutOfRangeTargetsAreClampedAndReported) {
  auto joint = attach_simulated_joint(bus_, 1);
  EXPECT_EQ(joint.set_targets({4.0f, -0.1f}, 1), JointStatus::kSaturated);
  const protocol::Motor motor = receive_motor();
  EXPECT_EQ(motor.horizontal, protocol::kMaxAngleRaw);
  EXPECT_EQ(motor.vertical, -1000);
  EXPECT_EQ(joint.counters().saturations, 1u);

  EXPECT_EQ(joint.set_targets({std::numeric_limits<float>::quiet_NaN(), 0.0f}, 2), JointStatus::kInvalid);
  CanFrame none;
  EXPECT_FALSE(plant_.receive(none));  // nothing sent for NaN
  EXPECT_EQ(joint.counters().invalid_targets, 1u);
}

TEST_F(SimulatedJointTest, LimpSendsAMotorFrameWithTheLimpFlag) {
  auto joint = attach_simulated_joint(bus_, 2);
  EXPECT_EQ(joint.limp(77), JointStatus::kOk);
  const protocol::Motor motor = receive_motor();
  EXPECT_TRUE(motor.limp);
  EXPECT_EQ(motor.node, 2);
  EXPECT_EQ(motor.cycle, 77);
}

TEST_F(SimulatedJointTest, SendFailuresAreReported) {
  InProcessPort& port = bus_.attach(4);
  SimulatedJointIo<InProcessPort> joint(port, 4);
  port.set_connected(false);
  EXPECT_EQ(joint.set_targets({0.1f, 0.1f}, 1), JointStatus::kSendFailed);
  EXPECT_EQ(joint.limp(1), JointStatus::kSendFailed);
  EXPECT_EQ(joint.counters().send_failures, 2u);
}

TEST_F(SimulatedJointTest, RejectsModuleIdsOutsideTheMessageSet) {
  const std::size_t endpoints = bus_.endpoint_count();
  EXPECT_THROW(attach_simulated_joint(bus_, 0), std::invalid_argument);
  EXPECT_THROW(attach_simulated_joint(bus_, protocol::kPlantNodeId), std::invalid_argument);
  EXPECT_EQ(bus_.endpoint_count(), endpoints);  // nothing attached for a refused id
  InProcessPort& port = bus_.attach();
  EXPECT_THROW((SimulatedJointIo<InProcessPort>(port, protocol::kMaxModuleId + 1)), std::invalid_argument);
}

TEST_F(SimulatedJointTest, TheAppsPortDoesNotSeeItsJointsTraffic) {
  // Module 3's app has its own endpoint that listens to SAMPLEs; its joint's MOTOR frames do not reach it.
  InProcessPort& app = bus_.attach();
  const CanFilter samples{protocol::type_filter_id(protocol::MessageType::kSample), protocol::kFunctionMask};
  ASSERT_TRUE(app.set_filters(&samples, 1));
  auto joint = attach_simulated_joint(bus_, 3);
  joint.set_targets({0.0f, 0.0f}, 1);
  send_sensor(3, 1, 0, 0);
  EXPECT_EQ(app.pending(), 0u);
  EXPECT_TRUE(joint.read().fresh);
}

}  // namespace
}  // namespace vertebra::hal
