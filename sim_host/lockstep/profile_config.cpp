#include "sim_host/lockstep/profile_config.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include <toml++/toml.h>

#include "firmware/core/config_error.hpp"
#include "sim_host/body_plan.hpp"
#include "sim_host/toml_reader.hpp"

namespace vertebra::sim::lockstep {

int module_count(const RobotConfig& robot) { return neuron_count(robot); }

Result<Plant> create_plant(const RobotConfig& robot, const app::RobotProfile& profile, std::uint64_t seed) {
  Result<Plant> created = Plant::create(robot, seed);
  if (!created) return created.error();
  if (created->joint_count() != profile.modules) {
    return Error{"the profile has " + std::to_string(profile.modules) + " modules but the robot " +
                 std::to_string(created->joint_count()) + " joints"};
  }
  return created;
}

namespace {

// [neurons] alphabet = "levels" (the seed's evenly spaced targets) or "cycle" (the phases of one oscillation,
// robot_profile.hpp); the other keys are the chosen alphabet's, and a key of the other one is reported unknown.
void read_neurons(TableReader& t, ConfigErrors& errors, const RobotConfig& robot, int modules,
                  app::RobotProfile& profile) {
  const auto n = static_cast<std::uint8_t>(modules);
  const int max_outputs = static_cast<int>(app::Cap::kOutputs);
  const int max_bins = static_cast<int>(app::Cap::kLevels);
  std::string alphabet = "step";
  t.choice("alphabet", alphabet, {"levels", "cycle", "step"});
  const bool phased = alphabet == "cycle" || alphabet == "step";
  // The step alphabet's outputs: deviations from continuing the wave (0, +1, -1, +2, ...), at most the phases;
  // `deviations` unless the file sets them.
  const auto read_deviations = [&t](int steps, int deviations) {
    t.integer("deviations", deviations, 1, steps);
    return static_cast<std::uint8_t>(deviations);
  };
  // The step alphabet's two turn outputs (robot_profile.hpp, Turn), after the deviations.
  const auto read_turns = [&t](bool turns) {
    t.boolean("turns", turns);
    return turns;
  };
  // The step alphabet's wave step (robot_profile.hpp, RobotProfile::phase_advance and phase_lag): how many
  // phases the head moves on a period, and how many a follower lags its feeder by; the profile's own by default.
  const auto read_wave_step = [&t](app::RobotProfile& p) {
    int advance = p.phase_advance;
    int lag = p.phase_lag;
    const int last = static_cast<int>(p.phases) - 1;
    // The reader takes a value only within the range; one outside it is reported and leaves the profile's own.
    t.integer("phase_advance", advance, 1, last);
    t.integer("phase_lag", lag, 0, last);
    p.phase_advance = static_cast<std::uint8_t>(advance);
    p.phase_lag = static_cast<std::uint8_t>(lag);
  };
  // Who reads the goal bearing (robot_profile.hpp, wire_goal_bearing): every module, or the head alone.
  const auto read_bearing_scope = [&t](app::RobotProfile& p) {
    std::string scope = "all";
    t.choice("bearing_scope", scope, {"all", "head"});
    app::set_bearing_scope(p, scope == "head" ? app::InputScope::kHead : app::InputScope::kAll);
  };
  if (robot.kind == RobotKind::kSnake && phased) {
    const bool step = alphabet == "step";
    // The step alphabet's wave follows the body's length (robot_profile.hpp, snake_step_wave); the cycle
    // alphabet's is the short snake's.
    const app::SnakeStepWave wave = app::snake_step_wave(step ? n : std::uint8_t{0});
    int steps = wave.steps;
    int bins = step ? 0 : 3;
    int bearing_bins = step ? 5 : 0;  // snake_step_profile's default; the cycle alphabet's none
    double amplitude = wave.amplitude;
    t.integer("cycle_steps", steps, 3, std::min(max_outputs, max_bins));
    t.number("output_amplitude", amplitude, 0.0, robot.limits.horizontal, true);
    t.integer("angle_bins", bins, 0, max_bins);
    t.integer("bearing_bins", bearing_bins, 0, max_bins);
    const auto s = static_cast<std::uint8_t>(steps);
    const auto a = static_cast<float>(amplitude);
    const auto ab = static_cast<std::uint8_t>(bins);
    const auto bb = static_cast<std::uint8_t>(bearing_bins);
    const std::uint8_t deviations = app::snake_step_deviations(step ? n : std::uint8_t{0}, s);
    profile = step ? app::snake_step_profile(n, s, read_deviations(steps, deviations), a, ab, bb,
                                             read_turns(wave.turns))
                   : app::snake_cycle_profile(n, s, a, ab, bb);
    if (step) {
      profile.learner.window = wave.window;  // the [learner] table, read next, may set another
      profile.warmup_cycles = wave.warmup_cycles;
      profile.learner.retrial_samples = wave.retrial_samples;
      // The fast wave first, if the deviations set in the file include it.
      profile.learner.first_root = wave.first_root < profile.deviations() ? wave.first_root : std::uint8_t{0};
      read_wave_step(profile);
    }
    read_bearing_scope(profile);
  } else if (robot.kind == RobotKind::kSnake) {
    int levels = 3;
    double amplitude = 0.8;
    t.integer("output_levels", levels, 2, max_outputs);
    t.number("output_amplitude", amplitude, 0.0, robot.limits.horizontal, true);
    // The bending-angle quantizer has 2*levels-1 bins: it must fit the firmware's level capacity.
    if (2 * levels - 1 > max_bins) {
      errors.add(t.where("output_levels"), t.dotted("output_levels"),
                 "at most " + std::to_string((app::Cap::kLevels + 1) / 2) +
                     " levels: the head's bending angle uses 2 x levels - 1 bins");
      levels = 3;
    }
    profile = app::snake_profile(n, static_cast<std::uint8_t>(levels), static_cast<float>(amplitude));
  } else if (phased) {
    const bool step = alphabet == "step";
    int steps = 6;
    double swing = 1.2;
    double lift = 0.2;
    double lift_phase = 1.0472;
    t.integer("cycle_steps", steps, 3, max_outputs);
    t.number("swing_amplitude", swing, 0.0, robot.limits.horizontal, true);
    t.number("lift_amplitude", lift, 0.0, robot.limits.vertical, true);
    t.number("lift_phase", lift_phase, -3.1416, 3.1416);
    const auto s = static_cast<std::uint8_t>(steps);
    if (step) {
      int bearing_bins = 5;  // multiped_step_profile's default
      t.integer("bearing_bins", bearing_bins, 0, max_bins);
      profile = app::multiped_step_profile(n, s, read_deviations(steps, std::min<int>(app::kStepDeviations, steps)),
                                           static_cast<float>(swing), static_cast<float>(lift),
                                           static_cast<float>(lift_phase),
                                           static_cast<std::uint8_t>(bearing_bins), read_turns(true));
      read_wave_step(profile);
      read_bearing_scope(profile);
    } else {
      int swing_bins = 3;
      int lift_bins = 3;
      t.integer("swing_bins", swing_bins, 1, max_bins);
      t.integer("lift_bins", lift_bins, 1, max_bins);
      profile = app::multiped_cycle_profile(n, s, static_cast<float>(swing), static_cast<float>(lift),
                                            static_cast<float>(lift_phase), static_cast<std::uint8_t>(swing_bins),
                                            static_cast<std::uint8_t>(lift_bins));
    }
  } else {
    int swings = 3;
    int lifts = 2;
    double swing = 0.5;
    double lift = 0.4;
    t.integer("swing_levels", swings, 2, max_outputs);
    t.number("swing_amplitude", swing, 0.0, robot.limits.horizontal, true);
    t.integer("lift_levels", lifts, 1, max_outputs);
    t.number("lift_amplitude", lift, 0.0, robot.limits.vertical, true);
    if (swings * lifts > max_outputs) {
      errors.add(t.where("swing_levels"), t.dotted("swing_levels"), "swing_levels x lift_levels must be at most " + std::to_string(max_outputs));
      swings = 3;
      lifts = 2;
    }
    profile = app::multiped_profile(n, static_cast<std::uint8_t>(swings), static_cast<float>(swing),
                                    static_cast<std::uint8_t>(lifts), static_cast<float>(lift));
  }
}

// The largest [learner] retrial_samples: 2^24 samples, about 19 hours of 24 pooled modules.
constexpr int kMaxRetrialSamples = 1 << 24;

void read_learner(TableReader& t, ConfigErrors& errors, app::RobotProfile& profile) {
  core::LearnerParams& p = profile.learner;
  double alpha = p.alpha;
  double exploration = p.exploration;
  int min_support = p.min_support;
  int d0 = p.d0;
  int d_max = p.d_max;
  int slice = static_cast<int>(p.slice_budget);
  int window = static_cast<int>(p.window == 0 ? app::Cap::kWindow : p.window);
  double timeout = static_cast<double>(profile.cycle_timeout_us) * 1e-6;
  std::string test = p.test == core::TestKind::kWelch ? "welch" : "fisher";
  t.number("alpha", alpha, 0.0, 0.5, true);
  t.number("exploration", exploration, 0.0, 1.0);
  t.integer("min_support", min_support, 2, window);
  t.integer("d0", d0, 1, static_cast<int>(app::Cap::kPremise));
  t.integer("d_max", d_max, 1, static_cast<int>(app::Cap::kPremise));
  t.integer("slice_budget", slice, 1, static_cast<int>(core::LearnerParams::kMaxSliceBudget));
  t.integer("window", window, 2, static_cast<int>(app::Cap::kWindow));
  t.number("cycle_timeout", timeout, 0.0, 10.0, true);
  t.choice("test", test, {"welch", "fisher"});
  int decision_length = p.min_decision_length;
  t.integer("min_decision_length", decision_length, 1, static_cast<int>(app::Cap::kPremise));
  p.min_decision_length = static_cast<std::uint8_t>(decision_length);
  int decision_inputs = p.min_decision_inputs;
  t.integer("min_decision_inputs", decision_inputs, 0, static_cast<int>(app::Cap::kInputs));
  p.min_decision_inputs = static_cast<std::uint8_t>(decision_inputs);
  std::string decision = p.decision == core::DecisionRule::kBestLaw ? "best_law" : "optimistic";
  t.choice("decision", decision, {"best_law", "optimistic"});
  p.decision = decision == "best_law" ? core::DecisionRule::kBestLaw : core::DecisionRule::kOptimistic;
  double optimism = p.optimism;
  t.number("optimism", optimism, 0.0, static_cast<double>(core::LearnerParams::kMaxOptimism));
  p.optimism = static_cast<float>(optimism);
  // How soon a rule once tried may be re-tried, in samples added to the window (LearnerParams::retrial_samples;
  // 0, once a window). The reader takes only a value within its range.
  int retrial = static_cast<int>(p.retrial_samples);
  t.integer("retrial_samples", retrial, 0, kMaxRetrialSamples);
  p.retrial_samples = static_cast<std::uint32_t>(retrial);
  // The output a fresh learner tries first (LearnerParams::first_root): one the alphabet has.
  int first_root = p.first_root;
  t.integer("first_root", first_root, 0, std::max(0, static_cast<int>(profile.outputs) - 1));
  p.first_root = static_cast<std::uint8_t>(first_root);
  // "own": each module learns from its own samples alone, not the pooled experience (the pooling's ablation).
  std::string experience = profile.experience == app::Experience::kOwn ? "own" : "pooled";
  t.choice("experience", experience, {"pooled", "own"});
  profile.experience = experience == "own" ? app::Experience::kOwn : app::Experience::kPooled;
  const int default_horizon = profile.reward_horizon;
  int horizon = default_horizon;
  t.integer("reward_horizon", horizon, 1, app::kMaxRewardHorizon);
  profile.reward_horizon = static_cast<std::uint8_t>(horizon);
  // Cycles of the body's start-up that are not learned from (RobotProfile::warmup_cycles; a long snake's
  // default is its joints plus a reward horizon, snake_step_wave): the default follows the horizon read. Only
  // that default is nonzero, and it was made with the profile's own horizon, read above as default_horizon.
  int warmup = profile.warmup_cycles;
  if (warmup != 0) warmup += horizon - default_horizon;
  t.integer("warmup_cycles", warmup, 0, std::numeric_limits<std::uint16_t>::max());
  profile.warmup_cycles = static_cast<std::uint16_t>(warmup);
  if (d0 > d_max) errors.add(t.where("d0"), t.dotted("d0"), "d0 must not exceed d_max");
  if (decision_inputs >= d_max) {
    errors.add(t.where("min_decision_inputs"), t.dotted("min_decision_inputs"),
               "min_decision_inputs must be below d_max (a premise also holds Y)");
  }
  p.alpha = static_cast<float>(alpha);
  p.exploration = static_cast<float>(exploration);
  p.min_support = static_cast<std::uint16_t>(min_support);
  p.d0 = static_cast<std::uint8_t>(d0);
  p.d_max = static_cast<std::uint8_t>(d_max);
  p.slice_budget = static_cast<std::uint32_t>(slice);
  // 0 stands for the capacity (LearnerParams::window).
  p.window = static_cast<std::uint32_t>(window) == app::Cap::kWindow ? 0u : static_cast<std::uint32_t>(window);
  p.test = test == "welch" ? core::TestKind::kWelch : core::TestKind::kFisher;
  profile.cycle_timeout_us = static_cast<std::uint32_t>(timeout * 1e6 + 0.5);
}

}  // namespace

nlohmann::json profile_summary(const app::RobotProfile& profile) {
  const core::LearnerParams& l = profile.learner;
  const auto kind = [](app::AlphabetKind k) {
    switch (k) {
      case app::AlphabetKind::kLevels: return "levels";
      case app::AlphabetKind::kCycle: return "cycle";
      case app::AlphabetKind::kStep: return "step";
    }
    return "?";
  };
  const auto source = [](app::InputSource s) {
    switch (s) {
      case app::InputSource::kNone: return "none";
      case app::InputSource::kFeederOutput: return "feeder_output";
      case app::InputSource::kOwnOutput: return "own_output";
      case app::InputSource::kOwnAngleH: return "own_angle_h";
      case app::InputSource::kOwnAngleV: return "own_angle_v";
      case app::InputSource::kFeederAngleH: return "feeder_angle_h";
      case app::InputSource::kFeederAngleV: return "feeder_angle_v";
      case app::InputSource::kGoalBearing: return "goal_bearing";
    }
    return "?";
  };
  const auto scope = [](app::InputScope s) {
    return s == app::InputScope::kAll ? "all" : s == app::InputScope::kHead ? "head" : "followers";
  };
  nlohmann::json inputs = nlohmann::json::array();
  for (std::size_t k = 0; k < app::Cap::kInputs; ++k) {
    const app::InputSpec& in = profile.inputs[k];
    if (in.source == app::InputSource::kNone) continue;
    inputs.push_back({{"input", "x" + std::to_string(k + 1)},
                      {"source", source(in.source)},
                      {"scope", scope(in.scope)},
                      {"levels", profile.input_quantizer(in.scope == app::InputScope::kFollowers ? 1 : 0, k).levels()}});
  }
  nlohmann::json summary = {{"learner",
           {{"decision", l.decision == core::DecisionRule::kOptimistic ? "optimistic" : "best_law"},
            {"optimism", l.optimism},
            {"alpha", l.alpha},
            {"min_support", l.min_support},
            {"d0", l.d0},
            {"d_max", l.d_max},
            {"test", l.test == core::TestKind::kWelch ? "welch" : "fisher"},
            {"exploration", l.exploration},
            {"min_decision_length", l.min_decision_length},
            {"min_decision_inputs", l.min_decision_inputs},
            {"slice_budget", l.slice_budget},
            {"window", l.window == 0 ? static_cast<std::uint32_t>(app::Cap::kWindow) : l.window},
            {"reward_horizon", profile.reward_horizon},
            {"cycle_timeout", static_cast<double>(profile.cycle_timeout_us) * 1e-6}}},
          {"neurons",
           {{"alphabet", kind(profile.alphabet_kind)},
            {"outputs", profile.outputs},
            {"phases", profile.phases},
            {"turn_outputs", profile.turn_outputs},
            {"inputs", inputs}}}};
  // Only when not the default (for the re-trial period, the first root and the start-up: when not 0, as a body
  // shorter than a long snake has them), so that such a run's summary is what it was before the key existed.
  if (profile.experience == app::Experience::kOwn) summary["learner"]["experience"] = "own";
  if (l.retrial_samples != 0) summary["learner"]["retrial_samples"] = l.retrial_samples;
  if (l.first_root != 0) summary["learner"]["first_root"] = l.first_root;
  if (profile.warmup_cycles != 0) summary["learner"]["warmup_cycles"] = profile.warmup_cycles;
  // The wave step of every step alphabet, the default's too: the body's length chooses the default
  // (snake_step_wave), so the summary says which it was.
  if (profile.alphabet_kind == app::AlphabetKind::kStep) {
    summary["neurons"]["phase_advance"] = profile.phase_advance;
    summary["neurons"]["phase_lag"] = profile.phase_lag;
  }
  return summary;
}

Result<app::RobotProfile> load_profile(const LoadedConfig& loaded) {
  const int modules = module_count(loaded.robot);
  ConfigErrors errors;
  if (modules < 1 || modules > static_cast<int>(app::Cap::kNeurons)) {
    errors.add(format_config_error({loaded.path, 0, 0}, "",
                                   "the robot has " + std::to_string(modules) + " modules; the module firmware "
                                   "supports 1.." + std::to_string(app::Cap::kNeurons)));
    return Error{errors.joined()};
  }
  const toml::table* root = loaded.table.get();
  app::RobotProfile profile;
  {
    TableReader neurons(root ? root->get_as<toml::table>("neurons") : nullptr, loaded.path, "neurons", errors);
    read_neurons(neurons, errors, loaded.robot, modules, profile);
    neurons.finish();
  }
  {
    TableReader learner(root ? root->get_as<toml::table>("learner") : nullptr, loaded.path, "learner", errors);
    read_learner(learner, errors, profile);
    learner.finish();
  }
  if (errors.empty()) {
    const app::ProfileError e = profile.validate();
    if (e != app::ProfileError::kOk) errors.add(format_config_error({loaded.path, 0, 0}, "", app::to_string(e)));
  }
  if (!errors.empty()) return Error{errors.joined()};
  return profile;
}

}  // namespace vertebra::sim::lockstep
