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
  };
  for (const auto& c : cases) {
    const Outcome o = vertebra(c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_TRUE(o.mentions(c.mention)) << c.args << " should mention " << c.mention << "\n" << o.output;
  }
}

}  // namespace
}  // namespace vertebra::viz::test
