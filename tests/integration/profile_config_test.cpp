// The learning side of a robot file ([neurons], [learner]): every key parsed into the module profile; unknown
// keys, wrong types and out-of-range values reported with FILE:LINE and the dotted key, all of them at once.
#include <gtest/gtest.h>

#include <string>

#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

const std::string kSnake = "[robot]\nkind = \"snake\"\nsegments = 6\n";       // lines 1-3
const std::string kMultiped = "[robot]\nkind = \"multiped\"\nmodules = 6\n";  // lines 1-3

// Loads TEXT as a robot file; the profile, or the error text.
struct Loaded {
  std::string path;
  bool ok = false;
  app::RobotProfile profile;
  std::string error;
};

Loaded load(const std::string& text, const std::string& name = "robot.toml") {
  Loaded out;
  out.path = write_file(scratch_dir(), name, text);
  auto config = load_robot_config(out.path);
  if (!config) {
    ADD_FAILURE() << "the robot part did not load: " << config.error().message;
    return out;
  }
  auto profile = load_profile(config.value());
  out.ok = profile.ok();
  if (profile.ok()) {
    out.profile = profile.value();
  } else {
    out.error = profile.error().message;
  }
  return out;
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The error names the file and line, and the key.
void expect_error_at(const Loaded& l, int line, const std::string& key, const std::string& what = "") {
  ASSERT_FALSE(l.ok) << "accepted a bad " << key;
  const std::string where = l.path + ":" + std::to_string(line) + ":";
  bool found = false;
  for (const std::string& message : split(l.error, '\n')) {
    if (mentions(message, where) && mentions(message, "'" + key + "'") && (what.empty() || mentions(message, what))) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "no message naming " << where << " and '" << key << "' (" << what << ") in:\n" << l.error;
}

void expect_same(const app::RobotProfile& got, const app::RobotProfile& expected) {
  EXPECT_EQ(got.modules, expected.modules);
  EXPECT_EQ(got.alphabet_kind, expected.alphabet_kind);
  ASSERT_EQ(got.outputs, expected.outputs);
  EXPECT_EQ(got.phases, expected.phases);
  EXPECT_EQ(got.turn_outputs, expected.turn_outputs);
  EXPECT_EQ(got.turn_deviation, expected.turn_deviation);
  EXPECT_EQ(got.left_sign, expected.left_sign);
  EXPECT_EQ(got.phase_advance, expected.phase_advance);
  EXPECT_EQ(got.phase_lag, expected.phase_lag);
  EXPECT_EQ(got.warmup_cycles, expected.warmup_cycles);
  for (std::size_t y = 0; y < expected.target_count(); ++y) {
    EXPECT_FLOAT_EQ(got.alphabet[y].horizontal, expected.alphabet[y].horizontal) << y;
    EXPECT_FLOAT_EQ(got.alphabet[y].vertical, expected.alphabet[y].vertical) << y;
  }
  for (std::size_t k = 0; k < app::Cap::kInputs; ++k) {
    EXPECT_EQ(got.inputs[k].source, expected.inputs[k].source) << k;
    EXPECT_EQ(got.inputs[k].scope, expected.inputs[k].scope) << k;
    EXPECT_EQ(got.inputs[k].quantizer.levels(), expected.inputs[k].quantizer.levels()) << k;
  }
  EXPECT_FLOAT_EQ(got.learner.alpha, expected.learner.alpha);
  EXPECT_FLOAT_EQ(got.learner.exploration, expected.learner.exploration);
  EXPECT_EQ(got.learner.min_support, expected.learner.min_support);
  EXPECT_EQ(got.learner.d0, expected.learner.d0);
  EXPECT_EQ(got.learner.d_max, expected.learner.d_max);
  EXPECT_EQ(got.learner.min_decision_length, expected.learner.min_decision_length);
  EXPECT_EQ(got.learner.slice_budget, expected.learner.slice_budget);
  EXPECT_EQ(got.learner.window, expected.learner.window);
  EXPECT_FLOAT_EQ(got.learner.optimism, expected.learner.optimism);
  EXPECT_EQ(got.learner.min_decision_inputs, expected.learner.min_decision_inputs);
  EXPECT_EQ(got.learner.test, expected.learner.test);
  EXPECT_EQ(got.cycle_timeout_us, expected.cycle_timeout_us);
  EXPECT_EQ(got.reward_horizon, expected.reward_horizon);
}

TEST(ProfileConfig, DefaultsAreTheFirmwaresProfiles) {
  const Loaded snake = load(kSnake);
  ASSERT_TRUE(snake.ok) << snake.error;
  expect_same(snake.profile, app::snake_step_profile(5));
  EXPECT_EQ(snake.profile.alphabet_kind, app::AlphabetKind::kStep);
  const Loaded multiped = load(kMultiped);
  ASSERT_TRUE(multiped.ok) << multiped.error;
  expect_same(multiped.profile, app::multiped_step_profile(6));
}

TEST(ProfileConfig, StepAlphabetKeys) {
  const Loaded snake = load(kSnake + "[neurons]\nalphabet = \"step\"\ncycle_steps = 8\ndeviations = 3\n"
                                     "output_amplitude = 0.9\nangle_bins = 5\nbearing_bins = 7\nturns = false\n");
  ASSERT_TRUE(snake.ok) << snake.error;
  expect_same(snake.profile, app::snake_step_profile(5, 8, 3, 0.9f, 5, 7, false));
  EXPECT_EQ(snake.profile.phases, 8);
  EXPECT_EQ(snake.profile.outputs, 3);
  const Loaded multiped = load(kMultiped + "[neurons]\ncycle_steps = 4\ndeviations = 4\nbearing_bins = 0\n");
  ASSERT_TRUE(multiped.ok) << multiped.error;
  expect_same(multiped.profile, app::multiped_step_profile(6, 4, 4, 1.2f, 0.2f, 1.0472f, 0));
  // More deviations than phases, and keys of another alphabet, are errors.
  expect_error_at(load(kSnake + "[neurons]\ncycle_steps = 4\ndeviations = 5\n"), 6, "neurons.deviations");
  EXPECT_FALSE(load(kMultiped + "[neurons]\nswing_bins = 3\n").ok);
}

// The wave step (RobotProfile::phase_advance, phase_lag): 1 and 1 by default, each within the phases.
TEST(ProfileConfig, TheWaveStepKeys) {
  const Loaded plain = load(kSnake);
  ASSERT_TRUE(plain.ok) << plain.error;
  EXPECT_EQ(plain.profile.phase_advance, 1);
  EXPECT_EQ(plain.profile.phase_lag, 1);
  const Loaded fast = load(kSnake + "[neurons]\ncycle_steps = 8\nphase_advance = 2\nphase_lag = 1\n");
  ASSERT_TRUE(fast.ok) << fast.error;
  app::RobotProfile want = app::snake_step_profile(5, 8);
  want.phase_advance = 2;
  expect_same(fast.profile, want);
  const Loaded multiped = load(kMultiped + "[neurons]\nphase_advance = 3\nphase_lag = 0\n");
  ASSERT_TRUE(multiped.ok) << multiped.error;
  EXPECT_EQ(multiped.profile.phase_advance, 3);
  EXPECT_EQ(multiped.profile.phase_lag, 0);
  // Each below the phases: 6 by default.
  const Loaded bad = load(kSnake + "[neurons]\nphase_advance = 6\nphase_lag = -1\n");
  expect_error_at(bad, 5, "neurons.phase_advance", "out of range");
  expect_error_at(bad, 6, "neurons.phase_lag", "out of range");
  expect_error_at(load(kSnake + "[neurons]\nphase_advance = 0\n"), 5, "neurons.phase_advance", "out of range");
  // The cycle alphabet has no wave to step.
  EXPECT_FALSE(load(kSnake + "[neurons]\nalphabet = \"cycle\"\nphase_advance = 2\n").ok);
}

TEST(ProfileConfig, BearingScopeChoosesWhoReadsTheBearing) {
  for (const std::string& robot : {kSnake, kMultiped}) {
    const Loaded all = load(robot + "[neurons]\nbearing_scope = \"all\"\n");
    ASSERT_TRUE(all.ok) << all.error;
    EXPECT_EQ(all.profile.inputs[3].scope, app::InputScope::kAll);
    const Loaded head = load(robot + "[neurons]\nbearing_scope = \"head\"\n");
    ASSERT_TRUE(head.ok) << head.error;
    EXPECT_EQ(head.profile.inputs[3].source, app::InputSource::kGoalBearing);
    EXPECT_EQ(head.profile.inputs[3].scope, app::InputScope::kHead);
    expect_error_at(load(robot + "[neurons]\nbearing_scope = \"tail\"\n"), 5, "neurons.bearing_scope");
  }
  // The levels alphabet has no bearing to scope.
  EXPECT_FALSE(load(kSnake + "[neurons]\nalphabet = \"levels\"\nbearing_scope = \"head\"\n").ok);
}

TEST(ProfileConfig, TurnsAddTwoOutputsAfterTheDeviations) {
  const Loaded snake = load(kSnake + "[neurons]\nturns = true\n");
  ASSERT_TRUE(snake.ok) << snake.error;
  expect_same(snake.profile, app::snake_step_profile(5, 6, 5, 1.0f, 0, 5, true));
  EXPECT_EQ(snake.profile.outputs, 7);
  EXPECT_EQ(snake.profile.deviations(), 5);
  EXPECT_EQ(snake.profile.turn_outputs, 2);
  const Loaded multiped = load(kMultiped + "[neurons]\nturns = true\ndeviations = 3\n");
  ASSERT_TRUE(multiped.ok) << multiped.error;
  expect_same(multiped.profile, app::multiped_step_profile(6, 6, 3, 1.2f, 0.2f, 1.0472f, 5, true));
  EXPECT_EQ(multiped.profile.outputs, 5);
  EXPECT_EQ(load(kSnake + "[neurons]\nturns = false\n").profile.turn_outputs, 0);
  expect_error_at(load(kSnake + "[neurons]\nturns = 1\n"), 5, "neurons.turns", "expected a boolean");
  // A turn continues the wave at a phase whose target bends the other way, and at one with no bend.
  const app::RobotProfile p = snake.profile;
  for (std::uint8_t from = 0; from < p.phases; ++from) {
    const float h = p.alphabet[from].horizontal * static_cast<float>(p.left_sign);
    EXPECT_EQ(p.turn_step(static_cast<int>(app::Turn::kLeft), from), h > 0.0f ? 1 : 0) << int{from};
    EXPECT_EQ(p.turn_step(static_cast<int>(app::Turn::kRight), from), h < 0.0f ? 1 : 0) << int{from};
  }
}

TEST(ProfileConfig, ALongSnakesWaveIsSlowerAndSmallerWithoutTurns) {
  // Up to 9 joints the short snake's wave: 6 phases of 1.0 rad and the turn outputs.
  const Loaded short_snake = load("[robot]\nkind = \"snake\"\nsegments = 10\n");
  ASSERT_TRUE(short_snake.ok) << short_snake.error;
  expect_same(short_snake.profile, app::snake_step_profile(9, 6, 5, 1.0f, 0, 5, true));
  // From 10 joints on: 8 phases of 0.7 rad, seven deviations (the faster waves, +1 and -3, among them) and no
  // turns; [neurons] deviations still wins.
  const Loaded long_snake = load("[robot]\nkind = \"snake\"\nsegments = 11\n");
  ASSERT_TRUE(long_snake.ok) << long_snake.error;
  // A long snake's step profile, with the long snake's window and start-up (robot_profile.hpp, snake_step_wave).
  const auto long_step_profile = [](app::RobotProfile p) {
    p.learner.window = app::snake_step_wave(p.modules).window;
    p.warmup_cycles = app::snake_step_wave(p.modules).warmup_cycles;
    p.learner.retrial_samples = app::snake_step_wave(p.modules).retrial_samples;
    p.learner.first_root = app::snake_step_wave(p.modules).first_root;
    return p;
  };
  expect_same(long_snake.profile, long_step_profile(app::snake_step_profile(10, 8, 7, 0.7f, 0, 5, false)));
  EXPECT_EQ(long_snake.profile.phases, 8);
  EXPECT_EQ(long_snake.profile.outputs, 7);
  const Loaded five = load("[robot]\nkind = \"snake\"\nsegments = 24\n[neurons]\ndeviations = 5\n");
  ASSERT_TRUE(five.ok) << five.error;
  EXPECT_EQ(five.profile.outputs, 5);
  EXPECT_EQ(long_snake.profile.turn_outputs, 0);
  EXPECT_NEAR(long_snake.profile.alphabet[2].horizontal, 0.7f, 1e-5f);  // phase 2 of 8: 0.7 sin(pi / 2)
  // And a window of 4,096 samples where the short snake keeps 2,048; [learner] window still wins.
  EXPECT_EQ(short_snake.profile.learner.window, 2048u);
  EXPECT_EQ(long_snake.profile.learner.window, 4096u);
  const Loaded windowed = load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nwindow = 1024\n");
  ASSERT_TRUE(windowed.ok) << windowed.error;
  EXPECT_EQ(windowed.profile.learner.window, 1024u);
  // A start-up of its joints plus a reward horizon (10 + 6 cycles), where the short snake has none; [learner]
  // warmup_cycles still wins.
  EXPECT_EQ(short_snake.profile.warmup_cycles, 0);
  EXPECT_EQ(long_snake.profile.warmup_cycles, 16);
  EXPECT_EQ(windowed.profile.warmup_cycles, 29);
  // The default follows the reward horizon the file sets: 23 joints + 3.
  const Loaded short_horizon = load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nreward_horizon = 3\n");
  ASSERT_TRUE(short_horizon.ok) << short_horizon.error;
  EXPECT_EQ(short_horizon.profile.warmup_cycles, 26);
  const Loaded both =
      load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nreward_horizon = 3\nwarmup_cycles = 40\n");
  ASSERT_TRUE(both.ok) << both.error;
  EXPECT_EQ(both.profile.warmup_cycles, 40);
  const Loaded no_warmup = load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nwarmup_cycles = 0\n");
  ASSERT_TRUE(no_warmup.ok) << no_warmup.error;
  EXPECT_EQ(no_warmup.profile.warmup_cycles, 0);
  // A re-trial every 600 cycles of its joints' samples, where the short snake re-tries once a window; [learner]
  // retrial_samples still wins.
  EXPECT_EQ(short_snake.profile.learner.retrial_samples, 0u);
  EXPECT_EQ(long_snake.profile.learner.retrial_samples, 6000u);
  EXPECT_EQ(windowed.profile.learner.retrial_samples, 13800u);
  const Loaded once_a_window = load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nretrial_samples = 0\n");
  ASSERT_TRUE(once_a_window.ok) << once_a_window.error;
  EXPECT_EQ(once_a_window.profile.learner.retrial_samples, 0u);
  // The fast wave's root, +1, first, where the short snake starts at 0; [learner] first_root still wins, and a
  // file whose deviations leave +1 out starts at 0.
  EXPECT_EQ(short_snake.profile.learner.first_root, 0);
  EXPECT_EQ(long_snake.profile.learner.first_root, 1);
  EXPECT_EQ(app::step_deviation(long_snake.profile.learner.first_root), 1);
  const Loaded first_zero = load("[robot]\nkind = \"snake\"\nsegments = 24\n[learner]\nfirst_root = 0\n");
  ASSERT_TRUE(first_zero.ok) << first_zero.error;
  EXPECT_EQ(first_zero.profile.learner.first_root, 0);
  const Loaded one_deviation = load("[robot]\nkind = \"snake\"\nsegments = 24\n[neurons]\ndeviations = 1\n");
  ASSERT_TRUE(one_deviation.ok) << one_deviation.error;
  EXPECT_EQ(one_deviation.profile.learner.first_root, 0);
  // The file's own keys still win, and the cycle alphabet keeps the short snake's wave.
  const Loaded keyed = load("[robot]\nkind = \"snake\"\nsegments = 12\n[neurons]\ncycle_steps = 6\n"
                            "output_amplitude = 1.0\nturns = true\n");
  ASSERT_TRUE(keyed.ok) << keyed.error;
  expect_same(keyed.profile, long_step_profile(app::snake_step_profile(11, 6, 5, 1.0f, 0, 5, true)));
  const Loaded cycle = load("[robot]\nkind = \"snake\"\nsegments = 12\n[neurons]\nalphabet = \"cycle\"\n");
  ASSERT_TRUE(cycle.ok) << cycle.error;
  expect_same(cycle.profile, app::snake_cycle_profile(11, 6, 1.0f, 3, 0));
}

TEST(ProfileConfig, ModuleCountFollowsTheRobot) {
  const Loaded snake = load("[robot]\nkind = \"snake\"\nsegments = 9\n");
  ASSERT_TRUE(snake.ok) << snake.error;
  EXPECT_EQ(snake.profile.modules, 8);
  const Loaded multiped = load("[robot]\nkind = \"multiped\"\nmodules = 4\n");
  ASSERT_TRUE(multiped.ok) << multiped.error;
  EXPECT_EQ(multiped.profile.modules, 4);
}

TEST(ProfileConfig, EveryLearnerKeyIsRead) {
  const Loaded l = load(kSnake +
                        "[learner]\n"
                        "alpha = 0.01\n"
                        "exploration = 0.2\n"
                        "min_support = 9\n"
                        "d0 = 1\n"
                        "d_max = 3\n"
                        "slice_budget = 1500\n"
                        "window = 400\n"
                        "cycle_timeout = 0.03\n"
                        "test = \"fisher\"\n"
                        "min_decision_length = 3\n"
                        "min_decision_inputs = 2\n"
                        "decision = \"best_law\"\n"
                        "optimism = 2.5\n"
                        "reward_horizon = 5\n"
                        "experience = \"own\"\n"
                        "retrial_samples = 8192\n"
                        "warmup_cycles = 40\n");
  ASSERT_TRUE(l.ok) << l.error;
  const core::LearnerParams& p = l.profile.learner;
  EXPECT_FLOAT_EQ(p.alpha, 0.01f);
  EXPECT_FLOAT_EQ(p.exploration, 0.2f);
  EXPECT_EQ(p.min_support, 9);
  EXPECT_EQ(p.d0, 1);
  EXPECT_EQ(p.d_max, 3);
  EXPECT_EQ(p.slice_budget, 1500u);
  EXPECT_EQ(p.window, 400u);
  EXPECT_EQ(p.test, core::TestKind::kFisher);
  EXPECT_EQ(l.profile.cycle_timeout_us, 30000u);
  EXPECT_EQ(p.min_decision_length, 3);
  EXPECT_EQ(p.min_decision_inputs, 2);
  EXPECT_EQ(p.decision, core::DecisionRule::kBestLaw);
  EXPECT_FLOAT_EQ(p.optimism, 2.5f);
  EXPECT_EQ(l.profile.reward_horizon, 5);
  EXPECT_EQ(l.profile.experience, app::Experience::kOwn);
  EXPECT_EQ(profile_summary(l.profile)["learner"]["experience"], "own");
  EXPECT_EQ(p.retrial_samples, 8192u);
  EXPECT_EQ(profile_summary(l.profile)["learner"]["retrial_samples"], 8192);
  EXPECT_EQ(l.profile.warmup_cycles, 40);
  EXPECT_EQ(profile_summary(l.profile)["learner"]["warmup_cycles"], 40);
  // The defaults, pooled experience, re-trials once a window and no start-up, leave the summary as it was
  // before the keys existed.
  EXPECT_FALSE(profile_summary(load(kSnake).profile)["learner"].contains("experience"));
  EXPECT_FALSE(profile_summary(load(kSnake).profile)["learner"].contains("retrial_samples"));
  EXPECT_FALSE(profile_summary(load(kSnake).profile)["learner"].contains("warmup_cycles"));
}

TEST(ProfileConfig, SnakeNeuronKeysShapeTheAlphabet) {
  const Loaded l = load(kSnake + "[neurons]\nalphabet = \"levels\"\noutput_levels = 4\noutput_amplitude = 0.6\n");
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.profile.outputs, 4);
  EXPECT_FLOAT_EQ(l.profile.alphabet[0].horizontal, -0.6f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[1].horizontal, -0.2f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[2].horizontal, 0.2f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[3].horizontal, 0.6f);
  // The head's bending angle: 2 x 4 - 1 = 7 bins.
  EXPECT_EQ(l.profile.inputs[2].quantizer.levels(), 7);
}

TEST(ProfileConfig, MultipedNeuronKeysShapeTheAlphabet) {
  const Loaded l =
      load(kMultiped + "[neurons]\nalphabet = \"levels\"\nswing_levels = 2\nswing_amplitude = 0.4\nlift_levels = 3\n"
                       "lift_amplitude = 0.3\n");
  ASSERT_TRUE(l.ok) << l.error;
  EXPECT_EQ(l.profile.outputs, 6);
  EXPECT_FLOAT_EQ(l.profile.alphabet[0].horizontal, -0.4f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[1].horizontal, 0.4f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[0].vertical, 0.0f);
  EXPECT_FLOAT_EQ(l.profile.alphabet[5].vertical, 0.3f);
}

TEST(ProfileConfig, CycleAlphabetKeys) {
  const Loaded snake =
      load(kSnake + "[neurons]\nalphabet = \"cycle\"\ncycle_steps = 8\noutput_amplitude = 0.9\nangle_bins = 5\n");
  ASSERT_TRUE(snake.ok) << snake.error;
  expect_same(snake.profile, app::snake_cycle_profile(5, 8, 0.9f, 5));
  EXPECT_EQ(snake.profile.alphabet_kind, app::AlphabetKind::kCycle);
  const Loaded defaults = load(kSnake + "[neurons]\nalphabet = \"cycle\"\n");
  ASSERT_TRUE(defaults.ok) << defaults.error;
  expect_same(defaults.profile, app::snake_cycle_profile(5));
  const Loaded multiped = load(kMultiped +
                               "[neurons]\nalphabet = \"cycle\"\ncycle_steps = 4\nswing_amplitude = 1.0\n"
                               "lift_amplitude = 0.3\nlift_phase = 1.5\nswing_bins = 4\nlift_bins = 2\n");
  ASSERT_TRUE(multiped.ok) << multiped.error;
  expect_same(multiped.profile, app::multiped_cycle_profile(6, 4, 1.0f, 0.3f, 1.5f, 4, 2));
  const Loaded levels = load(kSnake + "[neurons]\nalphabet = \"levels\"\n");
  ASSERT_TRUE(levels.ok) << levels.error;
  expect_same(levels.profile, app::snake_profile(5));
}

TEST(ProfileConfig, CycleAlphabetMistakesAreReported) {
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"spiral\"\n"), 5, "neurons.alphabet", "spiral");
  // A levels key with the cycle alphabet, and the other way round.
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"cycle\"\noutput_levels = 3\n"), 6,
                  "neurons.output_levels", "unknown key");
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"levels\"\ncycle_steps = 6\n"), 6, "neurons.cycle_steps",
                  "unknown key");
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"cycle\"\ncycle_steps = 2\n"), 6, "neurons.cycle_steps",
                  "out of range");
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"cycle\"\ncycle_steps = 13\n"), 6,
                  "neurons.cycle_steps", "out of range");
  expect_error_at(load(kMultiped + "[neurons]\nalphabet = \"cycle\"\nlift_phase = 4\n"), 6, "neurons.lift_phase",
                  "out of range");
  expect_error_at(load(kMultiped + "[neurons]\nalphabet = \"cycle\"\nswing_bins = 0\n"), 6, "neurons.swing_bins",
                  "out of range");
}

TEST(ProfileConfig, UnknownKeysAreReportedWithLineAndKey) {
  const Loaded l = load(kSnake +
                        "[learner]\n"        // 4
                        "alpha = 0.01\n"     // 5
                        "alfa = 0.02\n"      // 6
                        "[neurons]\n"        // 7
                        "swing_levels = 3\n"  // 8: a multiped key in a snake file
                        "levels = 5\n");     // 9
  expect_error_at(l, 6, "learner.alfa", "unknown key");
  expect_error_at(l, 8, "neurons.swing_levels", "unknown key");
  expect_error_at(l, 9, "neurons.levels", "unknown key");
}

TEST(ProfileConfig, OutOfRangeValuesAreReportedWithLineAndKey) {
  const Loaded l = load(kSnake +
                        "[learner]\n"             // 4
                        "alpha = 0.7\n"           // 5
                        "exploration = -0.1\n"    // 6
                        "min_support = 1\n"       // 7
                        "d_max = 9\n"             // 8
                        "slice_budget = 0\n"      // 9
                        "window = 100000\n"       // 10
                        "cycle_timeout = 0\n"     // 11
                        "test = \"chi2\"\n"       // 12
                        "reward_horizon = 99\n"   // 13
                        "min_decision_length = 0\n"  // 14
                        "[neurons]\n"             // 15
                        "alphabet = \"levels\"\n"  // 16
                        "output_levels = 9\n"     // 17
                        "output_amplitude = 2\n");  // 18 (beyond the 1.2 rad joint limit)
  expect_error_at(l, 5, "learner.alpha", "out of range");
  expect_error_at(l, 6, "learner.exploration", "out of range");
  expect_error_at(l, 7, "learner.min_support", "out of range");
  expect_error_at(l, 8, "learner.d_max", "out of range");
  expect_error_at(l, 9, "learner.slice_budget", "out of range");
  expect_error_at(l, 10, "learner.window", "out of range");
  expect_error_at(l, 11, "learner.cycle_timeout", "out of range");
  expect_error_at(l, 12, "learner.test", "chi2");
  expect_error_at(l, 13, "learner.reward_horizon", "out of range");
  expect_error_at(l, 14, "learner.min_decision_length", "out of range");
  expect_error_at(l, 17, "neurons.output_levels", "out of range");
  expect_error_at(l, 18, "neurons.output_amplitude", "out of range");
  const Loaded d = load(kSnake +
                        "[learner]\n"                  // 4
                        "decision = \"greedy\"\n"      // 5
                        "optimism = -1\n"              // 6
                        "min_decision_inputs = 9\n"   // 7
                        "experience = \"shared\"\n"  // 8
                        "retrial_samples = -1\n"    // 9
                        "warmup_cycles = 65536\n"   // 10
                        "first_root = 7\n");         // 11 (snake6 has seven outputs, 0..6)
  expect_error_at(d, 5, "learner.decision", "greedy");
  expect_error_at(d, 11, "learner.first_root", "out of range");
  expect_error_at(d, 10, "learner.warmup_cycles", "out of range");
  expect_error_at(d, 9, "learner.retrial_samples", "out of range");
  expect_error_at(d, 8, "learner.experience", "shared");
  expect_error_at(d, 6, "learner.optimism", "out of range");
  expect_error_at(d, 7, "learner.min_decision_inputs", "out of range");
}

TEST(ProfileConfig, WrongTypesAreReported) {
  const Loaded l = load(kSnake + "[learner]\nexploration = \"high\"\nd0 = 1.5\n");
  expect_error_at(l, 5, "learner.exploration", "expected a number");
  expect_error_at(l, 6, "learner.d0", "expected an integer");
}

TEST(ProfileConfig, RelationsBetweenKeysAreReported) {
  expect_error_at(load(kSnake + "[learner]\nd0 = 4\nd_max = 2\n"), 5, "learner.d0", "d_max");
  expect_error_at(load(kSnake + "[learner]\nd_max = 3\nmin_decision_inputs = 3\n"), 6, "learner.min_decision_inputs",
                  "d_max");
  // 7 levels would need 13 bending-angle bins; the firmware has 12.
  expect_error_at(load(kSnake + "[neurons]\nalphabet = \"levels\"\noutput_levels = 7\n"), 6, "neurons.output_levels",
                  "levels");
  expect_error_at(load(kMultiped + "[neurons]\nalphabet = \"levels\"\nswing_levels = 3\nlift_levels = 3\n"), 6,
                  "neurons.swing_levels",
                  "at most");
}

TEST(ProfileConfig, TooManyModulesForTheFirmware) {
  // The robot reader already bounds the count by the firmware's capacity.
  const std::string path = write_file(scratch_dir(), "robot.toml", "[robot]\nkind = \"multiped\"\nmodules = 30\n");
  auto config = load_robot_config(path);
  ASSERT_FALSE(config.ok());
  EXPECT_TRUE(mentions(config.error().message, path + ":3:")) << config.error().message;
  EXPECT_TRUE(mentions(config.error().message, "key 'robot.modules': 30 is out of range [1, 24]"))
      << config.error().message;
}

TEST(ProfileConfig, TheShippedFilesLoad) {
  for (const char* name : {"snake6", "multiped6"}) {
    auto config = load_robot_config(source_path(std::string("configs/") + name + ".toml"));
    ASSERT_TRUE(config.ok()) << name;
    auto profile = load_profile(config.value());
    ASSERT_TRUE(profile.ok()) << name << ": " << profile.error().message;
    EXPECT_EQ(profile.value().validate(), app::ProfileError::kOk);
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
