// SerialCanBus: a CAN bus over an SLCAN serial line, with local endpoints that hear each other as sockets on one
// SocketCAN interface do; and BusJointIo (the joint as a servo board on the bus) over it. The serial line here
// is a pair of strings: what the host wrote to the module, what the module wrote back.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "hal/bus_joint_io.hpp"
#include "hal/serial_can_bus.hpp"
#include "protocol/codec.hpp"
#include "protocol/slcan.hpp"

namespace vertebra::hal {
namespace {

struct StringSerial {
  std::string in;       // bytes the host sent, not yet read
  std::size_t read_at = 0;
  std::string out;      // bytes the module wrote
  bool refuse_writes = false;

  bool read_byte(std::uint8_t& byte) {
    if (read_at == in.size()) return false;
    byte = static_cast<std::uint8_t>(in[read_at++]);
    return true;
  }
  bool write(const char* data, std::size_t size) {
    if (refuse_writes) return false;
    out.append(data, size);
    return true;
  }
};
static_assert(SerialLine<StringSerial>);

using Bus = SerialCanBus<StringSerial, 2, 4>;
static_assert(CanPort<Bus::Port>);

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  for (std::uint8_t b : bytes) f.data[f.length++] = b;
  return f;
}

std::string line(const CanFrame& f) {
  char text[protocol::slcan::kMaxStandardLineBytes];
  const std::size_t n = protocol::slcan::encode(f, text, sizeof text);
  return std::string(text, n);
}

class SerialCanBusTest : public ::testing::Test {
 protected:
  // What slcand sends when it attaches the line (-c -s8 -o).
  void open_channel() {
    serial_.in += "C\rS8\rO\r";
    bus_.pump();
    ASSERT_TRUE(bus_.open());
    ASSERT_EQ(serial_.out, "\r\r\r");
    serial_.out.clear();
  }

  StringSerial serial_;
  Bus bus_{serial_};
};

TEST_F(SerialCanBusTest, TheOpenSequenceOfSlcandIsAnsweredOkAndOpensTheChannel) {
  EXPECT_FALSE(bus_.open());
  open_channel();
  EXPECT_EQ(bus_.counters().commands, 3u);
  serial_.in += "C\r";
  bus_.pump();
  EXPECT_FALSE(bus_.open());
  EXPECT_EQ(serial_.out, "\r");
}

TEST_F(SerialCanBusTest, AClosedChannelCarriesNothingAndSaysSo) {
  serial_.in += line(frame(0x123, {1, 2}));
  CanFrame got;
  EXPECT_FALSE(bus_.port(0).receive(got));
  EXPECT_EQ(serial_.out, "\a");  // a frame line while closed: refused
  EXPECT_EQ(bus_.port(1).send(frame(0x124, {})), SendStatus::kBusOff);
  EXPECT_EQ(bus_.port(1).counters().send_dropped, 1u);
  EXPECT_EQ(bus_.counters().closed_drops, 2u);
  EXPECT_EQ(serial_.out, "\a");  // nothing went out
}

TEST_F(SerialCanBusTest, AFrameFromTheLineReachesEveryEndpointWhoseFiltersAcceptIt) {
  open_channel();
  const CanFilter only_0x200{0x200, 0x7FF};
  ASSERT_TRUE(bus_.port(1).set_filters(&only_0x200, 1));
  serial_.in += line(frame(0x123, {0xDE, 0xAD})) + line(frame(0x200, {7}));
  CanFrame got;
  ASSERT_TRUE(bus_.port(0).receive(got));
  EXPECT_EQ(got.id, 0x123u);
  EXPECT_EQ(got.length, 2u);
  EXPECT_EQ(got.data[1], 0xADu);
  ASSERT_TRUE(bus_.port(0).receive(got));
  EXPECT_EQ(got.id, 0x200u);
  EXPECT_FALSE(bus_.port(0).receive(got));
  ASSERT_TRUE(bus_.port(1).receive(got));
  EXPECT_EQ(got.id, 0x200u);
  EXPECT_FALSE(bus_.port(1).receive(got));
  EXPECT_EQ(bus_.counters().frames_in, 2u);
  EXPECT_EQ(serial_.out, "");  // frames get no reply
}

TEST_F(SerialCanBusTest, ASentFrameGoesOutAsTheKernelWritesItAndToTheOtherEndpointOnly) {
  open_channel();
  ASSERT_EQ(bus_.port(0).send(frame(0x301, {0x0A, 0xB0})), SendStatus::kOk);
  EXPECT_EQ(serial_.out, "t30120AB0\r");
  CanFrame got;
  EXPECT_FALSE(bus_.port(0).receive(got));  // a socket never hears its own frames
  ASSERT_TRUE(bus_.port(1).receive(got));   // the other one does (SocketCAN's local loopback)
  EXPECT_EQ(got.id, 0x301u);
  EXPECT_EQ(bus_.port(0).counters().sent, 1u);
  EXPECT_EQ(bus_.counters().bytes_out, 3u + 10u);  // the three replies to the open sequence, then the line
}

TEST_F(SerialCanBusTest, AFullQueueHoldsTheLineBackInsteadOfLosingFrames) {
  open_channel();
  for (std::uint32_t id = 1; id <= 10; ++id) serial_.in += line(frame(id, {static_cast<std::uint8_t>(id)}));
  // Endpoint 1 reads nothing: its queue (4) fills, and the bus stops taking bytes until it has read.
  CanFrame got;
  for (std::uint32_t id = 1; id <= 4; ++id) {
    ASSERT_TRUE(bus_.port(0).receive(got));
    EXPECT_EQ(got.id, id);
  }
  EXPECT_FALSE(bus_.port(0).receive(got));
  EXPECT_LT(serial_.read_at, serial_.in.size());
  for (std::uint32_t id = 1; id <= 10; ++id) {
    ASSERT_TRUE(bus_.port(1).receive(got));
    EXPECT_EQ(got.id, id);
    if (id >= 4) {
      // Endpoint 0 catches up as the line moves again.
      while (bus_.port(0).queued() > 0) ASSERT_TRUE(bus_.port(0).receive(got));
    }
  }
  EXPECT_EQ(bus_.port(0).counters().receive_overruns, 0u);
  EXPECT_EQ(bus_.port(1).counters().receive_overruns, 0u);
  EXPECT_EQ(bus_.port(0).counters().received, 10u);
  EXPECT_EQ(bus_.port(1).counters().received, 10u);
}

TEST_F(SerialCanBusTest, UnusableLinesAreRefusedCountedAndDropped) {
  open_channel();
  serial_.in += "t12\r";              // too short for its DLC
  serial_.in += "T123456781FF\r";     // an extended frame: not this bus
  serial_.in += "r1230\r";            // a remote frame
  serial_.in += "tXYZ0\r";            // bad hex
  serial_.in += "S6\r";               // a bit rate change while open: refused
  serial_.in += "V\r";                // a version query: not offered
  serial_.in += line(frame(0x10, {1}));
  CanFrame got;
  ASSERT_TRUE(bus_.port(0).receive(got));
  EXPECT_EQ(got.id, 0x10u);
  EXPECT_EQ(serial_.out, "\a\a\a\a\a\a");
  EXPECT_EQ(bus_.counters().unusable_lines, 4u);
  EXPECT_EQ(bus_.counters().refused_commands, 2u);
  EXPECT_EQ(bus_.port(0).counters().bus_errors, 4u);
  EXPECT_EQ(bus_.port(1).counters().bus_errors, 4u);
}

TEST_F(SerialCanBusTest, AWriteTheLineRefusesIsCountedAsNotSent) {
  open_channel();
  serial_.refuse_writes = true;
  EXPECT_EQ(bus_.port(0).send(frame(0x55, {})), SendStatus::kQueueFull);
  EXPECT_EQ(bus_.counters().write_failures, 1u);
  EXPECT_EQ(bus_.port(0).counters().send_dropped, 1u);
  CanFrame got;
  EXPECT_FALSE(bus_.port(1).receive(got));  // what did not reach the line reached nobody
  CanFrame bad = frame(0x800, {});
  EXPECT_EQ(bus_.port(0).send(bad), SendStatus::kInvalid);
}

TEST_F(SerialCanBusTest, TooManyFiltersAreRefusedAndTheOldOnesStay) {
  const CanFilter five[5] = {{1, 0x7FF}, {2, 0x7FF}, {3, 0x7FF}, {4, 0x7FF}, {5, 0x7FF}};
  ASSERT_TRUE(bus_.port(0).set_filters(five, 1));
  EXPECT_FALSE(bus_.port(0).set_filters(five, 5));
  open_channel();
  serial_.in += line(frame(2, {})) + line(frame(1, {}));
  CanFrame got;
  ASSERT_TRUE(bus_.port(0).receive(got));
  EXPECT_EQ(got.id, 1u);
}

TEST_F(SerialCanBusTest, AJointOnTheBusReadsItsSensorAndSendsItsMotorOverTheLine) {
  open_channel();
  BusJointIo<Bus::Port> joint(bus_.port(1), 3);
  ASSERT_TRUE(joint.attach());
  CanFrame sensor_frame;
  ASSERT_TRUE(protocol::encode(protocol::Sensor{3, 42, 1000, -500}, sensor_frame).ok());
  CanFrame other;
  ASSERT_TRUE(protocol::encode(protocol::Sensor{2, 42, 7, 7}, other).ok());
  serial_.in += line(other) + line(sensor_frame);
  const JointReading r = joint.read();
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.fresh);
  EXPECT_NEAR(r.horizontal, 0.1f, 1e-6f);
  EXPECT_NEAR(r.vertical, -0.05f, 1e-6f);
  EXPECT_EQ(r.cycle, 42u);
  EXPECT_EQ(joint.counters().sensor_frames, 1u);

  EXPECT_EQ(joint.set_targets({0.2f, 0.0f}, 43), JointStatus::kOk);
  protocol::Motor expected{3, 43, 2000, 0, false};
  CanFrame motor;
  ASSERT_TRUE(protocol::encode(expected, motor).ok());
  EXPECT_EQ(serial_.out, line(motor));
  // The node's own endpoint hears its joint's MOTOR, as its socket would.
  CanFrame got;
  bool heard_motor = false;
  while (bus_.port(0).receive(got)) heard_motor = heard_motor || got.id == motor.id;
  EXPECT_TRUE(heard_motor);

  BusJointIo<Bus::Port> bad(bus_.port(1), 0);
  EXPECT_FALSE(bad.attach());
}

}  // namespace
}  // namespace vertebra::hal
