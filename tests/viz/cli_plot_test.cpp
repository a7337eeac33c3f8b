// `vertebra plot`: a learning run and a gait run give learning_curves and path as PNG and SVG in RUN_DIR/plots
// (or --out); a missing run directory, a run without log.csv and a bad flag exit with status 2 and say what.
#include <gtest/gtest.h>

#include <filesystem>

#include "support.hpp"

namespace vertebra::viz::test {
namespace {

using vertebra::test::Outcome;
using vertebra::test::vertebra;

TEST(CliPlot, LearningRunWritesBothFigures) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  const Outcome o = vertebra("plot " + dir);
  ASSERT_EQ(o.status, 0) << o.output;
  for (const char* stem : {"learning_curves", "path"}) {
    EXPECT_TRUE(is_png(dir + "/plots/" + stem + ".png")) << stem;
    EXPECT_TRUE(is_svg(dir + "/plots/" + stem + ".svg")) << stem;
  }
}

TEST(CliPlot, GaitRunToAnotherDirectory) {
  const std::string dir = scratch_dir("run"), out = scratch_dir("out");
  make_gait_run(dir);
  const Outcome o = vertebra("plot " + dir + " --out " + out + "/figures");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(out + "/figures/path.png"));
  EXPECT_TRUE(is_svg(out + "/figures/learning_curves.svg"));
}

TEST(CliPlot, BadInputSaysWhat) {
  const std::string empty = scratch_dir();
  const struct {
    std::string args;
    std::string mention;
  } cases[] = {
      {"plot /nonexistent/run", "/nonexistent/run"},
      {"plot " + empty, "log.csv"},
      {"plot", "RUN_DIR"},
      {"plot " + empty + " --width 10", "--width"},
      {"plot " + empty + " --bogus", "--bogus"},
      {"plot --bench /nonexistent/bench.json", "/nonexistent/bench.json"},
      {"plot --compare /nonexistent/compare.json", "/nonexistent/compare.json"},
      {"plot " + empty + " --compare " + empty + "/compare.json", "one of them"},
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(o.mentions(c.mention)) << c.args << " should mention " << c.mention << "\n" << o.output;
  }
}

TEST(CliPlot, BenchReportGivesOneFigure) {
  // tools/bench-learning's layout: OUT/bench.json, OUT/<variant>/seed<N>/ per run.
  const std::string out = scratch_dir();
  make_learning_run(scratch_dir("default/seed1"), 0.2);
  make_learning_run(scratch_dir("default/seed2"), 0.3);
  write_file(out, "bench.json", R"({"robot": "configs/snake6.toml", "variants": {"default": {"runs": {
      "1": {"fraction_of_reference": 0.36, "reference_net_speed_mps": 0.56},
      "2": {"fraction_of_reference": 0.54, "reference_net_speed_mps": 0.56}}}}})");
  const Outcome o = vertebra("plot --bench " + out + "/bench.json");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(out + "/bench.png"));
  EXPECT_TRUE(is_svg(out + "/bench.svg"));
}

TEST(CliPlot, CompareReportGivesOneFigure) {
  // tools/bench-compare's layout: OUT/compare.json, OUT/<group dir>/<method>/seed<N>/ per run.
  const std::string out = scratch_dir();
  for (const char* run : {"snake6-30s/spi/seed1", "snake6-30s/spi/seed2", "snake6-30s/q/seed1", "snake6-30s/q/seed2"}) {
    make_learning_run(scratch_dir(run), run[11] == 's' ? 0.4 : 0.1);
  }
  write_file(out, "compare.json", R"({"groups": [{"robot": "snake6", "seconds": 30, "dir": "snake6-30s",
      "reference_net_speed_mps": 0.56, "methods": {"spi": {"runs": {"1": {}, "2": {}}}, "q": {"runs": {"1": {}, "2": {}}}}}]})");
  const Outcome o = vertebra("plot --compare " + out + "/compare.json");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(out + "/compare.png"));
  EXPECT_TRUE(is_svg(out + "/compare.svg"));
  write_file(out, "bad.json", R"({"groups": [{"dir": "snake6-30s", "methods": {"es": {"runs": {"4": {}}}}}]})");
  const Outcome missing = vertebra("plot --compare " + out + "/bad.json");
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(missing.mentions("snake6-30s/es/seed4")) << missing.output;
}

TEST(CliPlot, BenchReportWithAMissingRunNamesIt) {
  const std::string out = scratch_dir();
  write_file(out, "bench.json", R"({"variants": {"default": {"runs": {"7": {}}}}})");
  const Outcome o = vertebra("plot --bench " + out + "/bench.json");
  EXPECT_EQ(o.status, 2);
  EXPECT_TRUE(o.mentions("default/seed7")) << o.output;
}

TEST(CliPlot, ScalingReportGivesOneFigure) {
  // tools/bench-scaling's scaling.json: one row per robot and size.
  const std::string out = scratch_dir();
  write_file(out, "scaling.json", R"({"seeds": 10, "seconds": 600, "rows": [
      {"robot": "snake", "size": 6, "modules": 5, "net_fraction_median": 0.64, "net_fraction_q1": 0.32,
       "net_fraction_q3": 0.84, "time_to_half_median_s": 10, "common_rules_per_module": 1.5,
       "specific_rules_per_module": 0.2, "bus_load_1mbit": 0.03},
      {"robot": "snake", "size": 12, "modules": 11, "net_fraction_median": 0.4, "net_fraction_q1": 0.2,
       "net_fraction_q3": 0.6, "time_to_half_median_s": null, "common_rules_per_module": 1.2,
       "specific_rules_per_module": 0.1, "bus_load_1mbit": 0.06}]})");
  const Outcome o = vertebra("plot --scaling " + out + "/scaling.json");
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(is_png(out + "/scaling.png"));
  EXPECT_TRUE(is_svg(out + "/scaling.svg"));
}

TEST(CliPlot, ScalingReportWithAMissingFigureNamesTheRowAndKey) {
  const std::string out = scratch_dir();
  write_file(out, "scaling.json", R"({"rows": [{"robot": "snake", "modules": 5}]})");
  const Outcome o = vertebra("plot --scaling " + out + "/scaling.json");
  EXPECT_EQ(o.status, 2);
  EXPECT_TRUE(o.mentions("row 0: \"net_fraction_median\" missing")) << o.output;
  const Outcome both = vertebra("plot --scaling " + out + "/scaling.json --bench " + out + "/scaling.json");
  EXPECT_EQ(both.status, 2);
  EXPECT_TRUE(both.mentions("one of them")) << both.output;
}

}  // namespace
}  // namespace vertebra::viz::test
