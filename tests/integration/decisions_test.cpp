// DIR/decisions.csv (sim_host/lockstep/decision_log.hpp): one row per control period, at learning.csv's times;
// each module's deciding rule emits the output learning.csv says the module sent (the rule's y), and it is
// "random" exactly where learning.csv's m<i>_random is 1. A specific rule names its own module (i=<module>).
// A module whose node was stopped decides nothing: "none" from then on.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// Checks out/decisions.csv against out/learning.csv; counts the rows' deciding rules and random outputs.
void check_against_learning(const std::string& out, int& rules, int& randoms) {
  ASSERT_TRUE(std::filesystem::is_regular_file(out + "/decisions.csv"));
  const auto decisions = read_csv(out + "/decisions.csv");
  const auto learning = read_csv(out + "/learning.csv");
  ASSERT_GE(learning.size(), 2u);
  ASSERT_EQ(decisions.size(), learning.size()) << "one row per period, and the header";
  const int modules = 5;
  std::vector<std::string> header = {"t"};
  for (int m = 1; m <= modules; ++m) header.push_back("m" + std::to_string(m) + "_rule");
  ASSERT_EQ(decisions[0], header);
  const int t_col = column(learning[0], "t");
  ASSERT_GE(t_col, 0);
  for (std::size_t r = 1; r < decisions.size(); ++r) {
    const auto& row = decisions[r];
    ASSERT_EQ(row.size(), header.size()) << "row " << r;
    EXPECT_EQ(row[0], learning[r][static_cast<std::size_t>(t_col)]) << "row " << r;
    for (int m = 1; m <= modules; ++m) {
      const std::string prefix = "m" + std::to_string(m) + "_";
      const int out_col = column(learning[0], prefix + "output");
      const int random_col = column(learning[0], prefix + "random");
      ASSERT_GE(out_col, 0);
      ASSERT_GE(random_col, 0);
      const std::string& rule = row[static_cast<std::size_t>(m)];
      const bool random = learning[r][static_cast<std::size_t>(random_col)] == "1";
      ASSERT_NE(rule, "none") << "row " << r << " module " << m << ": every node decides in a run without kills";
      EXPECT_EQ(rule == "random", random) << "row " << r << " module " << m << ": " << rule;
      if (rule == "random") {
        ++randoms;
        continue;
      }
      ++rules;
      EXPECT_EQ(rule.rfind("forall i: ", 0), 0u) << rule;
      const std::string y = "(y=" + learning[r][static_cast<std::size_t>(out_col)] + ") -> r=";
      EXPECT_NE(rule.find(y), std::string::npos) << "row " << r << " module " << m << ": " << rule << " vs " << y;
      EXPECT_NE(rule.find(" (n="), std::string::npos) << rule;
      if (rule.find("(i=") != std::string::npos) {
        EXPECT_NE(rule.find("(i=" + std::to_string(m) + ")"), std::string::npos) << "module " << m << ": " << rule;
      }
    }
  }
}

TEST(Decisions, OneRowPerPeriodAndTheRuleEmitsTheOutput) {
  // The shipped snake6 decides by the optimistic rule, every output by some rule: never at random.
  const std::string out = scratch_dir();
  learn("snake6", 30.0, 3, out);
  int rules = 0, randoms = 0;
  check_against_learning(out, rules, randoms);
  EXPECT_EQ(rules, 300 * 5);
  EXPECT_EQ(randoms, 0);
}

TEST(Decisions, RandomExactlyWhereLearningSaysRandom) {
  // Best-law decisions with exploration: outputs at random (no law yet, or exploring) beside law-decided ones.
  const std::string dir = scratch_dir();
  const std::string file = write_file(dir, "snake6.toml", read_file(source_path("configs/snake6.toml")) +
                                                             "\n[learner]\ndecision = \"best_law\"\nexploration = 0.1\n");
  auto config = load_robot_config(file);
  ASSERT_TRUE(config.ok()) << config.error().message;
  LearnOptions options;
  options.seconds = 30.0;
  options.seed = 3;
  options.out = dir + "/run";
  options.trajectory = false;
  auto summary = run_learn(config.value(), profile_of(config.value()), options);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  int rules = 0, randoms = 0;
  check_against_learning(options.out, rules, randoms);
  EXPECT_GT(rules, 0);
  EXPECT_GT(randoms, 0);
}

TEST(Decisions, AStoppedModuleDecidesNothing) {
  const std::string out = scratch_dir();
  learn("snake6", 6.0, 4, out, {{2, 3.0}});
  const auto decisions = read_csv(out + "/decisions.csv");
  ASSERT_GE(decisions.size(), 50u);
  for (std::size_t r = 1; r < decisions.size(); ++r) {
    const double t = std::stod(decisions[r][0]);
    if (t > 3.2) {
      EXPECT_EQ(decisions[r][2], "none") << "t=" << t;
    }
    if (t < 2.9) {
      EXPECT_NE(decisions[r][2], "none") << "t=" << t;
    }
    EXPECT_NE(decisions[r][1], "none") << "t=" << t;
  }
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
