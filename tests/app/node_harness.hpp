// One module node on an in-process bus, as the app tests drive it: the test plays the plant (SYNC, SENSOR,
// REWARD) and the other modules (their SAMPLEs) from one endpoint and reads back everything the node and its
// simulated joint put on the bus (MOTOR, SAMPLE, STATUS, service responses), decoded.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "firmware/app/module_node.hpp"
#include "hal/host/clocks.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/host/memory_storage.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "protocol/codec.hpp"

namespace vertebra::app::test {

using Port = hal::InProcessPort;

// The simulated joint, with a hook the test may set to run just before the node's next read: frames the test
// sends from it reach the bus between the node draining its port and reading its joint, as they can on a host
// where the joint has its own socket.
class Joint {
 public:
  Joint(Port& port, std::uint8_t module) : io_(port, module) {}
  hal::JointReading read() {
    if (before_next_read_) {
      const std::function<void()> hook = std::move(before_next_read_);
      before_next_read_ = nullptr;
      hook();
    }
    return io_.read();
  }
  hal::JointStatus set_targets(const hal::JointTargets& targets, std::uint32_t cycle) {
    return io_.set_targets(targets, cycle);
  }
  void before_next_read(std::function<void()> hook) { before_next_read_ = std::move(hook); }

 private:
  hal::SimulatedJointIo<Port> io_;
  std::function<void()> before_next_read_;
};
static_assert(hal::JointIo<Joint>);

using Node = ModuleNode<Port, Joint, hal::ManualClock, hal::MemoryStorage>;
using Levels = std::array<std::uint8_t, protocol::kMaxInputs>;

inline constexpr std::uint8_t kAbsent = protocol::kAbsentLevel;

// The profiles the tests drive, fixed here so that tuning the shipped defaults does not change what the tests
// check: the seed's reward (horizon 1), a 5-joint snake with 5 output levels at +/-0.8 rad (its head's bending
// angle on 9 bins 0.2 rad wide over [-0.9, 0.9] rad), a 6-module multiped with 3 swings at +/-0.5 rad by 2 lifts
// of 0.4 rad. The learner parameters are the shipped ones.
inline RobotProfile test_snake() {
  RobotProfile p = snake_profile(5, 5, 0.8f);
  p.reward_horizon = 1;
  return p;
}
inline RobotProfile test_multiped() {
  RobotProfile p = multiped_profile(6, 3, 0.5f, 2, 0.4f);
  p.reward_horizon = 1;
  return p;
}
inline constexpr Levels kNoInputs = {kAbsent, kAbsent, kAbsent, kAbsent};

// What the node (and its joint) sent since the previous Harness::take(), decoded by type.
struct Sent {
  std::vector<protocol::Motor> motors;
  std::vector<protocol::Sample> samples;
  std::vector<protocol::StatusSummary> summaries;
  std::vector<protocol::StatusFrameErrors> frame_errors;
  std::vector<protocol::StatusLearningErrors> learning_errors;
  std::vector<protocol::StatusIoErrors> io_errors;
  std::vector<protocol::StatusLiveness> liveness;
  std::vector<protocol::StatusRoleAndJoint> role_and_joint;
  std::vector<protocol::StatusLostFrames> lost_frames;
  std::vector<protocol::StatusMendedFrames> mended_frames;
  std::vector<protocol::ServiceResponse> responses;
  std::vector<protocol::CanFrame> other;  // anything that did not decode as one of the above
};

class Harness {
 public:
  // The joint (and the SENSOR filter) are module `joint_module`'s; init() may still give the node another id.
  // `store`, when given, is the node's persistent storage (it must outlive the harness).
  explicit Harness(std::uint8_t joint_module, std::size_t node_queue = 1024, hal::MemoryStorage* store = nullptr)
      : plant_(bus_.attach(8192)),
        joint_(bus_.attach(64), joint_module),
        node_port_(bus_.attach(node_queue)),
        node_(node_port_, joint_, clock_, store) {}
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  Node& node() { return node_; }
  const Node& node() const { return node_; }
  hal::ManualClock& clock() { return clock_; }
  hal::InProcessBus& bus() { return bus_; }
  Port& node_port() { return node_port_; }
  Joint& joint() { return joint_; }

  // init() that must succeed.
  void start(const RobotProfile& profile, std::uint8_t module_id, std::uint64_t seed = 1) {
    ASSERT_EQ(node_.init(profile, module_id, seed), NodeInitError::kOk);
    ASSERT_EQ(node_.state(), protocol::NodeState::kRunning);
  }

  void send_frame(const protocol::CanFrame& frame) {
    EXPECT_EQ(plant_.send(frame), hal::SendStatus::kOk) << "frame id 0x" << std::hex << frame.id;
  }

  template <class Message>
  void send(const Message& message) {
    protocol::CanFrame frame;
    const protocol::CodecResult r = protocol::encode(message, frame);
    ASSERT_TRUE(r.ok()) << "the test built a message that does not encode: " << protocol::to_string(r.status);
    send_frame(frame);
  }

  void sync(std::uint32_t cycle, bool episode_start = false, bool learning = true) {
    send(protocol::Sync{cycle, episode_start, learning});
  }
  void sensor(std::uint8_t module, std::uint32_t cycle, float horizontal, float vertical = 0.0f) {
    send(protocol::Sensor{module, protocol::cycle_low(cycle), protocol::angle_to_raw(horizontal).raw,
                          protocol::angle_to_raw(vertical).raw});
  }
  void reward(std::uint32_t cycle, std::int16_t raw) { send(protocol::Reward{cycle, raw}); }
  void sample(std::uint8_t module, std::uint32_t cycle, std::uint8_t output, const Levels& inputs) {
    protocol::Sample s;
    s.node = module;
    s.cycle = protocol::cycle_low(cycle);
    s.output = output;
    s.inputs = inputs;
    s.no_rule = true;
    send(s);
  }
  void request(const protocol::ServiceRequest& r) { send(r); }

  void poll() { node_.poll(); }
  void advance_us(std::uint64_t us) { clock_.advance_us(us); }

  // Drains the test's endpoint.
  Sent take() {
    Sent sent;
    protocol::CanFrame f;
    while (plant_.receive(f)) {
      const protocol::Classified c = protocol::classify(f.id);
      bool decoded = false;
      switch (c.type) {
        case protocol::MessageType::kMotor: decoded = put(f, sent.motors); break;
        case protocol::MessageType::kSample: decoded = put(f, sent.samples); break;
        case protocol::MessageType::kServiceResponse: decoded = put(f, sent.responses); break;
        case protocol::MessageType::kStatus: {
          protocol::StatusPage page;
          if (!protocol::status_page(f, page).ok()) break;
          switch (page) {
            case protocol::StatusPage::kSummary: decoded = put(f, sent.summaries); break;
            case protocol::StatusPage::kFrameErrors: decoded = put(f, sent.frame_errors); break;
            case protocol::StatusPage::kLearningErrors: decoded = put(f, sent.learning_errors); break;
            case protocol::StatusPage::kIoErrors: decoded = put(f, sent.io_errors); break;
            case protocol::StatusPage::kLiveness: decoded = put(f, sent.liveness); break;
            case protocol::StatusPage::kRoleAndJoint: decoded = put(f, sent.role_and_joint); break;
            case protocol::StatusPage::kLostFrames: decoded = put(f, sent.lost_frames); break;
            case protocol::StatusPage::kMendedFrames: decoded = put(f, sent.mended_frames); break;
          }
          break;
        }
        default: break;
      }
      if (!decoded) sent.other.push_back(f);
    }
    return sent;
  }

  // SYNC(k) and SENSOR(k) of `own` (module `module`), REWARD(k-1) unless k opens an episode, then one poll:
  // the usual start of a cycle when the node needs no other module's SENSOR.
  Sent cycle(std::uint8_t module, std::uint32_t k, float own_h, std::int16_t reward_raw, bool episode_start = false,
             bool learning = true) {
    sync(k, episode_start, learning);
    sensor(module, k, own_h);
    if (!episode_start) reward(k - 1, reward_raw);
    poll();
    return take();
  }

 private:
  template <class Message>
  static bool put(const protocol::CanFrame& f, std::vector<Message>& into) {
    Message m;
    if (!protocol::decode(f, m).ok()) return false;
    into.push_back(m);
    return true;
  }

  hal::InProcessBus bus_;
  hal::ManualClock clock_;
  Port& plant_;
  Joint joint_;
  Port& node_port_;
  Node node_;
};

// The levels a snake neuron's SAMPLE carries (profile snake_profile): followers x1 = the previous neuron's
// delayed output; the head x2 = its own delayed output, x3 = its bending-angle level.
inline Levels snake_follower_levels(std::uint8_t x1) { return {x1, kAbsent, kAbsent, kAbsent}; }
inline Levels snake_head_levels(std::uint8_t x2, std::uint8_t x3) { return {kAbsent, x2, x3, kAbsent}; }

// A few hundred cycles of a 5-joint snake (test_snake(), the node is module 2) in which copying the previous
// joint's output pays: the node's learner ends with laws, common and specific. Seeded: always the same run.
inline void learn_snake_copying(Harness& h, std::uint32_t cycles) {
  constexpr std::uint8_t kModule = 2;
  std::mt19937 rng(4242);
  std::array<std::uint8_t, 5> outputs{};
  std::array<std::uint8_t, 5> previous{};
  std::int16_t reward = 0;
  for (std::uint32_t k = 0; k < cycles; ++k) {
    const Sent s = h.cycle(kModule, k, 0.0f, reward, k == 0);
    ASSERT_EQ(s.samples.size(), 1u);
    outputs[1] = s.samples[0].output;
    int r = 0;
    for (std::uint8_t j = 0; j < 5; ++j) {
      if (j == 1) {
        if (k > 0 && outputs[1] == previous[0]) r += 1500;
        continue;
      }
      const bool copy = j > 0 && k > 0 && rng() % 2 == 0;
      outputs[j] = copy ? previous[j - 1] : static_cast<std::uint8_t>(rng() % 5);
      if (copy) r += 1500;
      const std::uint8_t delayed = k == 0 ? kAbsent : previous[j == 0 ? 0 : j - 1];
      const Levels levels = j == 0 ? snake_head_levels(delayed, static_cast<std::uint8_t>(rng() % 9))
                                   : snake_follower_levels(delayed);
      h.sample(static_cast<std::uint8_t>(j + 1), k, outputs[j], levels);
    }
    reward = static_cast<std::int16_t>(r - 2000 + static_cast<int>(rng() % 400));
    previous = outputs;
  }
}

inline float target_of(const protocol::Motor& m) { return protocol::raw_to_angle<float>(m.horizontal); }

}  // namespace vertebra::app::test
