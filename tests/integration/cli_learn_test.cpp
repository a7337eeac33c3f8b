// `vertebra learn`: bad flags exit with status 2 and a message naming the flag; a short run writes every file
// (log.csv, learning.csv with the documented header, summary.json with its keys, rules/module_<i>.txt for every
// module).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::learning::test {
namespace {

using vertebra::test::mentions;
using vertebra::test::Outcome;
using vertebra::test::vertebra;


TEST(CliLearn, Help) {
  const Outcome help = vertebra("learn --help");
  EXPECT_EQ(help.status, 0);
  for (const char* flag : {"--robot", "--segments", "--seconds", "--seed", "--out", "--kill", "--no-trajectory",
                           "--images"}) {
    EXPECT_TRUE(mentions(help, flag)) << "learn --help lacks " << flag;
  }
}

TEST(CliLearn, BadFlagsExitWithTwoAndNameTheFlag) {
  const std::string dir = scratch_dir();
  const std::string base = "learn --robot configs/snake6.toml --seconds 1 --out " + dir + " ";
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"learn --seconds 1 --out " + dir, "--robot"},
      {"learn --robot configs/snake6.toml --seconds 1", "--out"},
      {"learn --robot configs/missing.toml --out " + dir, "configs/missing.toml"},
      {base + "--seconds -5", "--seconds"},
      {base + "--seconds later", "--seconds"},
      {base + "--seed minus-one", "--seed"},
      {base + "--segments 0", "--segments"},
      {base + "--segments 40", "24"},  // 39 joints: more modules than the firmware supports
      {base + "--kill 3", "--kill"},
      {base + "--kill x@2", "--kill"},
      {base + "--kill 3@soon", "--kill"},
      {base + "--kill 3@-1", "--kill"},
      {base + "--kill 0@1", "--kill"},
      {base + "--kill 9@1", "9"},  // the snake has modules 1..5
      {base + "--friction sticky", "--friction"},
      {base + "--bogus", "--bogus"},
      {base + "--images /proc/vertebra/images", "--images"},  // /proc takes no new directory
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(mentions(o, c.mention)) << c.args << "\n" << o.output;
  }
}

TEST(CliLearn, BadLearnerTablesExitWithTwo) {
  const std::string dir = scratch_dir();
  const std::string file =
      write_file(dir, "bad.toml", "[robot]\nkind = \"snake\"\n[learner]\nalpha = 2\nmystery = 1\n");
  const Outcome o = vertebra("learn --robot " + file + " --seconds 1 --out " + dir + "/out");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_TRUE(mentions(o, file + ":4")) << o.output;
  EXPECT_TRUE(mentions(o, "learner.alpha")) << o.output;
  EXPECT_TRUE(mentions(o, file + ":5")) << o.output;
  EXPECT_TRUE(mentions(o, "learner.mystery")) << o.output;
}

void expect_run_files(const std::string& out, int modules, double seconds, double period) {
  for (const char* f : {"log.csv", "learning.csv", "summary.json", "trajectory.bin"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + f)) << f;
  }
  const auto learning = read_csv(out + "/learning.csv");
  ASSERT_FALSE(learning.empty());
  std::vector<std::string> header = {"t", "speed_mps", "reward", "common_rules", "specific_rules", "random_share"};
  for (int i = 1; i <= modules; ++i) {
    for (const char* col : {"_common", "_specific", "_random", "_output"}) {
      header.push_back("m" + std::to_string(i) + col);
    }
  }
  EXPECT_EQ(learning[0], header);
  const auto rows = static_cast<std::size_t>(std::lround(seconds / period));
  EXPECT_EQ(learning.size(), rows + 1);
  EXPECT_EQ(read_csv(out + "/log.csv").size(), rows + 1);
  for (std::size_t r = 1; r < learning.size(); ++r) ASSERT_EQ(learning[r].size(), header.size()) << "row " << r;

  const nlohmann::json s = nlohmann::json::parse(read_file(out + "/summary.json"));
  for (const char* key : {"net_speed_mps", "straightness", "path_speed_mps", "fraction_of_reference",
                          "reference_net_speed_mps", "time_to_half_reference_s", "time_to_80pct_reference_s",
                          "reward_speed_mps", "heading_speed_mps", "heading_time_to_80pct_own_s", "goal", "reward",
                          "common_rules", "specific_rules", "first_common_rule_s", "first_specific_rule_s",
                          "random_share_last_60s", "module_failures", "module_stats", "bus", "seconds", "seed",
                          "distance_m", "command_line", "version", "profile"}) {
    EXPECT_TRUE(s.contains(key)) << "summary.json lacks " << key;
  }
  EXPECT_TRUE(s["module_failures"].empty());
  EXPECT_EQ(s["module_stats"].size(), static_cast<std::size_t>(modules));
  EXPECT_TRUE(s["net_speed_mps"].is_number());
  EXPECT_TRUE(s["fraction_of_reference"].is_number());
  EXPECT_EQ(s["reward"], "goal");  // the heading-projected speed decides nothing by default
  EXPECT_NE(s["command_line"].get<std::string>().find("learn --robot"), std::string::npos);
  EXPECT_EQ(s["profile"]["neurons"]["alphabet"], "step");
  EXPECT_TRUE(s["profile"]["learner"].contains("optimism"));

  for (int i = 1; i <= modules; ++i) {
    const std::string rules = out + "/rules/module_" + std::to_string(i) + ".txt";
    ASSERT_TRUE(std::filesystem::is_regular_file(rules)) << rules;
    for (const std::string& line : split(read_file(rules), '\n')) {
      EXPECT_EQ(line.rfind("forall i: ", 0), 0u) << rules << ": " << line;
      EXPECT_NE(line.find("-> r="), std::string::npos) << rules << ": " << line;
    }
  }
}

TEST(CliLearn, AShortSnakeRunWritesEveryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 6 --seed 2 --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(mentions(o, "net progress")) << o.output;
  expect_run_files(out, 5, 6.0, 0.1);
}

TEST(CliLearn, AShortMultipedRunWritesEveryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/multiped6.toml --seconds 4 --seed 2 --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  expect_run_files(out, 6, 4.0, 0.1);
}

TEST(CliLearn, NoTrajectoryMeansNoTrajectoryFile) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 1 --no-trajectory --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_FALSE(std::filesystem::exists(out + "/trajectory.bin"));
  EXPECT_TRUE(std::filesystem::is_regular_file(out + "/learning.csv"));
}

TEST(CliLearn, AKilledModuleIsReported) {
  const std::string out = scratch_dir() + "/run";
  const Outcome o = vertebra("learn --robot configs/snake6.toml --seconds 3 --kill 2@1.05 --no-trajectory --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(mentions(o, "module 2")) << o.output;
  const nlohmann::json s = nlohmann::json::parse(read_file(out + "/summary.json"));
  ASSERT_EQ(s["module_failures"].size(), 1u);
  EXPECT_EQ(s["module_failures"][0]["module"], 2);
}

}  // namespace
}  // namespace vertebra::sim::learning::test
