// The credit probe (sim_host/lockstep/credit_probe.hpp) and `vertebra credit`: the scripted wave of a cycle
// alphabet moves the robot near its reference speed, one decision's effect is measured with the right sign,
// the probe is deterministic, and it refuses a levels alphabet and bad flags with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/core/stats.hpp"
#include "sim_host/lockstep/credit_probe.hpp"
#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

using vertebra::test::mentions;
using vertebra::test::Outcome;
using vertebra::test::vertebra;

// A copy of a shipped robot file with its [neurons] alphabet set, in the test's scratch space: its path.
std::string robot_file_with_alphabet(const std::string& name, const std::string& alphabet) {
  const std::string text =
      read_file(source_path("configs/" + name + ".toml")) + "\n[neurons]\nalphabet = \"" + alphabet + "\"\n";
  // A folder of its own: scratch_dir() empties the folder it returns, and a test may need two files.
  return write_file(scratch_dir(name + "-" + alphabet), name + ".toml", text);
}
LoadedConfig robot_with_alphabet(const std::string& name, const std::string& alphabet) {
  auto loaded = load_robot_config(robot_file_with_alphabet(name, alphabet));
  EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().message);
  return loaded.ok() ? std::move(loaded.value()) : LoadedConfig{};
}
LoadedConfig cycle_robot(const std::string& name) { return robot_with_alphabet(name, "cycle"); }
LoadedConfig levels_robot(const std::string& name) { return robot_with_alphabet(name, "levels"); }

// The probe's z_alpha comes from the core's quantile, the one the law test uses.
TEST(CreditProbe, NormalQuantile) {
  EXPECT_NEAR(core::normal_upper_quantile(0.05), 1.644854, 1e-5);
  EXPECT_NEAR(core::normal_upper_quantile(0.5), 0.0, 1e-9);
  EXPECT_NEAR(core::normal_upper_quantile(0.001), 3.090232, 1e-5);
}

// The whole wave (head advancing, followers copying) is the gait the snake's cycle alphabet is built for; when
// this was written it ran at 0.543 m/s over 600 s, 95% of the sweep's best serpenoid (0.570 m/s).
TEST(CreditProbe, TheSnakesWholeWaveMovesItNearTheReference) {
  const LoadedConfig config = cycle_robot("snake6");
  CreditOptions options;
  options.seconds = 60.0;
  auto r = run_credit_probe(config, profile_of(config), options);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(r->speed_mps, 0.45);
  EXPECT_EQ(r->periods, 600);
  EXPECT_EQ(r->horizon, 3);
  EXPECT_EQ(r->head.other_n, 0u);
  EXPECT_TRUE(std::isnan(r->head.samples_needed));  // nothing to compare with
}

// With the followers mostly copying, copying is what the credited reward rewards: d > 0 for the followers,
// and the random decisions split as they should (about 1 - p + p / 6 of them off the wave).
TEST(CreditProbe, CopyingIsRewardedWhenTheBodyMostlyCopies) {
  const LoadedConfig config = cycle_robot("snake6");
  CreditOptions options;
  options.head = 0.9;
  options.follow = 0.9;
  options.seconds = 120.0;
  options.mission.reward = RewardKind::kHeading;  // the reward docs/learning.md's probe tables were measured with
  auto r = run_credit_probe(config, profile_of(config), options);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(r->followers.d, 0.1);
  EXPECT_GT(r->followers.wave_mean, r->followers.other_mean);
  EXPECT_TRUE(std::isfinite(r->followers.samples_needed));
  const double off = static_cast<double>(r->followers.other_n) / static_cast<double>(r->followers.other_n + r->followers.wave_n);
  EXPECT_NEAR(off, 0.1 * 5.0 / 6.0, 0.02);
  EXPECT_EQ(r->followers.wave_n + r->followers.other_n, 4u * 1200u);
}

TEST(CreditProbe, SameSeedSameFigures) {
  const LoadedConfig config = cycle_robot("multiped6");
  CreditOptions options;
  options.head = 0.5;
  options.follow = 0.5;
  options.seconds = 30.0;
  auto a = run_credit_probe(config, profile_of(config), options);
  auto b = run_credit_probe(config, profile_of(config), options);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(to_json(*a).dump(), to_json(*b).dump());
  options.seed = 2;
  auto c = run_credit_probe(config, profile_of(config), options);
  ASSERT_TRUE(c.ok());
  EXPECT_NE(to_json(*a).dump(), to_json(*c).dump());
}

TEST(CreditProbe, ALevelsAlphabetIsRefused) {
  const LoadedConfig config = levels_robot("snake6");
  auto r = run_credit_probe(config, profile_of(config), CreditOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cycle alphabet"), std::string::npos) << r.error().message;
}

TEST(CliCredit, PrintsJson) {
  const std::string robot = robot_file_with_alphabet("snake6", "cycle");
  const Outcome o = vertebra("credit --robot " + robot + " --head 0.5 --follow 0.5 --seconds 5 --json");
  ASSERT_EQ(o.status, 0) << o.output;
  const nlohmann::json j = nlohmann::json::parse(o.output);
  for (const char* key : {"speed_mps", "periods", "horizon", "alpha", "head", "followers"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["followers"].contains("samples_needed_per_side"));
  EXPECT_EQ(j["periods"], 50);
}

TEST(CliCredit, BadInputExitsWithTwoAndSaysWhy) {
  const std::string robot = robot_file_with_alphabet("snake6", "cycle");
  const std::string levels = robot_file_with_alphabet("snake6", "levels");
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"credit --robot " + robot + " --head 2", "--head"},
      {"credit --robot " + robot + " --follow -0.1", "--follow"},
      {"credit --robot " + robot + " --seconds 0", "--seconds"},
      {"credit --robot " + robot + " --horizon many", "--horizon"},
      {"credit --robot " + levels + " --seconds 1", "cycle alphabet"},
      {"credit --head 0.5", "--robot"},
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(mentions(o, c.mention)) << c.args << "\n" << o.output;
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
