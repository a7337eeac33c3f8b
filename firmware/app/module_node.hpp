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
//                    order (so every module's window is the same); with Experience::kOwn only its own.
//   act              once REWARD(k-1) (or an episode start) and the SENSOR frames are in, or `cycle_timeout_us`
//                    after SYNC(k): one learning slice, read the inputs, decide, send MOTOR(k) (through the
//                    JointIo) and SAMPLE(k), and a STATUS page.
// Frames that are not for the node are ignored; frames with an unknown identifier, and known frames that do not
// decode, are counted and ignored. Nothing here blocks: poll() drains the port and acts when it can.
//
// Persistence: a node built with a Storage saves its learner image (learner_image.hpp: rules and window) on the
// service kSaveRules, forgets it on kEraseRules, and restores it in init(). A missing image means a fresh start;
// an unusable one (corrupt, another profile, another capacity, unreadable) is counted in storage_errors and the
// node starts fresh, but that image is kept: kSaveRules is refused (kNotPermitted) until kEraseRules has removed
// it, so a module never overwrites an image it could not read with one it learned from nothing.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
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

template <hal::CanPort Port, hal::JointIo Joint, hal::CycleClock Clock, hal::Storage Store = hal::NoStorage>
class ModuleNode {
 public:
  using Learner = core::Learner<Cap>;

  // Without storage (nullptr) kSaveRules and kEraseRules are refused (kNotPermitted). The storage must outlive
  // the node.
  ModuleNode(Port& port, Joint& joint, const Clock& clock, Store* store = nullptr)
      : port_(port), joint_(joint), clock_(clock), store_(store) {}
  ModuleNode(const ModuleNode&) = delete;
  ~ModuleNode() = default;
  ModuleNode& operator=(const ModuleNode&) = delete;

  // Configures the node as module `module_id` (1..profile.modules) of the robot the profile describes.
  NodeInitError init(const RobotProfile& profile, std::uint8_t module_id, std::uint64_t seed) {
    state_ = protocol::NodeState::kError;
    if (profile.validate() != ProfileError::kOk) return NodeInitError::kBadProfile;
    if (module_id < protocol::kFirstModuleId || module_id > profile.modules) return NodeInitError::kBadModuleId;
    profile_ = profile;
    id_ = module_id;
    neuron_ = static_cast<std::uint8_t>(module_id - 1);
    feeder_ = RobotProfile::feeder(neuron_);
    if (!learner_.configure(profile.shape(), profile.learner, neuron_).ok()) return NodeInitError::kBadLearner;
    // Every frame is let through: the node classifies in software so that unknown and malformed frames can be
    // counted (an MCU with few hardware filters would do the same).
    const hal::CanFilter all{0, 0};
    if (!port_.set_filters(&all, 1)) return NodeInitError::kFilters;
    restore_image();
    rng_.reseed(seed);
    reset_cycles();
    learning_ = true;
    state_ = protocol::NodeState::kRunning;
    return NodeInitError::kOk;
  }

  // Drains the port, then acts if cycle k is ready (or timed out). Call often: every frame, or every tick.
  void poll() {
    protocol::CanFrame frame;
    while (port_.receive(frame)) handle(frame);
    const hal::JointReading r = joint_.read();
    if (r.valid) own_reading_ = r;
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
  // The learner's decision of the node's last act (a copy: the deciding rule's premise and its statistics then;
  // valid false before the first). Read only by host tools (the learning runner's decisions.csv); no frame
  // carries it.
  const core::Decision<Cap>& last_decision() const { return last_decision_; }
  bool learning() const { return learning_ && sync_learning_; }
  // What init() made of the saved image (kEmpty: none, or no storage). On a failure rules and samples are 0:
  // the learner was reset, so nothing of the image is in it (index still says which record was refused).
  const ImageResult& restored() const { return restored_; }
  // True while the storage holds an image init() could not use: kSaveRules is refused until kEraseRules.
  bool keeps_unusable_image() const { return keep_image_; }

  std::uint16_t common_rules() const { return count_rules(false); }
  std::uint16_t specific_rules() const { return count_rules(true); }

 private:
  // Cycles waiting for the rest of their reward horizon.
  struct Pending {
    std::uint32_t cycle = 0;
    std::int32_t reward_sum = 0;
    std::uint8_t rewards = 0;
    std::array<bool, Cap::kNeurons> present{};
    std::array<core::Sample<Cap>, Cap::kNeurons> samples{};
  };

  struct Staged {
    bool open = false;
    std::uint32_t cycle = 0;
    std::array<bool, Cap::kNeurons> present{};
    std::array<core::Sample<Cap>, Cap::kNeurons> samples{};
  };

  void reset_cycles() {
    current_ = Staged{};
    previous_ = Staged{};
    decided_ = false;
    reward_in_ = false;
    feeder_reading_valid_ = false;
    pending_count_ = 0;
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
      case protocol::MessageType::kMotor:
      case protocol::MessageType::kServiceResponse:
      case protocol::MessageType::kStatus:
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
    if (current_.open && sync.cycle == current_.cycle) return;  // a repeated SYNC: nothing new
    if (!current_.open || sync.episode_start || sync.cycle != current_.cycle + 1) {
      // An episode start, the first SYNC heard, or a jump in the cycle count (the plant restarted, or cycles were
      // lost): nothing staged can be paired with a reward any more.
      if (previous_.open) ++counters_.missing_rewards;
      if (current_.open && !sync.episode_start) ++counters_.missing_rewards;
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
    current_ = Staged{};
    current_.open = true;
    current_.cycle = sync.cycle;
    episode_start_ = sync.episode_start;
    sync_learning_ = sync.learning_enabled;
    sync_time_us_ = clock_.now_us();
    feeder_reading_valid_ = false;
    ++counters_.cycles;
  }

  void on_reward(const protocol::CanFrame& frame) {
    protocol::Reward reward;
    if (!decoded(protocol::decode(frame, reward))) return;
    if (!previous_.open || reward.cycle != previous_.cycle) {
      ++counters_.late_frames;
      return;
    }
    close_previous(reward.reward);
    reward_in_ = true;
  }

  void on_sample(const protocol::CanFrame& frame) {
    protocol::Sample s;
    if (!decoded(protocol::decode(frame, s))) return;
    if (s.node == id_ || s.node > profile_.modules) {
      if (s.node != id_) ++counters_.foreign_samples;  // a module this robot does not have
      return;
    }
    Staged* slot = nullptr;
    if (current_.open && protocol::is_cycle(s.cycle, current_.cycle)) slot = &current_;
    else if (previous_.open && protocol::is_cycle(s.cycle, previous_.cycle)) slot = &previous_;
    if (slot == nullptr) {
      ++counters_.late_frames;
      return;
    }
    const auto j = static_cast<std::uint8_t>(s.node - 1);
    core::Sample<Cap> sample;
    sample.neuron = j;
    sample.output = s.output;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      sample.levels[k] = s.inputs[k] == protocol::kAbsentLevel ? core::kAbsent : s.inputs[k];
    }
    slot->samples[j] = sample;
    slot->present[j] = true;
  }

  void on_sensor(const protocol::CanFrame& frame, std::uint8_t node) {
    // This module's own SENSOR is the JointIo's business; the node reads the feeder's when its wiring needs it.
    if (node == id_ || node != feeder_ + 1 || !profile_.needs_feeder_sensor(neuron_)) return;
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

  // Cycle k-1 got its reward. With a reward horizon H of 1 (the seed's reward: the speed over the period after
  // the decision) its samples join the window at once. With H > 1 they wait for the rewards of the next H-1
  // cycles and join with the mean of the H rewards: a decision's effect on the speed outlasts its own period
  // (the followers pass the head's output down the body one period per module), and the mean credits it.
  // A gap in the rewards (a missing REWARD, an episode start) drops the cycles whose horizon it breaks.
  void close_previous(std::int16_t reward) {
    previous_.open = false;
    if (!learning()) {
      pending_count_ = 0;
      return;
    }
    // Feed the waiting cycles; keep those whose rewards are contiguous up to this one.
    std::uint8_t kept = 0;
    for (std::uint8_t i = 0; i < pending_count_; ++i) {
      Pending& p = pending_[i];
      if (p.cycle + p.rewards != previous_.cycle) {
        ++counters_.broken_horizons;
        continue;
      }
      p.reward_sum += reward;
      ++p.rewards;
      if (kept != i) pending_[kept] = p;
      ++kept;
    }
    pending_count_ = kept;
    // At most H-1 cycles wait after a flush, so there is always room (H <= kMaxRewardHorizon).
    if (pending_count_ < kMaxRewardHorizon) {
      Pending& p = pending_[pending_count_++];
      p.cycle = previous_.cycle;
      p.present = previous_.present;
      p.samples = previous_.samples;
      p.reward_sum = reward;
      p.rewards = 1;
    }
    // Oldest first: a cycle whose horizon is complete enters the window.
    kept = 0;
    for (std::uint8_t i = 0; i < pending_count_; ++i) {
      const Pending& p = pending_[i];
      if (p.rewards >= profile_.reward_horizon) {
        add_to_window(p);
        continue;
      }
      if (kept != i) pending_[kept] = p;
      ++kept;
    }
    pending_count_ = kept;
  }

  void add_to_window(const Pending& p) {
    const std::int32_t n = p.rewards;
    // Round half away from zero, so the mean of H equal rewards is that reward.
    const std::int32_t mean = p.reward_sum >= 0 ? (p.reward_sum + n / 2) / n : -((-p.reward_sum + n / 2) / n);
    for (std::uint8_t j = 0; j < profile_.modules; ++j) {
      if (profile_.experience == Experience::kOwn && j != neuron_) continue;
      if (!p.present[j]) {
        ++counters_.missing_samples;
        continue;
      }
      core::Sample<Cap> s = p.samples[j];
      s.reward = static_cast<std::int16_t>(mean);
      if (learner_.add_sample(s) != core::SampleStatus::kOk) ++counters_.rejected_samples;
    }
  }

  // --- Acting -------------------------------------------------------------------------------------------------
  bool own_sensor_in() const { return own_reading_.valid && protocol::is_cycle(own_reading_.cycle, current_.cycle); }

  void try_act() {
    if (!current_.open || decided_) return;
    const bool reward_ready = reward_in_ || episode_start_ || !previous_.open;
    const bool sensors_ready = own_sensor_in() && (!profile_.needs_feeder_sensor(neuron_) || feeder_reading_valid_);
    const bool timed_out = hal::elapsed_us(sync_time_us_, clock_.now_us()) >= profile_.cycle_timeout_us;
    if (!(reward_ready && sensors_ready) && !timed_out) return;
    if (!reward_ready) {
      ++counters_.missing_rewards;
      previous_.open = false;  // its samples are dropped: without the reward they say nothing
    }
    if (!sensors_ready) ++counters_.missing_sensors;
    act();
  }

  core::Levels<Cap> inputs() const {
    core::Levels<Cap> levels = core::absent_levels<Cap>();
    const bool own_ok = own_sensor_in();
    const hal::JointReading& feeder = feeder_ == neuron_ ? own_reading_ : feeder_reading_;
    const bool feeder_ok = feeder_ == neuron_ ? own_ok : feeder_reading_valid_;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (!profile_.input_present(neuron_, k)) continue;
      const InputSpec& in = profile_.inputs[k];
      switch (in.source) {
        case InputSource::kNone: break;
        case InputSource::kFeederOutput: levels[k] = delayed_output(feeder_); break;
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

  // What neuron `j` commanded in cycle k-1 (from its SAMPLE, or this node's own): its output index, or with a
  // step alphabet the phase it stepped to (RobotProfile::target_index); absent if unheard.
  std::uint8_t delayed_output(std::uint8_t j) const {
    // Cycle k-1's samples were moved to the window on REWARD, but the staged copy stays readable until SYNC(k+1).
    const bool consecutive = !episode_start_ && previous_.cycle + 1 == current_.cycle;
    if (!consecutive || !previous_.present[j]) return core::kAbsent;
    const core::Sample<Cap>& s = previous_.samples[j];
    return profile_.target_index(j, s.output, s.levels);
  }

  void act() {
    if (learning()) {
      counters_.learn_units += learner_.learn_slice();
    }
    const core::Levels<Cap> levels = inputs();
    const core::Decision<Cap> d = learner_.decide(neuron_, levels, rng_);
    const std::uint8_t y = d.valid ? d.output : std::uint8_t{0};
    const hal::JointStatus js =
        joint_.set_targets(profile_.alphabet[profile_.target_index(neuron_, y, levels)], current_.cycle);
    if (js == hal::JointStatus::kSendFailed) ++counters_.send_failures;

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
    send(out);

    core::Sample<Cap> mine;
    mine.neuron = neuron_;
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

  void send_status() {
    protocol::StatusSummary s;
    s.node = id_;
    s.state = learning() ? state_ : protocol::NodeState::kLearningOff;
    s.common_rules = common_rules();
    s.specific_rules = specific_rules();
    s.cycle = protocol::cycle_low(current_.cycle);
    send(s);
    if (profile_.error_page_every == 0 || current_.cycle % profile_.error_page_every != 0) return;
    const std::uint32_t page = (current_.cycle / profile_.error_page_every) % 3u;
    const auto sat = [](std::uint32_t v) { return protocol::saturate_counter(v).raw; };
    const hal::CanPortCounters pc = port_.counters();
    if (page == 0) {
      protocol::StatusFrameErrors e;
      e.node = id_;
      e.malformed_frames = sat(counters_.malformed_frames);
      e.unknown_frames = sat(counters_.unknown_frames);
      e.receive_overruns = sat(pc.receive_overruns);
      send(e);
    } else if (page == 1) {
      protocol::StatusLearningErrors e;
      e.node = id_;
      e.missing_rewards = sat(counters_.missing_rewards);
      e.missing_samples = sat(counters_.missing_samples);
      e.table_overflows = sat(learner_.counters().table_full_evictions + learner_.counters().table_full_rejections);
      send(e);
    } else {
      protocol::StatusIoErrors e;
      e.node = id_;
      // Every refused send is already in send_failures (the port's send_dropped counts the same frames).
      e.send_failures = sat(counters_.send_failures);
      e.storage_errors = sat(counters_.storage_errors);
      e.late_frames = sat(counters_.late_frames);
      send(e);
    }
  }

  std::uint16_t count_rules(bool specific) const {
    std::uint32_t n = 0;
    for (std::size_t i = 0; i < learner_.rule_count(); ++i) {
      const core::RuleInfo<Cap> r = learner_.rule(i);
      if (r.law && r.premise.specific() == specific) ++n;
    }
    return static_cast<std::uint16_t>(n > 0xFFFFu ? 0xFFFFu : n);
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
        resp.status = read_param(req.param, resp.value);
        break;
      case protocol::ServiceOp::kWriteParam:
        resp.param = req.param;
        resp.status = write_param(req.param, req.value);
        read_param(req.param, resp.value);
        break;
      case protocol::ServiceOp::kReadRuleSegment: {
        protocol::RuleBytes bytes{};
        resp.status = rule_bytes(req.rule, bytes);
        if (resp.status == protocol::ServiceError::kOk) {
          if (!protocol::make_rule_segment(id_, req.rule, bytes, req.segment, resp).ok()) {
            resp.status = protocol::ServiceError::kNoSuchSegment;
          }
        }
        resp.rule = req.rule;
        resp.segment = req.segment;
        break;
      }
      case protocol::ServiceOp::kSaveRules: resp.status = save_image(resp.rule); break;
      case protocol::ServiceOp::kEraseRules: resp.status = erase_image(resp.rule); break;
    }
    if (resp.status != protocol::ServiceError::kOk) ++counters_.service_errors;
    send(resp);
  }

  // --- Persistence --------------------------------------------------------------------------------------------
  void restore_image() {
    restored_ = ImageResult{};
    restored_.error = ImageError::kEmpty;
    keep_image_ = false;
    if (store_ == nullptr) return;
    restored_ = load_learner_image(*store_, profile_.fingerprint(), learner_);
    if (restored_.ok() || restored_.error == ImageError::kEmpty) return;
    ++counters_.storage_errors;
    keep_image_ = true;
    // Part of it may be in: start from nothing rather than from a mixture, and say that nothing is in.
    learner_.configure(profile_.shape(), profile_.learner, neuron_);
    restored_.rules = 0;
    restored_.samples = 0;
  }

  // The whole table and window in one call. On a module that means erasing and programming a flash sector, which
  // takes far longer than a control period: a service tool saves while the robot stands still.
  protocol::ServiceError save_image(std::uint16_t& rules_saved) {
    rules_saved = 0;
    if (store_ == nullptr) return protocol::ServiceError::kNotPermitted;
    // The storage holds an image this node could not use (another profile, corrupt, ...): it is not replaced
    // by one learned without it. kEraseRules lifts this.
    if (keep_image_) return protocol::ServiceError::kNotPermitted;
    const ImageResult r = save_learner_image(learner_, profile_.fingerprint(), *store_);
    if (!r.ok()) {
      ++counters_.storage_errors;
      return protocol::ServiceError::kStorageFailed;
    }
    rules_saved = r.rules;
    return protocol::ServiceError::kOk;
  }

  // Forgets the saved image; the running learner keeps its rules until the module restarts.
  protocol::ServiceError erase_image(std::uint16_t& rules_saved) {
    rules_saved = 0;
    if (store_ == nullptr) return protocol::ServiceError::kNotPermitted;
    if (store_->erase() != hal::StorageStatus::kOk) {
      ++counters_.storage_errors;
      return protocol::ServiceError::kStorageFailed;
    }
    keep_image_ = false;
    return protocol::ServiceError::kOk;
  }

  void reply_decode_error(const protocol::CanFrame& frame, protocol::CodecResult r) {
    // protocol::error_response echoes the request's parameter, rule and segment, so a client can tell this
    // refusal from a stale response.
    ++counters_.service_errors;
    send(protocol::error_response(id_, frame, protocol::request_error(frame, r)));
  }

  static std::int32_t ratio_to_raw(float x) {
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): x >= 0 (validated parameters), where +0.5 rounds to nearest.
    return static_cast<std::int32_t>(x * static_cast<float>(protocol::kRatioUnitsPerOne) + 0.5f);
  }

  protocol::ServiceError read_param(std::uint8_t id, std::int32_t& value) const {
    const core::LearnerParams& p = learner_.params();
    switch (static_cast<protocol::ParamId>(id)) {
      case protocol::ParamId::kExplorationRate: value = ratio_to_raw(p.exploration); break;
      case protocol::ParamId::kLearningEnabled: value = learning_ ? 1 : 0; break;
      case protocol::ParamId::kAlpha: value = ratio_to_raw(p.alpha); break;
      case protocol::ParamId::kMinSupport: value = p.min_support; break;
      case protocol::ParamId::kBaseDepth: value = p.d0; break;
      case protocol::ParamId::kMaxDepth: value = p.d_max; break;
      case protocol::ParamId::kSliceBudget: value = static_cast<std::int32_t>(p.slice_budget); break;
      case protocol::ParamId::kRuleCount: value = static_cast<std::int32_t>(learner_.rule_count()); break;
      case protocol::ParamId::kCommonRuleCount: value = common_rules(); break;
      case protocol::ParamId::kSpecificRuleCount: value = specific_rules(); break;
      case protocol::ParamId::kWindowFill: value = static_cast<std::int32_t>(learner_.window_size()); break;
      case protocol::ParamId::kProtocolVersion: value = protocol::kProtocolVersion; break;
      case protocol::ParamId::kNodeId: value = id_; break;
      case protocol::ParamId::kDecisionRule: value = p.decision == core::DecisionRule::kOptimistic ? 1 : 0; break;
      case protocol::ParamId::kOptimism: value = ratio_to_raw(p.optimism); break;
      default: return protocol::ServiceError::kUnknownParam;
    }
    return protocol::ServiceError::kOk;
  }

  protocol::ServiceError write_param(std::uint8_t id, std::int32_t value) {
    const protocol::ParamInfo* info = protocol::find_param(id);
    if (info == nullptr) return protocol::ServiceError::kUnknownParam;
    if (!info->writable) return protocol::ServiceError::kReadOnly;
    if (value < info->min || value > info->max) return protocol::ServiceError::kValueOutOfRange;
    if (static_cast<protocol::ParamId>(id) == protocol::ParamId::kLearningEnabled) {
      learning_ = value != 0;
      return protocol::ServiceError::kOk;
    }
    core::LearnerParams p = learner_.params();
    const float ratio = static_cast<float>(value) / static_cast<float>(protocol::kRatioUnitsPerOne);
    switch (static_cast<protocol::ParamId>(id)) {
      case protocol::ParamId::kExplorationRate: p.exploration = ratio; break;
      case protocol::ParamId::kAlpha: p.alpha = ratio; break;
      case protocol::ParamId::kMinSupport: p.min_support = static_cast<std::uint16_t>(value); break;
      case protocol::ParamId::kBaseDepth: p.d0 = static_cast<std::uint8_t>(value); break;
      case protocol::ParamId::kMaxDepth: p.d_max = static_cast<std::uint8_t>(value); break;
      case protocol::ParamId::kSliceBudget: p.slice_budget = static_cast<std::uint32_t>(value); break;
      case protocol::ParamId::kDecisionRule:
        p.decision = value != 0 ? core::DecisionRule::kOptimistic : core::DecisionRule::kBestLaw;
        break;
      case protocol::ParamId::kOptimism: p.optimism = ratio; break;
      default: return protocol::ServiceError::kReadOnly;
    }
    // The learner keeps its window and rules; a parameter set it rejects (d0 > d_max, ...) changes nothing.
    if (!learner_.set_params(p).ok()) return protocol::ServiceError::kValueOutOfRange;
    return protocol::ServiceError::kOk;
  }

  protocol::ServiceError rule_bytes(std::uint16_t index, protocol::RuleBytes& out) const {
    if (index >= learner_.rule_count()) return protocol::ServiceError::kNoSuchRule;
    const core::RuleInfo<Cap> info = learner_.rule(index);
    protocol::RuleRecord rec;
    rec.neuron = info.premise.specific() ? static_cast<std::uint8_t>(info.premise.neuron + 1) : protocol::kRuleCommon;
    rec.output = info.premise.output;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      rec.inputs[k] = info.premise.levels[k] == core::kNone ? protocol::kAbsentLevel : info.premise.levels[k];
    }
    rec.estimate = saturate_i16(info.stats.n == 0 ? 0 : info.stats.sum / static_cast<std::int64_t>(info.stats.n));
    rec.support = info.stats.n;
    rec.spread = spread(info.stats);
    const double p = learner_.p_value(index);
    rec.p_value = static_cast<std::uint16_t>(p >= 1.0 ? 65535.0 : p <= 0.0 ? 0.0 : p * 65535.0 + 0.5);
    rec.law = info.law;
    return protocol::encode_rule_record(rec, out).ok() ? protocol::ServiceError::kOk
                                                        : protocol::ServiceError::kNoSuchRule;
  }

  static std::int16_t saturate_i16(std::int64_t v) {
    if (v > 32767) return 32767;
    if (v < -32767) return -32767;
    return static_cast<std::int16_t>(v);
  }

  static std::uint16_t spread(const core::Stats& s) {
    if (s.n < 2) return 0;
    const double n = static_cast<double>(s.n);
    const double mean = static_cast<double>(s.sum) / n;
    double var = (static_cast<double>(s.sum_sq) - n * mean * mean) / (n - 1.0);
    if (var < 0.0) var = 0.0;
    const double sd = std::sqrt(var);
    // NOLINTNEXTLINE(bugprone-incorrect-roundings): sd >= 0, where +0.5 rounds to nearest.
    return sd >= 65535.0 ? std::uint16_t{65535} : static_cast<std::uint16_t>(sd + 0.5);
  }

  Port& port_;
  Joint& joint_;
  const Clock& clock_;
  Store* store_ = nullptr;
  ImageResult restored_{};
  bool keep_image_ = false;  // the storage holds an image init() could not use (restore_image())
  RobotProfile profile_{};
  Learner learner_{};
  core::Rng rng_{0};
  NodeCounters counters_{};
  protocol::NodeState state_ = protocol::NodeState::kBooting;
  std::uint8_t id_ = 0;
  std::uint8_t neuron_ = 0;
  std::uint8_t feeder_ = 0;
  bool learning_ = true;       // the service parameter
  bool sync_learning_ = true;  // the plant's SYNC flag

  Staged current_{};
  Staged previous_{};
  std::array<Pending, kMaxRewardHorizon> pending_{};
  std::uint8_t pending_count_ = 0;
  bool decided_ = false;
  bool reward_in_ = false;
  bool episode_start_ = false;
  std::uint64_t sync_time_us_ = 0;
  hal::JointReading own_reading_{};
  hal::JointReading feeder_reading_{};
  bool feeder_reading_valid_ = false;
  std::uint8_t last_output_ = 0;
  core::Decision<Cap> last_decision_{};
};

}  // namespace vertebra::app
