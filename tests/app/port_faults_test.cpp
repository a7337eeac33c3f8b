// What the node does when its port or joint misbehaves: frames that are not classic standard frames (which the
// in-process bus cannot carry, so a scripted port delivers them) are unknown; a port that refuses the filters
// fails init; sends the port or the joint refuse are counted once each and reported in the I/O STATUS page.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "node_harness.hpp"

namespace vertebra::app::test {
namespace {

// A CanPort whose received frames, send results and filter answer the test chooses.
struct ScriptedPort {
  std::deque<protocol::CanFrame> inbox;
  std::vector<protocol::CanFrame> sent;
  hal::SendStatus send_status = hal::SendStatus::kOk;
  bool accept_filters = true;
  hal::CanPortCounters c{};

  hal::SendStatus send(const protocol::CanFrame& f) {
    if (send_status != hal::SendStatus::kOk) {
      ++c.send_dropped;
      return send_status;
    }
    ++c.sent;
    sent.push_back(f);
    return hal::SendStatus::kOk;
  }
  bool receive(protocol::CanFrame& out) {
    if (inbox.empty()) return false;
    out = inbox.front();
    inbox.pop_front();
    ++c.received;
    return true;
  }
  bool set_filters(const hal::CanFilter*, std::uint8_t) { return accept_filters; }
  hal::CanPortCounters counters() const { return c; }

  template <class Message>
  void push(const Message& m) {
    protocol::CanFrame f;
    ASSERT_TRUE(protocol::encode(m, f).ok());
    inbox.push_back(f);
  }
};
static_assert(hal::CanPort<ScriptedPort>);

// A joint whose measurement and send result the test chooses.
struct ScriptedJoint {
  hal::JointReading reading{};
  hal::JointStatus status = hal::JointStatus::kOk;
  std::vector<hal::JointTargets> targets;
  hal::JointReading read() { return reading; }
  hal::JointStatus set_targets(const hal::JointTargets& t, std::uint32_t) {
    targets.push_back(t);
    return status;
  }
};
static_assert(hal::JointIo<ScriptedJoint>);

using ScriptedNode = ModuleNode<ScriptedPort, ScriptedJoint, hal::ManualClock>;

struct Scripted {
  ScriptedPort port;
  ScriptedJoint joint;
  hal::ManualClock clock;
  ScriptedNode node{port, joint, clock};

  // SYNC(k) and this module's measurement of cycle k.
  void open(std::uint32_t k, bool episode_start) {
    port.push(protocol::Sync{k, episode_start, true});
    if (!episode_start) port.push(protocol::Reward{k - 1, 0});
    joint.reading = {0.0f, 0.0f, protocol::cycle_low(k), true, true};
    node.poll();
  }
};

TEST(NodePortFaults, APortRefusingTheFiltersFailsInit) {
  Scripted s;
  s.port.accept_filters = false;
  EXPECT_EQ(s.node.init(test_snake(), 2, 1), NodeInitError::kFilters);
  EXPECT_EQ(s.node.state(), protocol::NodeState::kError);
}

TEST(NodePortFaults, FramesBeyondClassicCanAreUnknown) {
  Scripted s;
  ASSERT_EQ(s.node.init(test_snake(), 2, 1), NodeInitError::kOk);
  protocol::CanFrame f;
  ASSERT_TRUE(protocol::encode(protocol::Sync{0, true, true}, f).ok());
  protocol::CanFrame long_id = f;
  long_id.id = 0x800 | f.id;  // an extended identifier's bits on a SYNC
  protocol::CanFrame long_dlc = f;
  long_dlc.length = 9;
  protocol::CanFrame huge = f;
  huge.id = 0x1FFFFFFF;
  s.port.inbox = {long_id, long_dlc, huge};
  s.node.poll();
  EXPECT_EQ(s.node.counters().unknown_frames, 3u);
  EXPECT_EQ(s.node.counters().malformed_frames, 0u);
  EXPECT_FALSE(s.node.has_cycle()) << "a frame beyond classic CAN opened a cycle";
}

TEST(NodePortFaults, RefusedSendsAreCountedOnce) {
  Scripted s;
  RobotProfile profile = test_snake();
  profile.error_page_every = 0;  // summaries only
  ASSERT_EQ(s.node.init(profile, 2, 1), NodeInitError::kOk);
  s.port.send_status = hal::SendStatus::kQueueFull;
  s.open(0, true);
  ASSERT_TRUE(s.node.decided());
  EXPECT_EQ(s.joint.targets.size(), 1u);
  EXPECT_EQ(s.node.counters().send_failures, 2u);  // SAMPLE and STATUS
  s.joint.status = hal::JointStatus::kSendFailed;
  s.open(1, false);
  EXPECT_EQ(s.node.counters().send_failures, 5u);  // MOTOR, SAMPLE and STATUS
  EXPECT_EQ(s.node.counters().decisions, 2u);
  EXPECT_EQ(s.node.counters().encode_failures, 0u);
}

TEST(NodePortFaults, TheIoPageCarriesEachRefusedSendOnce) {
  // On the in-process bus: the node's port is cut off the bus for one cycle (frames already queued stay
  // readable, its own sends are refused), then reconnected; the next I/O page reports what was refused.
  RobotProfile profile = test_snake();
  profile.error_page_every = 1;  // cycle k carries page k % 7; cycle 2 the I/O page
  Harness h(3);
  h.start(profile, 3);
  h.cycle(3, 0, 0.0f, 0, true);
  h.sync(1);
  h.sensor(3, 1, 0.0f);
  h.reward(0, 0);
  h.node_port().set_connected(false);
  h.poll();
  const Sent cut = h.take();
  EXPECT_EQ(cut.motors.size(), 1u) << "the joint has its own way to the servo";
  EXPECT_TRUE(cut.samples.empty());
  const std::uint32_t refused = h.node().counters().send_failures;
  EXPECT_EQ(refused, 3u);  // SAMPLE, STATUS summary, learning errors page
  EXPECT_EQ(h.node_port().counters().send_dropped, refused);
  h.node_port().set_connected(true);
  const Sent s = h.cycle(3, 2, 0.0f, 0);
  ASSERT_EQ(s.io_errors.size(), 1u);
  EXPECT_EQ(s.io_errors[0].send_failures, refused);
}

}  // namespace
}  // namespace vertebra::app::test
