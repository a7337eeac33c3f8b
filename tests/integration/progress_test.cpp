// `vertebra learn --progress` with stderr a pipe (not a terminal): plain lines every 10 simulated seconds. At
// t = 10 s, the end of a 10 s run, the line says 100% and no time left, the 10 s mean of net progress is the
// run's own net speed (summary.json: over the whole 10 s track), and the rule counts are learning.csv's last row:
// the mean of every module's common rules and the sum of their specific rules.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

TEST(Progress, PlainLineAtTheEndShowsTheRunsOwnFigures) {
  const std::string out = scratch_dir() + "/run";
  const vertebra::test::Outcome o = vertebra::test::vertebra(
      "learn --robot configs/snake6.toml --seconds 10 --seed 3 --no-trajectory --progress --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  const nlohmann::json summary = nlohmann::json::parse(read_file(out + "/summary.json"));
  const auto rows = read_csv(out + "/learning.csv");
  ASSERT_GE(rows.size(), 2u);
  ASSERT_EQ(rows.front()[3], "common_rules");
  ASSERT_EQ(rows.front()[4], "specific_rules");
  char expected[200];
  std::snprintf(expected, sizeof expected,
                "t=10.0 s of 10 s  100%%  0 s left  net %.3f m/s (10 s mean)  "
                "rules: common %.1f a module, specific %s in all 5\n",
                summary["net_speed_mps"].get<double>(), std::stod(rows.back()[3]), rows.back()[4].c_str());
  EXPECT_TRUE(o.mentions(expected)) << "expected: " << expected << "output:\n" << o.output;
  // One line only: the end of a 10 s run is its only 10 s mark.
  EXPECT_EQ(o.output.find("t="), o.output.rfind("t=")) << o.output;
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
