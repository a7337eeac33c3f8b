// The simulator as the bus's plant node, lockstep as PX4's SITL does it. One control cycle k:
//   begin_cycle(k): send SYNC(k), then every module's SENSOR(k) (its joint's measured angles and the goal
//                   bearing), then REWARD(k-1);
//   absorb():       drain the port: MOTOR(k) of each module (its targets), SAMPLE(k) (whether its output was
//                   random) and STATUS (its rule counts, and its counters on the error pages); true once every
//                   live module's MOTOR(k) is in;
//                   all_reported() says whether its SAMPLE(k) and STATUS(k) summary are in too (a runner whose
//                   nodes run concurrently waits for that, so that the next SYNC finds every peer's SAMPLE(k)
//                   already queued at every node and the log's rule counts are those of cycle k);
//   end_cycle():    a live module still silent is treated as failed (logged, its joint left limp, not waited for
//                   again until it speaks); the targets are applied and the physics steps one period.
// The caller decides how long to wait between begin_cycle and end_cycle: the in-process runner polls the nodes
// on a simulated clock, the SocketCAN runner waits on the socket. Both see the same frames, so both write the
// same learning log and the same report (run_report.hpp reads every module's figures from views() and
// heard()). Host code: templated over a hal::CanPort.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "hal/can_port.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/units.hpp"
#include "sim_host/lockstep/plant_faults.hpp"
#include "sim_host/plant.hpp"

namespace vertebra::sim::lockstep {

// What the plant knows about one module after a cycle.
struct ModuleView {
  bool failed = false;
  bool motor_in = false;       // MOTOR of the current cycle received
  bool sample_in = false;      // SAMPLE of the current cycle received
  bool status_in = false;      // STATUS summary of the current cycle received
  bool random_output = false;  // the SAMPLE said the output was random (no law, or exploration)
  bool specific_rule = false;  // the SAMPLE said a specific rule decided
  std::uint8_t output = 0;     // the SAMPLE's output index
  std::uint16_t common_rules = 0;    // from the latest STATUS summary
  std::uint16_t specific_rules = 0;
  protocol::NodeState state = protocol::NodeState::kBooting;
  protocol::Motor motor;       // the latest MOTOR of this cycle
};

// What a module has said about itself on the bus over the whole run, for the run's report: one SAMPLE per
// decision it took, and its latest STATUS error pages (one page every `error_page_every` cycles, in turn).
struct ModuleHeard {
  std::uint32_t samples = 0;         // SAMPLE frames from the module, of any cycle
  std::uint32_t random_samples = 0;  // of which with a random output (no rule, or exploration)
  std::optional<protocol::StatusFrameErrors> frame_errors;
  std::optional<protocol::StatusLearningErrors> learning_errors;
  std::optional<protocol::StatusIoErrors> io_errors;
  std::optional<protocol::StatusLiveness> liveness;
  std::optional<protocol::StatusRoleAndJoint> role_and_joint;
  std::optional<protocol::StatusLostFrames> lost_frames;
  std::optional<protocol::StatusMendedFrames> mended_frames;
};

struct FailureEvent {
  int module = 0;          // module id (1-based)
  std::uint32_t cycle = 0;
  double time = 0.0;       // simulated s
  bool recovered = false;  // false: went silent; true: spoke again
};

struct CycleResult {
  StepResult step;
  std::int16_t reward_raw = 0;  // what REWARD(k) will carry
  int motors = 0;               // MOTOR frames applied this cycle
  int random_outputs = 0;       // modules whose SAMPLE said "random"
  int samples = 0;              // SAMPLE frames of this cycle
};

struct PlantNodeCounters {
  std::uint32_t frames_received = 0;
  std::uint32_t unknown_frames = 0;
  std::uint32_t malformed_frames = 0;
  std::uint32_t late_frames = 0;   // MOTOR or SAMPLE of another cycle
  std::uint32_t send_failures = 0;
};

template <hal::CanPort Port>
class PlantNode {
 public:
  PlantNode(Plant& plant, Port& port) : plant_(plant), port_(port), modules_(plant.joint_count()) {
    views_.resize(static_cast<std::size_t>(modules_));
    heard_.resize(static_cast<std::size_t>(modules_));
    const hal::CanFilter all{0, 0};
    if (!port_.set_filters(&all, 1)) throw std::runtime_error("the plant's CAN port refused its filter");
  }

  int modules() const { return modules_; }
  const std::vector<ModuleView>& views() const { return views_; }
  const std::vector<ModuleHeard>& heard() const { return heard_; }
  const std::vector<FailureEvent>& failures() const { return failures_; }
  const PlantNodeCounters& counters() const { return counters_; }
  std::uint32_t cycle() const { return cycle_; }
  // Faults of the body (plant_faults.hpp: stuck motors, sensor noise); not owned; nullptr (the default): none.
  void set_faults(PlantFaults* faults) { faults_ = faults; }

  void begin_cycle(std::uint32_t k, bool episode_start, bool learning) {
    cycle_ = k;
    for (ModuleView& v : views_) {
      v.motor_in = false;
      v.sample_in = false;
      v.status_in = false;
      v.random_output = false;
      v.specific_rule = false;
    }
    protocol::Sync sync{k, episode_start, learning};
    send(sync);
    // Every module's SENSOR carries the goal bearing, as each module's IMU would give it; the wiring decides who
    // reads it (the head).
    const std::int16_t bearing = protocol::angle_to_raw(plant_.goal_bearing()).raw;
    for (int j = 0; j < modules_; ++j) {
      const JointAngles a = faults_ != nullptr ? faults_->sensed(j, plant_.angles(j)) : plant_.angles(j);
      protocol::Sensor s;
      s.node = static_cast<std::uint8_t>(j + 1);
      s.cycle = protocol::cycle_low(k);
      s.horizontal = protocol::angle_to_raw(a.h).raw;
      s.vertical = protocol::angle_to_raw(a.v).raw;
      s.bearing = bearing;
      send(s);
    }
    if (episode_start) {
      has_reward_ = false;
      has_previous_reward_ = false;
    }
    if (has_reward_) {
      // With the reward of cycle k-2 again, for a node that lost the REWARD that carried it (messages.hpp).
      send(protocol::Reward{k - 1, last_reward_raw_,
                            has_previous_reward_ ? previous_reward_raw_ : protocol::kNoPreviousReward});
    }
  }

  // Drains the port. True when every live module's MOTOR(k) is in.
  bool absorb() {
    protocol::CanFrame f;
    while (port_.receive(f)) handle(f);
    return all_in();
  }

  bool all_in() const {
    for (const ModuleView& v : views_) {
      if (!v.failed && !v.motor_in) return false;
    }
    return true;
  }

  // Every live module's MOTOR, SAMPLE and STATUS summary of this cycle are in.
  bool all_reported() const {
    for (const ModuleView& v : views_) {
      if (!v.failed && !(v.motor_in && v.sample_in && v.status_in)) return false;
    }
    return true;
  }

  CycleResult end_cycle() {
    CycleResult out;
    for (int j = 0; j < modules_; ++j) {
      ModuleView& v = views_[static_cast<std::size_t>(j)];
      if (!v.failed && !v.motor_in) {
        v.failed = true;
        plant_.set_limp(j, true);
        failures_.push_back({j + 1, cycle_, plant_.time(), false});
        std::fprintf(stderr, "plant: module %d sent no MOTOR for cycle %u (t=%.2f s): treated as failed, joint limp\n",
                     j + 1, cycle_, plant_.time());
      }
      JointAngles held;
      if (faults_ != nullptr && faults_->stuck(plant_, j, plant_.time(), held)) {
        // A stuck motor holds its angle whatever MOTOR says (and even when its module is silent).
        plant_.set_limp(j, false);
        plant_.set_targets(j, held.h, held.v);
        if (v.motor_in) ++out.motors;
      } else if (v.motor_in) {
        ++out.motors;
        if (v.motor.limp) {
          plant_.set_limp(j, true);
        } else {
          plant_.set_limp(j, false);
          plant_.set_targets(j, protocol::raw_to_angle<double>(v.motor.horizontal),
                             protocol::raw_to_angle<double>(v.motor.vertical));
        }
      }
      if (v.sample_in) {
        ++out.samples;
        if (v.random_output) ++out.random_outputs;
      }
    }
    out.step = plant_.advance();
    const double raw = std::round(out.step.paid_mps * protocol::kSpeedUnitsPerMps);
    const double clamped = raw > protocol::kMaxSpeedRaw ? protocol::kMaxSpeedRaw
                           : raw < -protocol::kMaxSpeedRaw ? -protocol::kMaxSpeedRaw
                                                           : raw;
    out.reward_raw = static_cast<std::int16_t>(clamped);
    previous_reward_raw_ = last_reward_raw_;
    has_previous_reward_ = has_reward_;
    last_reward_raw_ = out.reward_raw;
    has_reward_ = true;
    return out;
  }

 private:
  template <class Message>
  void send(const Message& m) {
    protocol::CanFrame f;
    if (!protocol::encode(m, f).ok() || port_.send(f) != hal::SendStatus::kOk) ++counters_.send_failures;
  }

  ModuleView* view(std::uint8_t node) {
    if (node < 1 || node > modules_) return nullptr;
    return &views_[node - 1u];
  }
  ModuleHeard* heard(std::uint8_t node) {
    if (node < 1 || node > modules_) return nullptr;
    return &heard_[node - 1u];
  }

  // An error page: kept as module `node`'s latest of its kind.
  template <class Page>
  void keep_page(const protocol::CanFrame& f, std::optional<Page> ModuleHeard::*slot) {
    Page page;
    if (!protocol::decode(f, page).ok()) {
      ++counters_.malformed_frames;
      return;
    }
    ModuleHeard* h = heard(page.node);
    if (h != nullptr) h->*slot = page;
  }

  void handle(const protocol::CanFrame& f) {
    ++counters_.frames_received;
    const protocol::Classified c = protocol::classify(f.id);
    if (!c.known()) {
      ++counters_.unknown_frames;
      return;
    }
    switch (c.type) {
      case protocol::MessageType::kMotor: {
        protocol::Motor m;
        if (!protocol::decode(f, m).ok()) {
          ++counters_.malformed_frames;
          return;
        }
        ModuleView* v = view(m.node);
        if (v == nullptr) return;
        if (!protocol::is_cycle(m.cycle, cycle_)) {
          ++counters_.late_frames;
          return;
        }
        v->motor = m;
        v->motor_in = true;
        if (v->failed) {
          v->failed = false;
          failures_.push_back({m.node, cycle_, plant_.time(), true});
          std::fprintf(stderr, "plant: module %d is back at cycle %u (t=%.2f s)\n", m.node, cycle_, plant_.time());
        }
        break;
      }
      case protocol::MessageType::kSample: {
        protocol::Sample s;
        if (!protocol::decode(f, s).ok()) {
          ++counters_.malformed_frames;
          return;
        }
        ModuleView* v = view(s.node);
        if (v == nullptr) return;
        ModuleHeard& h = heard_[s.node - 1u];
        ++h.samples;
        if (s.no_rule || s.exploration) ++h.random_samples;
        if (!protocol::is_cycle(s.cycle, cycle_)) {
          ++counters_.late_frames;
          return;
        }
        v->sample_in = true;
        v->random_output = s.no_rule || s.exploration;
        v->output = s.output;
        v->specific_rule = s.specific_rule;
        break;
      }
      case protocol::MessageType::kStatus: {
        protocol::StatusPage page;
        if (!protocol::status_page(f, page).ok()) {
          ++counters_.malformed_frames;
          return;
        }
        switch (page) {
          case protocol::StatusPage::kSummary: break;
          case protocol::StatusPage::kFrameErrors: keep_page(f, &ModuleHeard::frame_errors); return;
          case protocol::StatusPage::kLearningErrors: keep_page(f, &ModuleHeard::learning_errors); return;
          case protocol::StatusPage::kIoErrors: keep_page(f, &ModuleHeard::io_errors); return;
          case protocol::StatusPage::kLiveness: keep_page(f, &ModuleHeard::liveness); return;
          case protocol::StatusPage::kRoleAndJoint: keep_page(f, &ModuleHeard::role_and_joint); return;
          case protocol::StatusPage::kLostFrames: keep_page(f, &ModuleHeard::lost_frames); return;
          case protocol::StatusPage::kMendedFrames: keep_page(f, &ModuleHeard::mended_frames); return;
        }
        protocol::StatusSummary s;
        if (!protocol::decode(f, s).ok()) {
          ++counters_.malformed_frames;
          return;
        }
        ModuleView* v = view(s.node);
        if (v == nullptr) return;
        v->common_rules = s.common_rules;
        v->specific_rules = s.specific_rules;
        v->state = s.state;
        if (protocol::is_cycle(s.cycle, cycle_)) v->status_in = true;
        break;
      }
      default: break;  // SYNC/REWARD/SENSOR are the plant's own; service traffic is a client's business
    }
  }

  Plant& plant_;
  Port& port_;
  PlantFaults* faults_ = nullptr;
  int modules_ = 0;
  std::vector<ModuleView> views_;
  std::vector<ModuleHeard> heard_;
  std::vector<FailureEvent> failures_;
  PlantNodeCounters counters_;
  std::uint32_t cycle_ = 0;
  std::int16_t last_reward_raw_ = 0;  // cycle k-1's, sent in REWARD(k-1) at cycle k
  bool has_reward_ = false;
  std::int16_t previous_reward_raw_ = 0;  // cycle k-2's, repeated in REWARD(k-1)
  bool has_previous_reward_ = false;
};

}  // namespace vertebra::sim::lockstep
