// The module node: the firmware of one module of the robot. It runs the module's logical neuron and its rule
// learner, and talks to the rest of the robot only through CAN frames and its joint.
//
// One control cycle k, as the node sees it (docs/protocol.md has the plant's side):
//   SYNC(k)          opens cycle k. Cycle k-1 stays open for its REWARD; an earlier cycle still open is
//                    closed without reward (counted as a missing reward).
//   SAMPLE(k'), from every module (this one included, kept locally): staged per cycle; they are the pooled
//                    experience of cycle k' and, for the feeder, the delayed input x1.
//   SENSOR(k)        this module's angles arrive through the JointIo; the feeder's, when the wiring needs them,
//                    as the feeder's SENSOR frame.
//   REWARD(k-1)      closes cycle k-1: its staged samples enter the window, each with this reward, in neuron
//                    order (so every module's window is the same); with Experience::kOwn only its own; none
//                    while learning is off or in the body's start-up (RobotProfile::warmup_cycles).
//   act              once REWARD(k-1) (or an episode start) and the SENSOR frames are in, or `cycle_timeout_us`
//                    after SYNC(k): one learning slice, read the inputs, decide, send MOTOR(k) (through the
//                    JointIo) and SAMPLE(k), and a STATUS page.
// Frames that are not for the node are ignored; frames with an unknown identifier, and known frames that do not
// decode, are counted and ignored. Nothing here blocks: poll() drains the port and acts when it can.
//
// This header holds the frames, the cycle and the acting; the rest has its own: reward_horizon.hpp (when staged
// samples join the window), status_pages.hpp (the STATUS frames), node_services.hpp (parameters and the rule
// transfer), node_persistence.hpp (the saved learner image), neighbour_liveness.hpp (which peers are alive, and the
// wiring that follows: a dead feeder is skipped, and the first live module plays the head).
#pragma once

#include <array>
#include <cstdint>

#include "firmware/app/joint_stall.hpp"
#include "firmware/app/learner_image.hpp"
#include "firmware/app/neighbour_liveness.hpp"
#include "firmware/app/node_counters.hpp"
#include "firmware/app/node_persistence.hpp"
#include "firmware/app/node_services.hpp"
#include "firmware/app/reward_horizon.hpp"
#include "firmware/app/robot_profile.hpp"
#include "firmware/app/status_pages.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/rng.hpp"
#include "hal/can_port.hpp"
#include "hal/cycle_clock.hpp"
#include "hal/joint_io.hpp"
#include "hal/storage.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/service.hpp"
#include "protocol/units.hpp"

namespace vertebra::app {

enum class NodeInitError : std::uint8_t { kOk = 0, kBadModuleId, kBadProfile, kBadLearner, kFilters };

constexpr const char* to_string(NodeInitError e) {
  switch (e) {
    case NodeInitError::kOk: return "ok";
    case NodeInitError::kBadModuleId: return "module id outside the robot";
    case NodeInitError::kBadProfile: return "invalid robot profile";
    case NodeInitError::kBadLearner: return "the learner refused the profile";
    case NodeInitError::kFilters: return "the CAN port refused the filters";
  }
  return "unknown error";
}

template <hal::CanPort Port, hal::JointIo Joint, hal::CycleClock Clock, hal::Storage Store = hal::NoStorage>
class ModuleNode {
 public:
  using Learner = core::Learner<Cap>;

  // Without storage (nullptr) kSaveRules and kEraseRules are refused (kNotPermitted). The storage must outlive
  // the node.
  ModuleNode(Port& port, Joint& joint, const Clock& clock, Store* store = nullptr)
      : port_(port), joint_(joint), clock_(clock), persistence_(store) {}
  ModuleNode(const ModuleNode&) = delete;
  ~ModuleNode() = default;
  ModuleNode& operator=(const ModuleNode&) = delete;

  // Configures the node as module `module_id` (1..profile.modules) of the robot the profile describes.
  [[nodiscard]] NodeInitError init(const RobotProfile& profile, std::uint8_t module_id, std::uint64_t seed) {
    state_ = protocol::NodeState::kError;
    if (profile.validate() != ProfileError::kOk) return NodeInitError::kBadProfile;
    if (module_id < protocol::kFirstModuleId || module_id > profile.modules) return NodeInitError::kBadModuleId;
    profile_ = profile;
    id_ = module_id;
    neuron_ = static_cast<std::uint8_t>(module_id - 1);
    feeder_ = RobotProfile::feeder(neuron_);
    role_ = neuron_;
    if (!learner_.configure(profile.shape(), profile.learner, neuron_).ok()) return NodeInitError::kBadLearner;
    // Every frame is let through: the node classifies in software so that unknown and malformed frames can be
    // counted (an MCU with few hardware filters would do the same).
    const hal::CanFilter all{0, 0};
    if (!port_.set_filters(&all, 1)) return NodeInitError::kFilters;
    if (!persistence_.restore(learner_, profile_, neuron_, counters_)) return NodeInitError::kBadLearner;
    rng_.reseed(seed);
    liveness_.reset(profile_.modules, neuron_);
    reset_cycles();
    learning_ = true;
    state_ = protocol::NodeState::kRunning;
    return NodeInitError::kOk;
  }

  // Drains the port, then acts if cycle k is ready (or timed out). Call often: every frame, or every tick.
  void poll() {
    drain_port();
    const hal::JointReading r = joint_.read();
    if (r.valid) own_reading_ = r;
    if (r.valid && r.fresh && measures_next_cycle(r)) {
      // The joint measured cycle k+1, which the plant does only after SYNC(k+1). The joint may have its own
      // receive queue (a second socket on the host), and both frames may have come in after the port was
      // drained: the SYNC sent first is then queued on the port now. Drain it again before calling it lost.
      drain_port();
      // Still no SYNC(k+1): it was lost (or is late). Cycle k+1 opens now, as it would have, with the last SYNC's
      // flags; a late SYNC(k+1) then repeats it. Without this a node that lost both SYNC(k+1) and REWARD(k),
      // which would have implied it, misses the cycle.
      if (measures_next_cycle(r)) open_implied_cycle();
    }
    if (state_ != protocol::NodeState::kError) try_act();
  }

  std::uint8_t module_id() const { return id_; }
  std::uint8_t neuron() const { return neuron_; }
  protocol::NodeState state() const { return state_; }
  const NodeCounters& counters() const { return counters_; }
  const Learner& learner() const { return learner_; }
  const RobotProfile& profile() const { return profile_; }
  bool has_cycle() const { return current_.open; }
  std::uint32_t cycle() const { return current_.cycle; }
  bool decided() const { return decided_; }
  std::uint8_t last_output() const { return last_output_; }
  // The wiring of the current cycle (neighbour_liveness.hpp): the neuron whose phase this one follows (itself
  // when it plays the head) and the neuron whose inputs it takes (0 when it plays the head, else its own).
  std::uint8_t feeder() const { return feeder_; }
  std::uint8_t role() const { return role_; }
  const NeighbourLiveness<Cap::kNeurons>& liveness() const { return liveness_; }
  // The learner's decision of the node's last act (a copy: the deciding rule's premise and its statistics then;
  // valid false before the first). Read only by host tools (the learning runner's decisions.csv); no frame
  // carries it.
  const core::Decision<Cap>& last_decision() const { return last_decision_; }
  bool learning() const { return learning_ && sync_learning_; }
  // What init() made of the saved image (kEmpty: none, or no storage). On a failure rules and samples are 0:
  // the learner was reset, so nothing of the image is in it (index still says which record was refused).
  const ImageResult& restored() const { return persistence_.restored(); }
  // True while the storage holds an image init() could not use: kSaveRules is refused until kEraseRules.
  bool keeps_unusable_image() const { return persistence_.keeps_unusable_image(); }

  std::uint16_t common_rules() const { return count_laws(learner_, false); }
  std::uint16_t specific_rules() const { return count_laws(learner_, true); }

 private:
  void reset_cycles() {
    current_ = StagedCycle{};
    previous_ = StagedCycle{};
    decided_ = false;
    reward_in_ = false;
    feeder_reading_valid_ = false;
    sent_any_ = false;
    horizon_.clear();
    stall_.reset();
    // After a restart or a jump nothing heard before says who is alive now: every peer is, until silent.
    liveness_.restart();
    rewire();
  }

  // The wiring that follows from who is alive: counted when it changes.
  void rewire() {
    const std::uint8_t feeder = liveness_.feeder(neuron_);
    const std::uint8_t role = liveness_.role(neuron_);
    if (feeder == feeder_ && role == role_) return;
    ++counters_.rewirings;
    if (role != role_) {
      ++counters_.role_changes;
      // The learner keeps the rules of the role it plays: the head's (its bearing and own-phase rules) while it
      // stands in for a dead head, its own again once the head is back. Its window stays.
      if (!learner_.set_own_neuron(role)) ++counters_.role_refusals;
    }
    feeder_ = feeder;
    role_ = role;
    feeder_reading_valid_ = false;
  }

  // --- Frames -------------------------------------------------------------------------------------------------
  void handle(const protocol::CanFrame& frame) {
    const protocol::Classified c = protocol::classify(frame.id);
    if (!protocol::is_well_formed(frame) || !c.known()) {
      ++counters_.unknown_frames;
      return;
    }
    switch (c.type) {
      case protocol::MessageType::kSync: on_sync(frame); break;
      case protocol::MessageType::kReward: on_reward(frame); break;
      case protocol::MessageType::kSample: on_sample(frame); break;
      case protocol::MessageType::kSensor: on_sensor(frame, c.node); break;
      case protocol::MessageType::kServiceRequest:
        if (c.node == id_) on_service(frame);
        break;
      case protocol::MessageType::kStatus:
        // A peer's heartbeat: it is alive (its content is the plant's and the service tools' business).
        if (c.node >= protocol::kFirstModuleId && c.node <= profile_.modules) {
          liveness_.heard(static_cast<std::uint8_t>(c.node - 1));
        }
        break;
      case protocol::MessageType::kMotor:
      case protocol::MessageType::kServiceResponse:
      case protocol::MessageType::kUnknown: break;  // other nodes' traffic
    }
  }

  bool decoded(protocol::CodecResult r) {
    if (r.ok()) return true;
    ++counters_.malformed_frames;
    return false;
  }

  void on_sync(const protocol::CanFrame& frame) {
    protocol::Sync sync;
    if (!decoded(protocol::decode(frame, sync))) return;
    open_cycle(sync);
  }

  // Handles every frame queued on the port.
  void drain_port() {
    protocol::CanFrame frame;
    while (port_.receive(frame)) handle(frame);
  }

  // Whether `reading` is of the cycle after the open one.
  bool measures_next_cycle(const hal::JointReading& reading) const {
    return current_.open && reading.cycle == protocol::cycle_low(current_.cycle + 1);
  }

  // Opens cycle k+1 whose SYNC was not heard, with the last SYNC's flags (counted in implied_syncs).
  void open_implied_cycle() {
    protocol::Sync implied;
    implied.cycle = current_.cycle + 1;
    implied.episode_start = false;
    implied.learning_enabled = sync_learning_;
    open_cycle(implied);
    current_implied_ = true;
    ++counters_.implied_syncs;
  }

  void open_cycle(const protocol::Sync& sync) {
    if (current_.open && sync.cycle == current_.cycle) {
      // A repeated SYNC: nothing new. Unless the cycle was implied and this is its late SYNC: its flags are the
      // plant's, so they replace the guessed ones (an episode start then starts the cycle afresh).
      if (!current_implied_) return;
      current_implied_ = false;
      sync_learning_ = sync.learning_enabled;
      if (!sync.episode_start) return;
      current_.open = false;
    }
    current_implied_ = false;
    if (!current_.open || sync.episode_start || sync.cycle != current_.cycle + 1) {
      // An episode start, the first SYNC heard, or a jump in the cycle count (the plant restarted, or cycles were
      // lost): nothing staged can be paired with a reward any more.
      if (previous_.open) ++counters_.missing_rewards;
      if (current_.open && !sync.episode_start) ++counters_.missing_rewards;
      // The body starts (again): its first cycles' samples would score a gait that is not there yet. A jump in
      // the cycle count is lost frames, not a start, and does not restart the warm-up.
      if (sync.episode_start || !current_.open) warmup_left_ = profile_.warmup_cycles;
      reset_cycles();
      if (!sync.episode_start) ++counters_.cycle_jumps;
    } else {
      if (!decided_) ++counters_.missed_decisions;
      if (previous_.open) {
        ++counters_.missing_rewards;  // REWARD(k-2) never came
      }
      previous_ = current_;
      decided_ = false;
      reward_in_ = false;
    }
    current_ = StagedCycle{};
    current_.open = true;
    current_.cycle = sync.cycle;
    current_.warmup = warmup_left_ > 0;
    if (warmup_left_ > 0) --warmup_left_;
    episode_start_ = sync.episode_start;
    sync_learning_ = sync.learning_enabled;
    sync_time_us_ = clock_.now_us();
    feeder_reading_valid_ = false;
    ++counters_.cycles;
    const auto change = liveness_.on_cycle();
    counters_.peers_lost += change.lost;
    counters_.peers_back += change.back;
    rewire();
  }

  void on_reward(const protocol::CanFrame& frame) {
    protocol::Reward reward;
    if (!decoded(protocol::decode(frame, reward))) return;
    if (current_.open && reward.cycle == current_.cycle) {
      // REWARD(k) follows SYNC(k+1) on the bus, so SYNC(k+1) was lost: cycle k+1 opens now, as it would have
      // (same flags as the last SYNC), and this reward closes cycle k.
      open_implied_cycle();
    }
    if (!previous_.open || reward.cycle != previous_.cycle) {
      ++counters_.late_frames;
      return;
    }
    close_previous(reward.reward, reward.previous);
    reward_in_ = true;
  }

  void on_sample(const protocol::CanFrame& frame) {
    protocol::Sample s;
    if (!decoded(protocol::decode(frame, s))) return;
    if (s.node == id_ || s.node > profile_.modules) {
      if (s.node != id_) ++counters_.foreign_samples;  // a module this robot does not have
      return;
    }
    StagedCycle* slot = nullptr;
    if (current_.open && protocol::is_cycle(s.cycle, current_.cycle)) slot = &current_;
    else if (previous_.open && protocol::is_cycle(s.cycle, previous_.cycle)) slot = &previous_;
    if (slot == nullptr) {
      ++counters_.late_frames;
      return;
    }
    const auto j = static_cast<std::uint8_t>(s.node - 1);
    liveness_.heard(j);
    slot->samples[j] = staged_sample(j, s.output, s.inputs);
    slot->present[j] = true;
    if (s.has_previous) mend_sample(j, static_cast<std::uint16_t>(s.cycle - 1u), s);
  }

  // A peer's sample as this node stages it: the first live module's samples are the head's.
  core::Sample<Cap> staged_sample(std::uint8_t j, std::uint8_t output,
                                  const std::array<std::uint8_t, protocol::kMaxInputs>& inputs) const {
    core::Sample<Cap> sample;
    sample.neuron = liveness_.role(j);
    sample.output = output;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      sample.levels[k] = inputs[k] == protocol::kAbsentLevel ? core::kAbsent : inputs[k];
    }
    return sample;
  }

  // Peer j's SAMPLE of cycle `cycle` (low bits), repeated by its next one: staged if this node lost it while the
  // cycle still waits for its REWARD, or put into the cycle waiting for the rest of its reward horizon
  // (mended_samples), so that this node's window gets the sample its peers' windows got.
  void mend_sample(std::uint8_t j, std::uint16_t cycle, const protocol::Sample& s) {
    const core::Sample<Cap> sample = staged_sample(j, s.previous_output, s.previous_inputs);
    if (previous_.open && protocol::is_cycle(cycle, previous_.cycle)) {
      if (previous_.present[j]) return;
      previous_.samples[j] = sample;
      previous_.present[j] = true;
      ++counters_.mended_samples;
      return;
    }
    if (horizon_.mend_sample(cycle, j, sample)) ++counters_.mended_samples;
  }

  void on_sensor(const protocol::CanFrame& frame, std::uint8_t node) {
    // This module's own SENSOR is the JointIo's business; the node reads the feeder's when its wiring needs it.
    if (node == id_ || node != feeder_ + 1 || !profile_.needs_feeder_sensor(role_)) return;
    protocol::Sensor s;
    if (!decoded(protocol::decode(frame, s))) return;
    if (!current_.open || !protocol::is_cycle(s.cycle, current_.cycle)) {
      ++counters_.late_frames;
      return;
    }
    feeder_reading_.horizontal = protocol::raw_to_angle<float>(s.horizontal);
    feeder_reading_.vertical = protocol::raw_to_angle<float>(s.vertical);
    feeder_reading_.cycle = s.cycle;
    feeder_reading_.valid = true;
    feeder_reading_valid_ = true;
  }

  // Cycle k-1 got its reward: its samples go to the reward horizon (reward_horizon.hpp), unless learning is off or
  // the cycle was one of the start-up's.
  void close_previous(std::int16_t reward, std::int16_t repeated) {
    previous_.open = false;
    if (!learning() || previous_.warmup) {
      horizon_.clear();
      return;
    }
    horizon_.reward(previous_, reward, repeated, profile_, neuron_, learner_, counters_);
  }

  // --- Acting -------------------------------------------------------------------------------------------------
  bool own_sensor_in() const { return own_reading_.valid && protocol::is_cycle(own_reading_.cycle, current_.cycle); }

  void try_act() {
    if (!current_.open || decided_) return;
    const bool reward_ready = reward_in_ || episode_start_ || !previous_.open;
    const bool sensors_ready = own_sensor_in() && (!profile_.needs_feeder_sensor(role_) || feeder_reading_valid_);
    const bool timed_out = hal::elapsed_us(sync_time_us_, clock_.now_us()) >= profile_.cycle_timeout_us;
    if (!(reward_ready && sensors_ready) && !timed_out) return;
    if (!reward_ready) {
      ++counters_.missing_rewards;
      // Its samples wait for the rest of their reward horizon (dropped when it is 1: reward_horizon.hpp).
      previous_.open = false;
      if (learning() && !previous_.warmup) horizon_.unrewarded(previous_);
    }
    if (!sensors_ready) ++counters_.missing_sensors;
    act();
  }

  core::Levels<Cap> inputs() {
    core::Levels<Cap> levels = core::absent_levels<Cap>();
    const bool own_ok = own_sensor_in();
    const hal::JointReading& feeder = feeder_ == neuron_ ? own_reading_ : feeder_reading_;
    const bool feeder_ok = feeder_ == neuron_ ? own_ok : feeder_reading_valid_;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (!profile_.input_present(role_, k)) continue;
      const InputSpec& in = profile_.inputs[k];
      switch (in.source) {
        case InputSource::kNone: break;
        case InputSource::kFeederOutput: levels[k] = feeder_phase_input(); break;
        case InputSource::kOwnOutput: levels[k] = delayed_output(neuron_); break;
        case InputSource::kOwnAngleH: if (own_ok) levels[k] = in.quantizer.quantize(own_reading_.horizontal); break;
        case InputSource::kOwnAngleV: if (own_ok) levels[k] = in.quantizer.quantize(own_reading_.vertical); break;
        case InputSource::kFeederAngleH: if (feeder_ok) levels[k] = in.quantizer.quantize(feeder.horizontal); break;
        case InputSource::kFeederAngleV: if (feeder_ok) levels[k] = in.quantizer.quantize(feeder.vertical); break;
        case InputSource::kGoalBearing:
          if (own_ok && own_reading_.has_bearing) levels[k] = in.quantizer.quantize(own_reading_.bearing);
          break;
      }
    }
    return levels;
  }

  // The phase input from a feeder that is not the module just before this one (a dead one was skipped): with a
  // step alphabet, the feeder's phase moved back the wave's lag per skipped module, the phase the wave would have
  // reached the module before this one with. The travelling wave then keeps its phase at every live joint, and
  // the dead joint lies where its own phase would have been. Other alphabets take the feeder's output as it is.
  std::uint8_t wave_phase_input(std::uint8_t phase) const {
    if (phase == core::kAbsent || profile_.alphabet_kind != AlphabetKind::kStep || profile_.phases == 0 ||
        feeder_ >= neuron_) {
      return phase;
    }
    const int p = profile_.phases;
    const int skipped = neuron_ - feeder_ - 1;
    return static_cast<std::uint8_t>(((phase - skipped * profile_.phase_lag) % p + p) % p);
  }

  // The feeder's phase input; with a step alphabet, when the feeder's SAMPLE of cycle k-1 was not heard (a lost
  // frame, a feeder that just went silent) but this module's own phase of k-1 is known, the phase the wave
  // brings: its own last phase + the wave's lag (RobotProfile::phase_lag). Counted.
  std::uint8_t feeder_phase_input() {
    const std::uint8_t heard = wave_phase_input(delayed_output(feeder_));
    if (heard != core::kAbsent || profile_.alphabet_kind != AlphabetKind::kStep || profile_.phases == 0) return heard;
    const std::uint8_t own = delayed_output(neuron_);
    if (own == core::kAbsent) return heard;
    ++counters_.estimated_phases;
    return static_cast<std::uint8_t>((own + profile_.phase_lag) % profile_.phases);
  }

  // What neuron `j` commanded in cycle k-1 (from its SAMPLE, or this node's own): its output index, or with a
  // step alphabet the phase it stepped to (RobotProfile::target_index); absent if unheard.
  std::uint8_t delayed_output(std::uint8_t j) const {
    // Cycle k-1's samples were moved to the window on REWARD, but the staged copy stays readable until SYNC(k+1).
    const bool consecutive = !episode_start_ && previous_.cycle + 1 == current_.cycle;
    if (!consecutive || !previous_.present[j]) return core::kAbsent;
    const core::Sample<Cap>& s = previous_.samples[j];
    return profile_.target_index(s.neuron, s.output, s.levels);  // s.neuron: the role it played
  }

  void act() {
    if (learning()) {
      counters_.learn_units += learner_.learn_slice();
    }
    const core::Levels<Cap> levels = inputs();
    const core::Decision<Cap> d = learner_.decide(role_, levels, rng_);
    const std::uint8_t y = d.valid ? d.output : std::uint8_t{0};
    const hal::JointTargets& targets = profile_.alphabet[profile_.target_index(role_, y, levels)];
    const hal::JointStatus js = joint_.set_targets(targets, current_.cycle);
    if (js == hal::JointStatus::kSendFailed) ++counters_.send_failures;
    if (stall_.on_decision(current_.cycle, own_sensor_in(), own_reading_, targets)) ++counters_.joint_stalls;

    protocol::Sample out;
    out.node = id_;
    out.cycle = protocol::cycle_low(current_.cycle);
    out.output = y;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      out.inputs[k] = levels[k] == core::kAbsent ? protocol::kAbsentLevel : levels[k];
    }
    out.no_rule = d.random && !d.explored;
    out.exploration = d.explored;
    out.specific_rule = !d.random && d.specific;
    // It repeats this node's SAMPLE of the cycle before, if there was one, for a peer that lost it.
    if (sent_any_ && protocol::cycle_low(current_.cycle - 1u) == last_sent_.cycle) {
      out.has_previous = true;
      out.previous_output = last_sent_.output;
      out.previous_inputs = last_sent_.inputs;
    }
    send(out);
    last_sent_ = out;
    sent_any_ = true;

    core::Sample<Cap> mine;
    mine.neuron = role_;
    mine.output = y;
    mine.levels = levels;
    current_.samples[neuron_] = mine;
    current_.present[neuron_] = true;
    last_output_ = y;
    last_decision_ = d;
    decided_ = true;
    ++counters_.decisions;
    if (d.random) ++counters_.random_decisions;
    send_status();
  }

  template <class Message>
  void send(const Message& m) {
    protocol::CanFrame f;
    if (!protocol::encode(m, f).ok()) {
      ++counters_.encode_failures;
      return;
    }
    if (port_.send(f) != hal::SendStatus::kOk) ++counters_.send_failures;
  }

  // What the summary page says: learning off while the SYNC or a service turned learning off; starting up while
  // the cycle is one of the body's start-up, whose samples do not join the window.
  protocol::NodeState reported_state() const {
    if (!learning()) return protocol::NodeState::kLearningOff;
    if (state_ == protocol::NodeState::kRunning && current_.warmup) return protocol::NodeState::kStartingUp;
    return state_;
  }

  void send_status() {
    protocol::StatusSummary s;
    s.node = id_;
    s.state = reported_state();
    s.common_rules = common_rules();
    s.specific_rules = specific_rules();
    s.cycle = protocol::cycle_low(current_.cycle);
    send(s);
    send_error_page(id_, current_.cycle, profile_.error_page_every, counters_, port_, learner_.counters(),
                    Wiring{feeder_, role_ == 0}, [this](const auto& page) { this->send(page); });
  }

  // --- Services -----------------------------------------------------------------------------------------------
  // A request that does not decode still gets an answer saying why (an unknown op echoes the op byte).
  void on_service(const protocol::CanFrame& frame) {
    protocol::ServiceRequest req;
    const protocol::CodecResult r = protocol::decode(frame, req);
    if (!r.ok()) {
      ++counters_.malformed_frames;
      reply_decode_error(frame, r);
      return;
    }
    ++counters_.service_requests;
    protocol::ServiceResponse resp;
    resp.node = id_;
    resp.op = req.op;
    switch (req.op) {
      case protocol::ServiceOp::kReadParam:
        resp.param = req.param;
        resp.status = services::read_param(learner_, learning_, id_, req.param, resp.value);
        break;
      case protocol::ServiceOp::kWriteParam:
        resp.param = req.param;
        resp.status = services::write_param(learner_, learning_, req.param, req.value);
        // The response carries the value in force, whether or not the write took (a known parameter reads back).
        static_cast<void>(services::read_param(learner_, learning_, id_, req.param, resp.value));
        break;
      case protocol::ServiceOp::kReadRuleSegment: {
        protocol::RuleBytes bytes{};
        resp.status = services::rule_bytes(learner_, req.rule, bytes);
        if (resp.status == protocol::ServiceError::kOk) {
          if (!protocol::make_rule_segment(id_, req.rule, bytes, req.segment, resp).ok()) {
            resp.status = protocol::ServiceError::kNoSuchSegment;
          }
        }
        resp.rule = req.rule;
        resp.segment = req.segment;
        break;
      }
      case protocol::ServiceOp::kSaveRules:
        resp.status = persistence_.save(learner_, profile_.fingerprint(), resp.rule, counters_);
        break;
      case protocol::ServiceOp::kEraseRules: resp.status = persistence_.erase(resp.rule, counters_); break;
    }
    if (resp.status != protocol::ServiceError::kOk) ++counters_.service_errors;
    send(resp);
  }

  void reply_decode_error(const protocol::CanFrame& frame, protocol::CodecResult r) {
    // protocol::error_response echoes the request's parameter, rule and segment, so a client can tell this
    // refusal from a stale response.
    ++counters_.service_errors;
    send(protocol::error_response(id_, frame, protocol::request_error(frame, r)));
  }

  Port& port_;
  Joint& joint_;
  const Clock& clock_;
  NodePersistence<Store> persistence_;
  RobotProfile profile_{};
  Learner learner_{};
  core::Rng rng_{0};
  NodeCounters counters_{};
  protocol::NodeState state_ = protocol::NodeState::kBooting;
  std::uint8_t id_ = 0;
  std::uint8_t neuron_ = 0;
  std::uint8_t feeder_ = 0;
  std::uint8_t role_ = 0;
  NeighbourLiveness<Cap::kNeurons> liveness_{};
  bool learning_ = true;       // the service parameter
  bool sync_learning_ = true;  // the plant's SYNC flag

  StagedCycle current_{};
  StagedCycle previous_{};
  RewardHorizon horizon_{};
  bool decided_ = false;
  bool reward_in_ = false;
  bool episode_start_ = false;
  std::uint16_t warmup_left_ = 0;  // cycles of the start-up still to come (RobotProfile::warmup_cycles)
  std::uint64_t sync_time_us_ = 0;
  hal::JointReading own_reading_{};
  JointStallCheck stall_{};
  bool current_implied_ = false;  // the current cycle was opened without its SYNC (open_implied_cycle)
  hal::JointReading feeder_reading_{};
  bool feeder_reading_valid_ = false;
  std::uint8_t last_output_ = 0;
  core::Decision<Cap> last_decision_{};
  // The SAMPLE this node sent last, which the next one repeats (protocol/messages.hpp).
  protocol::Sample last_sent_{};
  bool sent_any_ = false;
};

}  // namespace vertebra::app
