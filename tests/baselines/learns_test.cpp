// Each baseline learns something on a fixed seed: its reward (progress along the goal direction) over the last
// 10 s of a short run beats that over the first 10 s by a stated margin. The runs are deterministic (every
// random source is seeded), and the margins are about half of what was measured when they were set, so that
// small changes in the physics do not make them fail while a method that stopped learning would.
// docs/comparison.md has the methods' figures over many seeds and full budgets.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support.hpp"

namespace vertebra::sim::baselines::test {
namespace {

constexpr std::size_t kTenSeconds = 100;  // control periods

// The reward over the first and the last 10 s of a run, from its learning.csv.
void expect_learns(const std::string& dir, const char* what, double margin) {
  const std::vector<double> speed = csv_column(dir + "/learning.csv", "speed_mps");
  ASSERT_GE(speed.size(), 2 * kTenSeconds);
  const double first = mean(speed, 0, kTenSeconds);
  const double last = mean(speed, speed.size() - kTenSeconds, speed.size());
  std::printf("%s: first 10 s %.3f m/s, last 10 s %.3f m/s (margin %.2f)\n", what, first, last, margin);
  EXPECT_GT(last, first + margin) << what;
}

TEST(BaselinesLearn, SpsaTunesTheMultipedsOscillators) {
  // Measured when set: 0.045 m/s, then 0.199 m/s.
  const std::string dir = scratch_dir();
  const nlohmann::json s = run("multiped6", Method::kSpsa, {"gain=0.5", "perturbation=0.05", "trial_s=1"}, 60.0, 1, dir);
  ASSERT_TRUE(s.contains("iterations"));
  EXPECT_EQ(s["resets"], 0) << "SPSA learns online";
  expect_learns(dir, "spsa, multiped6 seed 1, 60 s", 0.07);
}

TEST(BaselinesLearn, TheEvolutionStrategyFindsASnakeGait) {
  // Measured when set: 0.127 m/s over the first two episodes, 0.410 m/s walking the best genome.
  const std::string dir = scratch_dir();
  const nlohmann::json s =
      run("snake6", Method::kEs, {"episode_s=4", "deploy_s=10", "mu=2", "lambda=4"}, 60.0, 3, dir);
  ASSERT_TRUE(s.contains("episodes"));
  // Every evaluation but the first resets the robot, and so does the final walk; each reset costs its settling.
  EXPECT_EQ(s["resets"], s["episodes"]);
  EXPECT_NEAR(s["reset_seconds"].get<double>(), 0.5 * s["resets"].get<double>(), 1e-9);
  EXPECT_NEAR(s["seconds"].get<double>(), 60.0, 1e-9) << "the budget counts every simulated second";
  expect_learns(dir, "es, snake6 seed 3, 60 s", 0.15);
}

TEST(BaselinesLearn, QLearningFindsAWaveWithThreeDeviations) {
  // Random ties (no prior for the wave), three deviations (0, +1, -1) and no turn outputs, the bearing read by the
  // head alone in 3 sectors (the earlier wiring), and 6-step returns. Measured when set: 0.048 m/s, then 0.127 m/s. Over full budgets Q-learning from a random start does little (docs/comparison.md).
  const std::string dir = scratch_dir();
  std::filesystem::create_directories(scratch_root());
  const std::string robot = (scratch_root() / "snake6_three_deviations.toml").string();
  std::ofstream(robot) << vertebra::test::read_file(source_path("configs/snake6.toml"))
                       << "\n[neurons]\ndeviations = 3\nturns = false\nbearing_bins = 3\nbearing_scope = \"head\"\n";
  auto loaded = load_robot_config(robot);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  auto profile = lockstep::load_profile(*loaded);
  ASSERT_TRUE(profile.ok()) << profile.error().message;
  ASSERT_EQ(profile->outputs, 3);
  BaselineSettings settings;
  settings.method = Method::kQ;
  for (const char* a : {"steps=6", "first_of_ties=0", "epsilon=0.05", "alpha=0.2"}) ASSERT_TRUE(apply_setting(settings, a).ok());
  BaselineOptions options;
  options.seconds = 60.0;
  options.seed = 3;
  options.out = dir;
  auto summary = run_baseline(*loaded, *profile, settings, options);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  expect_learns(dir, "q, snake6 (3 deviations) seed 3, 60 s", 0.04);
}

TEST(BaselinesLearn, ARunIsDeterministic) {
  const std::string a = scratch_dir("a"), b = scratch_dir("b");
  run("snake6", Method::kSpsa, {}, 8.0, 4, a);
  run("snake6", Method::kSpsa, {}, 8.0, 4, b);
  EXPECT_EQ(vertebra::test::read_file(a + "/log.csv"), vertebra::test::read_file(b + "/log.csv"));
  EXPECT_EQ(vertebra::test::read_file(a + "/learning.csv"), vertebra::test::read_file(b + "/learning.csv"));
}

}  // namespace
}  // namespace vertebra::sim::baselines::test
