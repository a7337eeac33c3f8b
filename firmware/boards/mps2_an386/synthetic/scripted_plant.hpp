// A scripted plant for one module node: it plays the plant and the other modules of a 5-joint snake through the
// node's CAN port, so that an image can run app::ModuleNode on a board without a CAN controller or a simulator
// (the node image, and the node tests of tests/target). Freestanding, no heap.
//
// The node is module 2 of the 5-joint snake with the levels alphabet (snake_profile(5)), the node's tuned learner
// and reward horizon 3.
// Each cycle k the script:
//   - sets the joint's reading for cycle k (a real module's encoder; here a fixed pattern), sends SYNC(k) and, from
//     k = 1 on, REWARD(k-1); then the caller polls the node, which decides and sends its SAMPLE(k) and STATUS;
//   - reads what the node sent, and sends the four peers' SAMPLE(k): the head random, each follower copying its
//     feeder's previous output half the time, and random otherwise;
//   - rewards cycle k with 1500 raw units (0.15 m/s) for every follower that copied, the node included, minus
//     2000, plus noise uniform in [0, 400).
// So the laws to find are the common copy rules "(x1=a) & (y=a)".
#pragma once

#include <array>
#include <cstdint>

#include "firmware/app/robot_profile.hpp"
#include "firmware/core/rng.hpp"
#include "hal/joint_io.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/service.hpp"
#include "protocol/units.hpp"

namespace vertebra::board::synthetic {

// The module's joint as the script sets it: the encoder reading of the current cycle, and the targets the node
// commands (a real module's servo driver).
struct ScriptedJoint {
  hal::JointReading reading{};
  hal::JointTargets last_targets{};
  std::uint32_t commands = 0;
  hal::JointReading read() {
    hal::JointReading r = reading;
    reading.fresh = false;
    return r;
  }
  hal::JointStatus set_targets(const hal::JointTargets& targets, std::uint32_t) {
    last_targets = targets;
    ++commands;
    return hal::JointStatus::kOk;
  }
};

struct ScriptedClock {
  std::uint64_t us = 0;
  std::uint64_t now_us() const { return us; }
};

inline constexpr std::uint8_t kNodeModule = 2;
inline constexpr std::uint8_t kSnakeJoints = 5;
inline constexpr std::uint64_t kNodeSeed = 0x6E6F6465ull;  // "node"
inline constexpr std::uint32_t kNodeCycles = 600;

inline app::RobotProfile node_profile() {
  app::RobotProfile p = app::snake_profile(kSnakeJoints);
  p.learner = app::tuned_learner();
  return p;
}

struct NodeOutcome {
  std::uint32_t cycles = 0;
  std::uint32_t joint_commands = 0;  // one per decided cycle
  std::uint32_t own_samples = 0;     // the node's SAMPLE frames
  std::uint32_t status_frames = 0;
  std::uint32_t other_frames = 0;    // anything else the node sent (none expected)
  std::uint32_t decode_failures = 0;
  std::uint32_t copies = 0;          // cycles in which the node's output copied its feeder's previous one
  std::uint32_t copies_last_quarter = 0;
  bool init_ok = false;
};

namespace node_detail {

template <class Port, class Message>
inline void deliver(Port& port, const Message& m) {
  protocol::CanFrame f;
  if (protocol::encode(m, f).ok()) port.deliver(f);
}

}  // namespace node_detail

// The script, one cycle at a time: begin_cycle() sets the joint's reading and sends SYNC(k) and REWARD(k-1);
// the caller polls the node (so that it can time poll() alone); end_cycle() reads what the node sent and sends
// the peers' SAMPLE(k).
class ScriptedPlant {
 public:
  explicit ScriptedPlant(std::uint32_t planned_cycles) : planned_(planned_cycles) {}

  // `Rig` holds the node's port (a LoopbackCanPort: deliver/take_sent), joint, clock and node.
  template <class Rig>
  void begin_cycle(Rig& rig) {
    using node_detail::deliver;
    rig.clock.us = static_cast<std::uint64_t>(k_) * 100000u;
    rig.joint.reading = hal::JointReading{0.1f * static_cast<float>(k_ % 7u) - 0.3f, 0.0f, protocol::cycle_low(k_),
                                          true, true};
    deliver(rig.port, protocol::Sync{k_, k_ == 0, true});
    if (k_ > 0) deliver(rig.port, protocol::Reward{k_ - 1, reward_});
  }

  template <class Rig>
  void end_cycle(Rig& rig) {
    protocol::CanFrame f;
    bool own = false;
    while (rig.port.take_sent(f)) {
      const protocol::Classified c = protocol::classify(f.id);
      if (c.type == protocol::MessageType::kSample) {
        protocol::Sample s;
        if (!protocol::decode(f, s).ok()) {
          ++out_.decode_failures;
          continue;
        }
        outputs_[kNodeModule - 1] = s.output;
        own = true;
        ++out_.own_samples;
      } else if (c.type == protocol::MessageType::kStatus) {
        ++out_.status_frames;
      } else {
        ++out_.other_frames;
      }
    }
    const std::uint8_t levels = rig.node.profile().outputs;
    int r = 0;
    for (std::uint8_t j = 0; j < kSnakeJoints; ++j) {
      if (j == kNodeModule - 1) {
        if (own && k_ > 0 && outputs_[j] == previous_[j - 1]) {
          r += 1500;
          ++out_.copies;
          if (k_ >= planned_ - planned_ / 4) ++out_.copies_last_quarter;
        }
        continue;
      }
      const bool copy = j > 0 && k_ > 0 && rng_.below(2) == 0;
      outputs_[j] = copy ? previous_[j - 1] : static_cast<std::uint8_t>(rng_.below(levels));
      if (copy) r += 1500;
      protocol::Sample s;
      s.node = static_cast<std::uint8_t>(j + 1);
      s.cycle = protocol::cycle_low(k_);
      s.output = outputs_[j];
      s.no_rule = true;
      const std::uint8_t delayed = k_ == 0 ? protocol::kAbsentLevel : previous_[j == 0 ? 0 : j - 1];
      if (j == 0) {
        s.inputs = {protocol::kAbsentLevel, delayed, static_cast<std::uint8_t>(rng_.below(5)), protocol::kAbsentLevel};
      } else {
        s.inputs = {delayed, protocol::kAbsentLevel, protocol::kAbsentLevel, protocol::kAbsentLevel};
      }
      node_detail::deliver(rig.port, s);
    }
    reward_ = static_cast<std::int16_t>(r - 2000 + static_cast<int>(rng_.below(400)));
    previous_ = outputs_;
    ++out_.cycles;
    ++k_;
    out_.joint_commands = rig.joint.commands;
  }

  const NodeOutcome& outcome() const { return out_; }

  // A service request to the node between cycles, as a service tool sends it, and the node's answer
  // (kMalformedRequest when none came or it did not decode).
  template <class Rig>
  static protocol::ServiceResponse ask(Rig& rig, const protocol::ServiceRequest& request) {
    protocol::ServiceResponse response;
    response.status = protocol::ServiceError::kMalformedRequest;
    protocol::CanFrame f;
    if (!protocol::encode(request, f).ok() || !rig.port.deliver(f)) return response;
    rig.node.poll();
    while (rig.port.take_sent(f)) {
      if (protocol::classify(f.id).type != protocol::MessageType::kServiceResponse) continue;
      if (!protocol::decode(f, response).ok()) response.status = protocol::ServiceError::kMalformedRequest;
    }
    return response;
  }

 private:
  std::uint32_t planned_;
  std::uint32_t k_ = 0;
  core::Rng rng_{kNodeSeed + 1u};
  std::array<std::uint8_t, kSnakeJoints> previous_{};
  std::array<std::uint8_t, kSnakeJoints> outputs_{};
  std::int16_t reward_ = 0;
  NodeOutcome out_{};
};

}  // namespace vertebra::board::synthetic
