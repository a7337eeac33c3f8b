// `vertebra baseline`: a short run writes the learning runs' figures; every mistake in its flags exits with
// status 2 before anything is written, naming the flag and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::baselines::test {
namespace {

using vertebra::test::Outcome;
using vertebra::test::vertebra;

TEST(BaselineCli, AShortRunWritesTheFigures) {
  const std::string dir = scratch_dir();
  const Outcome o = vertebra("baseline --method q --robot configs/snake6.toml --seconds 12 --seed 2 --out " + dir);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(o.mentions("net progress")) << o.output;
  const nlohmann::json s = nlohmann::json::parse(vertebra::test::read_file(dir + "/summary.json"));
  for (const char* key : {"net_speed_mps", "straightness", "fraction_of_reference", "time_to_half_reference_s",
                          "time_to_80pct_reference_s", "reward_speed_mps", "heading_speed_mps", "settings"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  EXPECT_EQ(s["method"], "q");
  EXPECT_EQ(s["seconds"], 12.0);
  EXPECT_EQ(csv_column(dir + "/log.csv", "t").size(), 120u);
  EXPECT_EQ(csv_column(dir + "/learning.csv", "m5_output").size(), 120u);
  // An earlier run is not overwritten without --overwrite.
  const Outcome again = vertebra("baseline --method q --robot configs/snake6.toml --seconds 12 --out " + dir);
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(again.mentions("--overwrite")) << again.output;
}

TEST(BaselineCli, BadFlagsSayWhatIsWrong) {
  const std::string dir = scratch_dir();
  const std::string base = "baseline --robot configs/snake6.toml --seconds 20 --out " + dir + " ";
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"baseline --robot configs/snake6.toml --out " + dir, "--method"},
      {base + "--method cmaes", "unknown method 'cmaes' (spsa, es or q)"},
      {base + "--method q --set gain=0.1", "'gain' is a setting of --method spsa, not of q"},
      {base + "--method spsa --set gain", "expected NAME=VALUE"},
      {base + "--method spsa --set gain=-1", "'gain' must be in [0, 10]"},
      {base + "--method spsa --set min_frequency_hz=3", "min_frequency_hz must be below max_frequency_hz"},
      {base + "--method es --goal 3,1", "--goal: es resets the robot"},
      {base + "--method es --set episode_s=30", "the budget holds no evaluation"},
      {base + "--method q --seconds nan", "--seconds"},
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(o.mentions(c.mention)) << c.args << " should mention: " << c.mention << "\n" << o.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/log.csv")) << c.args;
  }
}

}  // namespace
}  // namespace vertebra::sim::baselines::test
