// What a module needs to know about the robot it is part of: how many neurons the robot has, how each neuron's
// inputs are wired (the neural circuits, Fig. 3 and Fig. 5, of the paper "Adaptive Locomotion Control System for
// Modular Robots"), the output alphabet (which joint targets each output index stands for), and the learner's
// parameters. Every module of a robot holds the same profile; the module id selects its own neuron. A plain value:
// compiled into an MCU image, or built from a TOML file on the host (sim_host/lockstep/profile_config.*).
//
// Wiring, as in the paper, generalised to N modules. Neuron N_j (module id j, neuron index j-1) has a *feeder*:
// itself for the head N_1, its predecessor N_{j-1} otherwise. Each input slot names what it carries:
//   kFeederOutput  : the feeder's output one control period ago (the snake's N_i, i > 1: the previous neuron's;
//                    the delay is the bus's: it arrives in the feeder's SAMPLE of cycle k-1);
//   kOwnOutput     : the neuron's own output one period ago (the snake head's feedback loop);
//   kOwnAngleH/V   : this module's measured joint angle (the snake head's "bending angle between the head and
//                    the subsequent segment"; the multiped head's own leg position);
//   kFeederAngleH/V: the feeder module's measured leg angles (the multiped's N_i, i > 1: the previous module's),
//                    heard in the feeder's SENSOR frame of cycle k;
//   kGoalBearing   : where the robot's goal lies, seen from the body's heading (this module's SENSOR frame, as
//                    its IMU or compass gives it). Not in the paper: its reward is the speed along the body's own
//                    heading, which pays a robot going round in circles as much as one going somewhere. With a
//                    reward for progress towards a goal, the reward depends on the heading, and a rule can only
//                    predict what it can see: every module reads the bearing by default, so that the rules
//                    that steer are common to all modules (wire_goal_bearing; docs/learning.md).
// Each slot also has a scope: every neuron, the head only, or the followers only. Outside its scope the input is
// absent, so its X predicates are false there (the paper's rule for neuron-specific inputs). The head's inputs
// are slots of their own, not the followers' slots: the head's delayed output is not "the output of the neuron
// before me", and a common rule such as "(x1=a) & (y=a)" (copy the neuron before you, which makes a travelling
// wave) would, applied to the head's own output, freeze the head and with it the whole body.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/quantizer.hpp"
#include "hal/crc32.hpp"
#include "hal/joint_io.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"

namespace vertebra::app {

using Cap = core::NodeCapacity;
static_assert(Cap::kInputs <= protocol::kMaxInputs, "SAMPLE carries at most kMaxInputs levels");
static_assert(Cap::kLevels - 1 <= protocol::kSampleMaxLevel && Cap::kOutputs - 1 <= protocol::kSampleMaxLevel,
              "SAMPLE carries every level and output index in a nibble");
static_assert(Cap::kNeurons <= protocol::kMaxModuleId, "every neuron needs a module id");

enum class InputSource : std::uint8_t {
  kNone = 0,
  kFeederOutput,
  kOwnOutput,
  kOwnAngleH,
  kOwnAngleV,
  kFeederAngleH,
  kFeederAngleV,
  kGoalBearing,
};

enum class InputScope : std::uint8_t { kAll = 0, kHead, kFollowers };

struct InputSpec {
  InputSource source = InputSource::kNone;
  InputScope scope = InputScope::kAll;
  // Real value -> level. For the output sources the level is the output index itself and this is unused.
  core::Quantizer<Cap::kLevels> quantizer{};
};

enum class ProfileError : std::uint8_t {
  kOk = 0,
  kNoModules,
  kTooManyModules,
  kNoOutputs,
  kTooManyOutputs,
  kBadTarget,         // an alphabet entry is not finite or beyond pi rad
  kBadInput,          // a present input without a valid quantizer, or kFeederOutput with too many outputs
  kBadLearnerParams,
  kBadTimeout,
  kBadRewardHorizon,
  kBadPhases,
};

// Longest reward horizon a module supports (it keeps H-1 rewarded cycles waiting).
inline constexpr std::uint8_t kMaxRewardHorizon = 6;

constexpr const char* to_string(ProfileError e) {
  switch (e) {
    case ProfileError::kOk: return "ok";
    case ProfileError::kNoModules: return "the robot has no modules";
    case ProfileError::kTooManyModules: return "more modules than the firmware's neuron capacity";
    case ProfileError::kNoOutputs: return "the output alphabet is empty";
    case ProfileError::kTooManyOutputs: return "the output alphabet exceeds the firmware's output capacity";
    case ProfileError::kBadTarget: return "an output's joint target is not a finite angle within +/-pi rad";
    case ProfileError::kBadInput: return "an input has no valid quantizer (or more levels than the capacity)";
    case ProfileError::kBadLearnerParams: return "the learner parameters are invalid";
    case ProfileError::kBadTimeout: return "the cycle timeout must be positive";
    case ProfileError::kBadRewardHorizon: return "the reward horizon must be 1..kMaxRewardHorizon periods";
    case ProfileError::kBadPhases:
      return "a step alphabet needs 2 to the output capacity phases, no more outputs than phases, a phase input "
             "(an output source) for every neuron, a phase advance of at least 1 and a phase lag of at least 0, "
             "both below the phases";
  }
  return "invalid profile error";
}

// What an output index stands for: a target angle (kLevels, the paper's quantized outputs), or a phase of one
// oscillation whose targets the alphabet lists in order (kCycle: index p + 1 is the phase after p, modulo the size).
// kStep ("wave steps"): output index d is a deviation from continuing the travelling wave. The alphabet lists
// the targets of `phases` phases of one oscillation (the cycle alphabet's). Every neuron has a phase input, its
// output-source slot: a follower hears its feeder's last phase, the head its own. Its next phase is that phase,
// plus one for the head (its oscillation goes on; a follower's wave goes on by copying), plus
// step_deviation(d) = 0, +1, -1, +2, -2, ... So "(y=0)" means "continue the wave" for every neuron alike: one
// rule common to all modules, at every phase, instead of one rule per phase and neuron (docs/learning.md).
enum class AlphabetKind : std::uint8_t { kLevels = 0, kCycle, kStep };

// kStep: the phase step that output d stands for, besides the wave's own: 0, +1, -1, +2, -2, ...
constexpr int step_deviation(std::uint8_t d) { return d % 2 == 1 ? (d + 1) / 2 : -(d / 2); }

// kStep with turns (RobotProfile::turn_outputs = 2): two outputs after the deviations, "turn left" and "turn
// right". A neuron that outputs one skips a phase (deviation +1) while the phase it is at has a horizontal target
// of that turn's sign, and continues the wave otherwise: the bend or leg stroke on one side is cut short, and the
// body turns. Scripted on the head, each turns snake6 by about 15 rad and multiped6 by about 1 rad in 20 s
// (tests/integration/turn_outputs_test.cpp). Learned, one rule "(bearing = left) & (y = turn left)" says when to
// steer, where the plain deviations need one rule per phase and side.
enum class Turn : std::uint8_t { kLeft = 0, kRight = 1 };

// Whose samples a module learns from: every module's (kPooled, the paper's pooled experience, from which the
// rules common to all modules come) or its own alone (kOwn: the ablation that measures what pooling is worth,
// docs/comparison.md). A module hears its peers' SAMPLE frames either way: the feeder's carries its phase input.
enum class Experience : std::uint8_t { kPooled = 0, kOwn };

struct RobotProfile {
  std::uint8_t modules = 0;  // neurons; module ids 1..modules
  std::uint8_t outputs = 0;  // output alphabet size
  AlphabetKind alphabet_kind = AlphabetKind::kLevels;
  std::uint8_t phases = 0;   // kStep: the phases the alphabet lists (2..kOutputs; deviations <= phases)
  // kStep: 0, or 2 when the last two outputs are the turns (Turn); the deviations are the outputs before them.
  std::uint8_t turn_outputs = 0;
  std::int8_t turn_deviation = 0;  // the step a turn takes on its side: +1 skips, -1 would hold
  // The sign of the horizontal target at which "turn left" takes its step, so that the body turns
  // counterclockwise seen from above: it depends on how the body's joints are mounted (sim_host/snake.cpp,
  // multiped.cpp), and a test fixes it.
  std::int8_t left_sign = 1;
  std::array<hal::JointTargets, Cap::kOutputs> alphabet{};
  std::array<InputSpec, Cap::kInputs> inputs{};
  core::LearnerParams learner{};
  // How long after SYNC(k) a module waits for REWARD(k-1) and its SENSOR(k) before it acts anyway (counting
  // what was missing). The plant waits longer than this for MOTOR(k).
  std::uint32_t cycle_timeout_us = 20000;
  // Rewards a decision is credited with: the mean forward speed over the H periods from its own on (1 = the
  // paper's reward, the speed over the period that follows the decision). See reward_horizon.hpp.
  std::uint8_t reward_horizon = 3;
  // A STATUS summary goes out every cycle; one of the error pages every `error_page_every` cycles.
  std::uint8_t error_page_every = 10;
  Experience experience = Experience::kPooled;
  // kStep: how the wave goes on. A head that continues it moves on `phase_advance` phases a period; a follower
  // that continues it takes its feeder's last phase + phase_advance - phase_lag, so that it lags its feeder by
  // `phase_lag` phases. The wave is then one of phase_advance / (P T) Hz and 2 pi phase_lag / P rad per joint
  // (T the control period). With the defaults, 1 and 1, a phase step is one period in time and one joint along
  // the body, which ties the frequency to the lag; other values set them apart (snake_step_wave).
  std::uint8_t phase_advance = 1;
  std::uint8_t phase_lag = 1;
  // The body's start-up: the samples of the first `warmup_cycles` cycles of an episode (from its start, or from
  // the first SYNC a node hears) are not learned from; the modules act on the rules they have meanwhile. A change
  // the head makes reaches the tail only after as many periods as the body has joints, so on a long body the
  // first samples score a wave that is not there yet (snake_step_wave). 0: every sample counts.
  std::uint16_t warmup_cycles = 0;

  // The feeder of neuron `neuron` (0-based).
  static constexpr std::uint8_t feeder(std::uint8_t neuron) {
    return neuron == 0 ? std::uint8_t{0} : static_cast<std::uint8_t>(neuron - 1);
  }

  static constexpr bool is_output_source(InputSource s) {
    return s == InputSource::kFeederOutput || s == InputSource::kOwnOutput;
  }

  constexpr bool input_present(std::uint8_t neuron, std::size_t k) const {
    if (inputs[k].source == InputSource::kNone) return false;
    switch (inputs[k].scope) {
      case InputScope::kAll: return true;
      case InputScope::kHead: return neuron == 0;
      case InputScope::kFollowers: return neuron != 0;
    }
    return false;
  }

  // Does neuron `neuron` need the feeder's SENSOR frame (another module's angles)?
  constexpr bool needs_feeder_sensor(std::uint8_t neuron) const {
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (!input_present(neuron, k)) continue;
      const InputSource s = inputs[k].source;
      if ((s == InputSource::kFeederAngleH || s == InputSource::kFeederAngleV) && feeder(neuron) != neuron) {
        return true;
      }
    }
    return false;
  }

  // What neuron `neuron` sees on input slot k: absent outside the slot's scope; for an output source the output
  // index itself (one level per output); otherwise the slot's quantizer. network() and shape() both read it.
  constexpr core::Quantizer<Cap::kLevels> input_quantizer(std::uint8_t neuron, std::size_t k) const {
    if (!input_present(neuron, k)) return core::Quantizer<Cap::kLevels>::absent();
    if (is_output_source(inputs[k].source)) {
      const std::uint8_t levels = target_count();
      return core::Quantizer<Cap::kLevels>::uniform(-0.5f, static_cast<float>(levels) - 0.5f, levels);
    }
    return inputs[k].quantizer;
  }

  // Entries of the alphabet: one per output, or with kStep one per phase. An output-source input carries one of
  // them (the entry the feeder, or the neuron itself, commanded).
  constexpr std::uint8_t target_count() const { return alphabet_kind == AlphabetKind::kStep ? phases : outputs; }

  // kStep: the input slot that holds neuron `neuron`'s phase input (its output-source slot), or kNoSlot.
  static constexpr std::size_t kNoSlot = 0xFF;
  constexpr std::size_t phase_slot(std::uint8_t neuron) const {
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (input_present(neuron, k) && is_output_source(inputs[k].source)) return k;
    }
    return kNoSlot;
  }

  // The alphabet entry neuron `neuron` commands with output y seeing `levels`: y itself, or with kStep its phase
  // input (phase 0 when unheard), plus the wave's own step (phase_advance for a neuron whose phase input is its
  // own output, the head; phase_advance - phase_lag for a follower), plus step_deviation(y), modulo the phases.
  constexpr std::uint8_t target_index(std::uint8_t neuron, std::uint8_t y, const core::Levels<Cap>& levels) const {
    if (alphabet_kind != AlphabetKind::kStep || phases == 0) return y;
    const std::size_t k = phase_slot(neuron);
    const std::uint8_t from = k == kNoSlot || levels[k] == core::kAbsent ? std::uint8_t{0} : levels[k];
    const bool own = k != kNoSlot && inputs[k].source == InputSource::kOwnOutput;
    const int wave = own ? phase_advance : phase_advance - phase_lag;
    const int deviation = y < deviations() ? step_deviation(y) : turn_step(y - deviations(), from);
    const int p = phases;
    return static_cast<std::uint8_t>(((from + wave + deviation) % p + p) % p);
  }

  // kStep: the outputs that are deviations (the rest are turns).
  constexpr std::uint8_t deviations() const { return static_cast<std::uint8_t>(outputs - turn_outputs); }

  // kStep: the deviation of turn `turn` (0 left, 1 right) taken at phase `from`: turn_deviation while that
  // phase's target bends the joint to the turn's side, 0 (continue) while it bends the other way or not at all.
  constexpr int turn_step(int turn, std::uint8_t from) const {
    if (from >= phases) return 0;
    const float h = alphabet[from].horizontal * static_cast<float>(left_sign);
    const bool to_side = turn == static_cast<int>(Turn::kLeft) ? h > 0.0f : h < 0.0f;
    return to_side ? turn_deviation : 0;
  }

  static constexpr float reward_scale() { return 1.0f / static_cast<float>(protocol::kSpeedUnitsPerMps); }

  // The rule engine's view of the robot: every neuron with its inputs (absent where not wired) and outputs.
  constexpr core::NetworkConfig<Cap> network() const {
    core::NetworkConfig<Cap> net{};
    net.neurons = modules;
    net.reward_scale = reward_scale();
    for (std::uint8_t j = 0; j < modules && j < Cap::kNeurons; ++j) {
      net.neuron[j].outputs = outputs;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) net.neuron[j].inputs[k] = input_quantizer(j, k);
    }
    return net;
  }

  // What the learner needs of network(): each neuron's output count and input levels. Small enough for a
  // module's stack, where network() (every neuron's quantizers, 5.5 KB) is not.
  constexpr core::NetworkShape<Cap> shape() const {
    core::NetworkShape<Cap> s{};
    s.neurons = modules;
    s.reward_scale = reward_scale();
    for (std::uint8_t j = 0; j < modules && j < Cap::kNeurons; ++j) {
      s.neuron[j].outputs = outputs;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) s.neuron[j].levels[k] = input_quantizer(j, k).levels();
    }
    return s;
  }

  [[nodiscard]] constexpr ProfileError validate() const {
    if (modules == 0) return ProfileError::kNoModules;
    if (modules > Cap::kNeurons) return ProfileError::kTooManyModules;
    if (outputs == 0) return ProfileError::kNoOutputs;
    if (outputs > Cap::kOutputs) return ProfileError::kTooManyOutputs;
    if (alphabet_kind == AlphabetKind::kStep) {
      if (phases < 2 || phases > Cap::kOutputs || turn_outputs > outputs || deviations() > phases ||
          (turn_outputs != 0 && turn_outputs != 2) || turn_deviation < -1 || turn_deviation > 1 ||
          phase_advance < 1 || phase_advance >= phases || phase_lag >= phases) {
        return ProfileError::kBadPhases;
      }
      for (std::uint8_t j = 0; j < modules; ++j) {
        if (phase_slot(j) == kNoSlot) return ProfileError::kBadPhases;
      }
    }
    for (std::uint8_t y = 0; y < target_count(); ++y) {
      if (!angle_ok(alphabet[y].horizontal) || !angle_ok(alphabet[y].vertical)) return ProfileError::kBadTarget;
    }
    for (const InputSpec& in : inputs) {
      if (in.source == InputSource::kNone) continue;
      if (is_output_source(in.source)) {
        if (target_count() > Cap::kLevels) return ProfileError::kBadInput;
        continue;
      }
      if (!in.quantizer.present() || in.quantizer.validate() != core::ConfigError::kOk) {
        return ProfileError::kBadInput;
      }
    }
    if (!core::validate<Cap>(learner).ok()) return ProfileError::kBadLearnerParams;
    if (learner.first_root >= outputs) return ProfileError::kBadLearnerParams;
    // The quantizers are checked above; this checks the counts against the capacity without building network().
    if (!shape().validate().ok()) return ProfileError::kBadInput;
    if (cycle_timeout_us == 0) return ProfileError::kBadTimeout;
    if (reward_horizon < 1 || reward_horizon > kMaxRewardHorizon) return ProfileError::kBadRewardHorizon;
    return ProfileError::kOk;
  }

  // A CRC-32 of everything that gives a saved rule or sample its meaning: the modules, the output alphabet (what
  // each output index stands for), the inputs (source, scope, quantizer) and the reward horizon (what a reward
  // credits). A learner image (learner_image.hpp) records it, and a module refuses an image made under another
  // profile. The learner's parameters are not in it: they may change between saves (a restored learner re-tests
  // its rules under the current ones).
  constexpr std::uint32_t fingerprint() const {
    hal::Crc32 crc;
    crc.add_u8(modules);
    crc.add_u8(outputs);
    crc.add_u8(static_cast<std::uint8_t>(alphabet_kind));
    crc.add_u8(phases);
    // Only when not the defaults, so that an image saved before the wave step existed still matches its profile.
    if (alphabet_kind == AlphabetKind::kStep && (phase_advance != 1 || phase_lag != 1)) {
      crc.add_u8(phase_advance);
      crc.add_u8(phase_lag);
    }
    for (std::uint8_t y = 0; y < target_count() && y < Cap::kOutputs; ++y) {
      crc.add_f32(alphabet[y].horizontal);
      crc.add_f32(alphabet[y].vertical);
    }
    for (const InputSpec& in : inputs) {
      crc.add_u8(static_cast<std::uint8_t>(in.source));
      crc.add_u8(static_cast<std::uint8_t>(in.scope));
      if (in.source == InputSource::kNone || is_output_source(in.source)) continue;
      const core::Quantizer<Cap::kLevels>& q = in.quantizer;
      crc.add_u8(static_cast<std::uint8_t>(q.kind()));
      crc.add_u8(q.levels());
      if (q.kind() == core::QuantizerKind::kUniform) {
        crc.add_f32(q.lo());
        crc.add_f32(q.hi());
      } else {
        for (std::size_t i = 0; i + 1 < q.levels(); ++i) crc.add_f32(q.threshold(i));
      }
    }
    crc.add_u8(reward_horizon);
    return crc.value();
  }

 private:
  static constexpr bool angle_ok(float a) { return a == a && a >= -3.1415f && a <= 3.1415f; }
};

// Field-wise equality of profiles, floats compared by their bits (so -0 differs from +0 and a NaN equals only
// the same NaN): what "the same profile" means for a copy that must make a module learn exactly as the original
// does, such as a decoded provisioning record (provisioning_record.hpp). Every array entry counts, used or not.
constexpr bool same_bits(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

constexpr bool same_quantizer(const core::Quantizer<Cap::kLevels>& a, const core::Quantizer<Cap::kLevels>& b) {
  // kind() and levels() also tell an overflowed thresholds quantizer (levels 0) from every other state.
  if (a.kind() != b.kind() || a.levels() != b.levels() || !same_bits(a.lo(), b.lo()) || !same_bits(a.hi(), b.hi())) {
    return false;
  }
  for (std::size_t i = 0; i + 1 < Cap::kLevels; ++i) {
    if (!same_bits(a.threshold(i), b.threshold(i))) return false;
  }
  return true;
}

constexpr bool same_learner_params(const core::LearnerParams& a, const core::LearnerParams& b) {
  return same_bits(a.alpha, b.alpha) && a.min_support == b.min_support && a.d0 == b.d0 && a.d_max == b.d_max &&
         a.test == b.test && same_bits(a.exploration, b.exploration) &&
         a.min_decision_length == b.min_decision_length && a.min_decision_inputs == b.min_decision_inputs &&
         a.decision == b.decision && same_bits(a.optimism, b.optimism) && a.slice_budget == b.slice_budget &&
         a.sample_work_in_budget == b.sample_work_in_budget && a.window == b.window &&
         a.fixed_threshold == b.fixed_threshold && a.threshold == b.threshold &&
         a.retrial_samples == b.retrial_samples && a.first_root == b.first_root;
}

constexpr bool same_profile(const RobotProfile& a, const RobotProfile& b) {
  if (a.modules != b.modules || a.outputs != b.outputs || a.alphabet_kind != b.alphabet_kind || a.phases != b.phases ||
      a.turn_outputs != b.turn_outputs || a.turn_deviation != b.turn_deviation || a.left_sign != b.left_sign) {
    return false;
  }
  for (std::size_t y = 0; y < Cap::kOutputs; ++y) {
    if (!same_bits(a.alphabet[y].horizontal, b.alphabet[y].horizontal) ||
        !same_bits(a.alphabet[y].vertical, b.alphabet[y].vertical)) {
      return false;
    }
  }
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    if (a.inputs[k].source != b.inputs[k].source || a.inputs[k].scope != b.inputs[k].scope ||
        !same_quantizer(a.inputs[k].quantizer, b.inputs[k].quantizer)) {
      return false;
    }
  }
  return same_learner_params(a.learner, b.learner) && a.cycle_timeout_us == b.cycle_timeout_us &&
         a.reward_horizon == b.reward_horizon && a.error_page_every == b.error_page_every &&
         a.experience == b.experience && a.phase_advance == b.phase_advance && a.phase_lag == b.phase_lag &&
         a.warmup_cycles == b.warmup_cycles;
}

// The learner settings both robots start from (docs/learning.md has the measurements behind them):
// - decisions are optimistic (DecisionRule::kOptimistic, optimism 1) over the laws and the base rules, with
//   d0 = 3 so that every "one predicate & (y=c)" rule is a base rule: a neuron compares every output in its
//   context, including outputs no law speaks for yet, and the bonus tries again the ones it has tried little.
//   Deciding by laws alone settles on whatever conventions the modules' first laws create;
// - so no separate exploration rate: the optimistic bound explores, and random outputs would be noise in
//   everyone's shared reward;
// - a rule decides only when it reads an input (min_decision_inputs 1, min_decision_length 2): "(y=c)" or
//   "(i=j) & (y=c)", one output briefly better on average, would otherwise become the neuron's default action
//   and freeze the body in one pose;
// - min_support 3: a law needs only a few samples on each side;
// - a decision is credited with the mean speed over 3 periods (RobotProfile::reward_horizon) because its effect
//   travels down the body.
constexpr core::LearnerParams tuned_learner() {
  core::LearnerParams l{};
  l.decision = core::DecisionRule::kOptimistic;
  l.optimism = 1.0f;
  l.d0 = 3;
  l.exploration = 0.0f;
  l.min_support = 3;
  l.min_decision_length = 2;
  l.min_decision_inputs = 1;
  l.slice_budget = 65536;
  return l;
}

// The learner settings of the step alphabet (docs/learning.md, "Settings and why", has the measurements):
// - a rule decides with no input predicate (min_decision_inputs 0, min_decision_length 1): "(y=0)", continue
//   the wave, is the whole gait, and a root;
// - d0 = 2: only the roots "(y=d)" are base rules; a rule with premises decides once it is a law, i.e. once it
//   predicts a higher reward than its generalisations (the paper's semantics);
// - optimistic decisions with c = 2: a neuron compares the deviations by estimate + 2 sd / sqrt(n);
// - a 2,048-sample window (about 40 s of snake6): the estimates forget a policy the modules have left;
// - reward horizon 6 (kStepRewardHorizon): one period of the wave's oscillation, so the credit does not depend
//   on the phase a decision was taken at.
constexpr core::LearnerParams step_learner() {
  core::LearnerParams l = tuned_learner();
  l.d0 = 2;
  l.optimism = 2.0f;
  l.min_decision_inputs = 0;
  l.min_decision_length = 1;
  l.window = 2048;
  return l;
}
inline constexpr std::uint8_t kStepRewardHorizon = 6;

// The goal bearing on input slot `slot`, in `bins` equal sectors of the circle centred on "straight ahead" (an
// odd count has a middle bin for "on course"); bins = 0 leaves the slot empty. Every module reads it by default
// (kAll), each from its own SENSOR frame: the reward depends on the heading, so every module's rules must be able
// to see it, and a rule such as "(bearing = left) & (y = turn left)" is then common to all modules and learned
// from all their samples. Read by the head alone (kHead), the bearing explains the pay to one neuron, and the
// followers' estimates of the wave fall whenever the body faces away from the goal (docs/learning.md).
constexpr void wire_goal_bearing(RobotProfile& p, std::size_t slot, std::uint8_t bins,
                                 InputScope scope = InputScope::kAll) {
  if (bins == 0 || slot >= Cap::kInputs) return;
  constexpr float kPi = 3.14159265358979f;
  p.inputs[slot].source = InputSource::kGoalBearing;
  p.inputs[slot].scope = scope;
  p.inputs[slot].quantizer = core::Quantizer<Cap::kLevels>::uniform(-kPi, kPi, bins);
}

// Who reads the goal bearing, wherever `p` wires it (no change if it wires none).
constexpr void set_bearing_scope(RobotProfile& p, InputScope scope) {
  for (InputSpec& in : p.inputs) {
    if (in.source == InputSource::kGoalBearing) in.scope = scope;
  }
}

// The paper's snake wiring (Fig. 3): x1 = the previous neuron's delayed output (followers), x2 = the head's own
// delayed output. The head's bending angle, x3, is the profile's to quantize.
constexpr void wire_snake(RobotProfile& p) {
  p.inputs[0].source = InputSource::kFeederOutput;
  p.inputs[0].scope = InputScope::kFollowers;
  p.inputs[1].source = InputSource::kOwnOutput;
  p.inputs[1].scope = InputScope::kHead;
}

// The paper's multiped wiring (Fig. 5): x1, x2 = the previous module's leg angles, swing and lift (followers);
// x3, x4 = the head module's own (head only).
constexpr void wire_multiped(RobotProfile& p, const core::Quantizer<Cap::kLevels>& swing_q,
                             const core::Quantizer<Cap::kLevels>& lift_q) {
  const InputSource sources[4] = {InputSource::kFeederAngleH, InputSource::kFeederAngleV, InputSource::kOwnAngleH,
                                  InputSource::kOwnAngleV};
  for (std::size_t k = 0; k < 4 && k < Cap::kInputs; ++k) {
    p.inputs[k].source = sources[k];
    p.inputs[k].scope = k < 2 ? InputScope::kFollowers : InputScope::kHead;
    p.inputs[k].quantizer = k % 2 == 0 ? swing_q : lift_q;
  }
}

// The paper's snake (Fig. 3): one neuron per joint. x1 = the previous neuron's delayed output (followers); x2 = the
// head's own delayed output and x3 = its bending angle (head only). The alphabet is `levels` horizontal targets
// evenly spread over [-amplitude, amplitude] with the vertical joint held at 0; the output levels are x1's and
// x2's levels. The bending-angle bins are centred on the targets and on the midpoints between them
// (2*levels-1 bins): the servo is still moving when the angle is sampled, so whether the joint sits on its last
// target or between two targets tells the head which way it is bending, which its own last output alone
// cannot (a sweep 0,1,2,3,4,3,2,1 passes each inner level both ways).
constexpr RobotProfile snake_profile(std::uint8_t joints, std::uint8_t levels = 3, float amplitude = 0.8f) {
  RobotProfile p{};
  p.learner = tuned_learner();
  p.modules = joints;
  p.outputs = levels;
  for (std::uint8_t y = 0; y < levels && y < Cap::kOutputs; ++y) {
    const float t = levels > 1 ? static_cast<float>(y) / static_cast<float>(levels - 1) : 0.5f;
    p.alphabet[y] = {-amplitude + 2.0f * amplitude * t, 0.0f};
  }
  wire_snake(p);
  p.inputs[2].source = InputSource::kOwnAngleH;
  p.inputs[2].scope = InputScope::kHead;
  const auto bins = static_cast<std::uint8_t>(2 * levels - 1);
  const float half_bin = levels > 1 ? amplitude / static_cast<float>(levels - 1) / 2.0f : amplitude;
  p.inputs[2].quantizer = core::Quantizer<Cap::kLevels>::uniform(-amplitude - half_bin, amplitude + half_bin,
                                                                  bins <= Cap::kLevels ? bins : std::uint8_t{Cap::kLevels});
  return p;
}

// Sine for the cycle alphabets, in constexpr form (no <cmath> on the target). Range reduction to [-pi, pi], then
// to [-pi/2, pi/2] by sin(pi - x) = sin(x), and a Taylor series to x^13, whose truncation error there is below
// 1e-9: what is left is float rounding (a few 1e-7 over several turns), far under a servo's resolution.
constexpr float cycle_sin(float x) {
  constexpr float kPi = 3.14159265358979f;
  while (x > kPi) x -= 2.0f * kPi;
  while (x < -kPi) x += 2.0f * kPi;
  if (x > kPi / 2.0f) x = kPi - x;
  if (x < -kPi / 2.0f) x = -kPi - x;
  float term = x;
  float sum = x;
  for (int n = 1; n <= 6; ++n) {
    term *= -x * x / static_cast<float>((2 * n) * (2 * n + 1));
    sum += term;
  }
  return sum;
}

// The phase of output index p of a `steps`-step cycle alphabet, in rad.
constexpr float cycle_phase(std::uint8_t p, std::uint8_t steps) {
  return 2.0f * 3.14159265358979f * static_cast<float>(p) / static_cast<float>(steps);
}

// The snake with a *cycle* alphabet: output index p stands for the horizontal target A sin(2 pi p / P), one of
// P phases of one oscillation. The index names the phase, not just the angle: the levels alphabet's index names
// the angle only, and a neuron whose input is its own last output cannot tell from that angle whether the joint
// is on its way out or back (a sweep 0,1,2,3,4,3,2,1 passes each inner level both ways), so no rule
// "(x2=a) & (y=b)" can make a full oscillation out of it. With the phase as the symbol, "advance by one" is a
// single consistent rule at every phase (the head's oscillator), and "(x1=a) & (y=a)", copying the previous
// neuron's last phase, makes a travelling wave with a lag of 2 pi / P per joint (docs/learning.md has the
// measured speeds). The head keeps the paper's bending-angle input, in `angle_bins` bins over [-A, A] (0: none),
// and x4 = the goal bearing in `bearing_bins` bins (0: none; wire_goal_bearing).
constexpr RobotProfile snake_cycle_profile(std::uint8_t joints, std::uint8_t steps = 6, float amplitude = 1.0f,
                                           std::uint8_t angle_bins = 3, std::uint8_t bearing_bins = 0) {
  RobotProfile p{};
  p.learner = tuned_learner();
  p.modules = joints;
  p.outputs = steps;
  p.alphabet_kind = AlphabetKind::kCycle;
  for (std::uint8_t y = 0; y < steps && y < Cap::kOutputs; ++y) {
    p.alphabet[y] = {amplitude * cycle_sin(cycle_phase(y, steps)), 0.0f};
  }
  wire_snake(p);
  if (angle_bins > 0) {
    p.inputs[2].source = InputSource::kOwnAngleH;
    p.inputs[2].scope = InputScope::kHead;
    p.inputs[2].quantizer = core::Quantizer<Cap::kLevels>::uniform(-amplitude, amplitude, angle_bins);
  }
  wire_goal_bearing(p, 3, bearing_bins);
  return p;
}

// RobotProfile::left_sign of the simulated bodies (tests/integration/turn_outputs_test.cpp drives each turn and
// checks the way the body goes).
inline constexpr std::int8_t kSnakeLeftSign = -1;
inline constexpr std::int8_t kMultipedLeftSign = 1;

// kStep: appends the two turn outputs (Turn) after the deviations, if the capacity has room for them.
constexpr void add_turns(RobotProfile& p, std::int8_t deviation, std::int8_t left_sign) {
  if (static_cast<std::size_t>(p.outputs) + 2 > Cap::kOutputs) return;
  p.outputs = static_cast<std::uint8_t>(p.outputs + 2);
  p.turn_outputs = 2;
  p.turn_deviation = deviation;
  p.left_sign = left_sign;
}

// The step alphabet's wave for a snake of `joints` joints, the defaults of its robot file's [neurons] table.
// A phase step of the wave is one control period in time and one joint along the body, so the phase count P sets
// both the frequency and the phase lag: P = 6 is a wave of 1.67 Hz and 1.05 rad per joint, close to the best
// serpenoid of a short snake's sweep. A long snake's best serpenoid is a smaller, slower wave (0.4 rad at 1.5 Hz
// and 0.6 rad per joint from 16 segments on), and on it the turn outputs break the wave in many places at once.
// So from kLongSnakeJoints joints on the default is P = 8 (1.25 Hz, 0.79 rad per joint) with 0.7 rad bends and
// no turn outputs: on tuning seeds snake12, 16 and 24 then made 63%, 54% and 35% of their reference gaits,
// against 55%, 22% and 9% with the short snake's wave (docs/learning.md, "A long snake's wave").
// A long snake also keeps a window of 4,096 samples instead of 2,048. The window is pooled, one sample per module
// and cycle, so 2,048 samples hold 41 s of snake6 but 9 s of snake24: a deviation the modules have not chosen for
// 9 s leaves it, its rule has fewer than two samples again, and the optimistic decision makes every module try it
// at once, which breaks the wave. With 4,096, snake16 and 24 made 64% and 49% on tuning seeds 1001-1020 instead of
// 47% and 34%, snake12 74% instead of 63% on 1001-1010.
// The wave step keeps RobotProfile's defaults (phase_advance and phase_lag 1). The faster wave that 2 and 1 make
// (2.5 Hz, 0.79 rad per joint) is 95-99% of snake24's reference scripted, but learned towards a goal snake24 made
// 14% of it towards the goal against 27% with this wave, on tuning seeds (docs/learning.md, "A faster wave for a
// long snake: the wave step").
// A long snake also waits out its start-up (RobotProfile::warmup_cycles) for as many cycles as it has joints plus
// one reward horizon: the wave that "(y=0)" starts at the head reaches the tail only after a period per joint,
// and the first trial of "(y=0)", scored on a body that is still straight, had put the wave below every
// deviation until its samples left the window. And it re-tries a rule once tried every kLongSnakeRetrialCycles
// cycles (LearnerParams::retrial_samples, that many cycles of its joints' samples) rather than once a window,
// which the pooled samples of many joints make a short time (18 s for snake24). With both (and 360 cycles, about a
// short snake's window at the 0.1 s period), snake24 made 55% (quartiles 53-56%) of its reference on tuning
// seeds, 16 runs of 20 at half of it, in 11 s, against 49% (31-51%), 8 runs, 28 s with neither (docs/learning.md,
// "A long body's start-up").
// And a long snake has seven deviations, 0, +1, -1, +2, -2, +3 and -3 (snake_step_deviations), where a short one
// has five: every module taking +1 is the wave at twice the frequency (2.5 Hz, 95-99% of snake24's reference
// scripted) and every module taking -3 the same wave tail first, so the body can go fast either way. With five,
// the fast wave had no reverse, and a body that faced away from the goal left it for the slow reverse wave (-2),
// whose ceiling is about 59% of snake24's reference; with seven, snake24 made 75% (quartiles 47-87%) of its
// reference on tuning seeds, against 55% (53-56%), and 54% (46-90%) on the reported seeds, where its runs split
// between the fast waves and the slow ones (docs/learning.md, "A long snake goes fast both ways").
// And a long snake starts on the fast wave: its learner's first root is +1's (kLongSnakeFirstRoot,
// LearnerParams::first_root), so the modules run the fast wave through the start-up and its first trial scores it
// on a body it has reached from head to tail, where "(y=0)" first had made the slow wave the one every later trial
// was measured against. With that and a re-trial period of 600 cycles instead of 360, snake24 reached half its
// reference in 13 s instead of 16 s on the reported seeds, and made 60% (56-97%) of it against 54% (46-90%)
// (docs/learning.md, "A long snake starts on its fast wave").
struct SnakeStepWave {
  std::uint8_t steps;
  float amplitude;
  bool turns;
  std::uint32_t window;           // core::LearnerParams::window
  std::uint16_t warmup_cycles;    // RobotProfile::warmup_cycles
  std::uint32_t retrial_samples;  // core::LearnerParams::retrial_samples
  std::uint8_t first_root;        // core::LearnerParams::first_root
};
inline constexpr std::uint8_t kLongSnakeJoints = 10;
// The step alphabet's default deviations, a short snake's and the multiped's: 0, +1, -1, +2 and -2.
inline constexpr std::uint8_t kStepDeviations = 5;
inline constexpr std::uint32_t kLongSnakeRetrialCycles = 600;
// The output of +1, every module's fast wave (step_deviation(1)).
inline constexpr std::uint8_t kLongSnakeFirstRoot = 1;
constexpr SnakeStepWave snake_step_wave(std::uint8_t joints) {
  if (joints >= kLongSnakeJoints) {
    return {8, 0.7f, false, 4096, static_cast<std::uint16_t>(joints + kStepRewardHorizon),
            kLongSnakeRetrialCycles * joints, kLongSnakeFirstRoot};
  }
  return {6, 1.0f, true, 2048, 0, 0, 0};
}
// The default deviations of a snake's step alphabet of `steps` phases: for a long snake steps - 1, every one but
// the last in the order 0, +1, -1, ... (for an even P, the jump by half an oscillation, which aliases the wave);
// for a short one kStepDeviations, at most the phases.
constexpr std::uint8_t snake_step_deviations(std::uint8_t joints, std::uint8_t steps) {
  if (joints >= kLongSnakeJoints) return static_cast<std::uint8_t>(steps - 1);
  return steps < kStepDeviations ? steps : kStepDeviations;
}

// The snake with the *step* alphabet (the default): the cycle alphabet's `steps` phases, `deviations` outputs
// (AlphabetKind::kStep), and the paper's wiring read as phases: a follower's x1 is its feeder's last phase, the
// head's x2 its own. The head keeps x3, its bending angle, in `angle_bins` bins over [-A, A] (0: none), and x4,
// the goal bearing, every module's, in `bearing_bins` sectors (0: none): 5 by default, with the two turn
// outputs (Turn), the multiped's defaults too. With the bearing read by every module, the snake steers by them:
// it reached a goal point in every one of 20 tuning runs (docs/learning.md, "Steering").
constexpr RobotProfile snake_step_profile(std::uint8_t joints, std::uint8_t steps = 6,
                                          std::uint8_t deviations = kStepDeviations,
                                          float amplitude = 1.0f, std::uint8_t angle_bins = 0,
                                          std::uint8_t bearing_bins = 5, bool turns = true) {
  RobotProfile p = snake_cycle_profile(joints, steps, amplitude, angle_bins, bearing_bins);
  p.learner = step_learner();
  p.reward_horizon = kStepRewardHorizon;
  p.alphabet_kind = AlphabetKind::kStep;
  p.phases = steps;
  p.outputs = deviations <= steps ? deviations : steps;
  if (turns) add_turns(p, +1, kSnakeLeftSign);
  return p;
}

// The paper's multiped (Fig. 5): one neuron per module, driving its left leg (the right one follows in
// counterphase in the body). x1, x2 = the previous module's leg angles, horizontal (swing) and vertical (lift)
// (followers); x3, x4 = the head module's own leg angles (head only). The alphabet is a grid of `swings`
// horizontal by `lifts` vertical targets: with 3 x 2 a leg can be put back, centred or forward, down or up, which
// is enough for a stance-and-swing cycle that the leg's position determines without ambiguity.
constexpr RobotProfile multiped_profile(std::uint8_t modules, std::uint8_t swings = 3, float swing = 0.5f,
                                        std::uint8_t lifts = 2, float lift = 0.4f) {
  RobotProfile p{};
  p.learner = tuned_learner();
  p.modules = modules;
  p.outputs = static_cast<std::uint8_t>(swings * lifts);
  std::uint8_t y = 0;
  for (std::uint8_t v = 0; v < lifts; ++v) {
    for (std::uint8_t h = 0; h < swings && y < Cap::kOutputs; ++h, ++y) {
      const float th = swings > 1 ? static_cast<float>(h) / static_cast<float>(swings - 1) : 0.5f;
      const float tv = lifts > 1 ? static_cast<float>(v) / static_cast<float>(lifts - 1) : 0.0f;
      p.alphabet[y] = {-swing + 2.0f * swing * th, lift * tv};
    }
  }
  // Bins centred on the targets, each as wide as the spacing between them.
  const float swing_step = swings > 1 ? 2.0f * swing / static_cast<float>(swings - 1) : 2.0f * swing;
  const float lift_step = lifts > 1 ? lift / static_cast<float>(lifts - 1) : lift;
  const auto swing_q = core::Quantizer<Cap::kLevels>::uniform(-swing - swing_step / 2.0f, swing + swing_step / 2.0f,
                                                                swings);
  const auto lift_q = core::Quantizer<Cap::kLevels>::uniform(-lift_step / 2.0f, lift + lift_step / 2.0f, lifts);
  wire_multiped(p, swing_q, lift_q);
  return p;
}

// The multiped with a cycle alphabet: output index p stands for the leg at phase theta = 2 pi p / P of a step,
// swing S sin(theta) and lift L sin(theta + phi), the metachronal gait's leg trajectory (sim_host/gaits.cpp).
// The inputs are the paper's (the previous module's leg angles for the followers, the head's own), with the swing
// in `swing_bins` bins over [-S, S] and the lift in `lift_bins` over [-L, L], so that the cell a leg is in tells
// the phase of its step.
constexpr RobotProfile multiped_cycle_profile(std::uint8_t modules, std::uint8_t steps = 6, float swing = 1.2f,
                                              float lift = 0.2f, float lift_phase = 1.0472f,
                                              std::uint8_t swing_bins = 3, std::uint8_t lift_bins = 3) {
  RobotProfile p{};
  p.learner = tuned_learner();
  p.modules = modules;
  p.outputs = steps;
  p.alphabet_kind = AlphabetKind::kCycle;
  for (std::uint8_t y = 0; y < steps && y < Cap::kOutputs; ++y) {
    const float theta = cycle_phase(y, steps);
    p.alphabet[y] = {swing * cycle_sin(theta), lift * cycle_sin(theta + lift_phase)};
  }
  const auto swing_q = core::Quantizer<Cap::kLevels>::uniform(-swing, swing, swing_bins);
  const auto lift_q = core::Quantizer<Cap::kLevels>::uniform(-lift, lift, lift_bins);
  wire_multiped(p, swing_q, lift_q);
  return p;
}

// The multiped with the step alphabet (the default): the cycle alphabet's leg path in `steps` phases,
// `deviations` outputs, and the snake's phase wiring: a follower's x1 is the previous module's last phase (heard
// in its SAMPLE), the head's x2 its own; x4 every module's goal bearing in `bearing_bins` sectors: 5 by default,
// since with the snake's 3 the multiped held the goal's direction much less often (docs/learning.md); and by
// default the two turn outputs (Turn), with which it holds the goal's direction far more often. The paper's
// multiped reads the previous module's leg angles instead: a step needs the phase it steps from, and with the
// cycle alphabet the leg's cell is only a delayed, quantized image of that phase.
constexpr RobotProfile multiped_step_profile(std::uint8_t modules, std::uint8_t steps = 6,
                                             std::uint8_t deviations = kStepDeviations,
                                             float swing = 1.2f, float lift = 0.2f, float lift_phase = 1.0472f,
                                             std::uint8_t bearing_bins = 5, bool turns = true) {
  RobotProfile p = multiped_cycle_profile(modules, steps, swing, lift, lift_phase);
  p.inputs = {};
  wire_snake(p);
  wire_goal_bearing(p, 3, bearing_bins);
  p.learner = step_learner();
  p.reward_horizon = kStepRewardHorizon;
  p.alphabet_kind = AlphabetKind::kStep;
  p.phases = steps;
  p.outputs = deviations <= steps ? deviations : steps;
  if (turns) add_turns(p, +1, kMultipedLeftSign);
  return p;
}

}  // namespace vertebra::app
