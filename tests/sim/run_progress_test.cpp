// --progress (run_progress.hpp): the plain line's text, the time-left estimate, plain lines only at milestones
// off a terminal, a bar redrawn in place on one; `vertebra sweep --progress` prints a line for every point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "sim_host/run_progress.hpp"
#include "support.hpp"
#include "tests/support/run_cli.hpp"

namespace vertebra::sim {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

ProgressSnapshot quarter_way() {
  ProgressSnapshot s;
  s.done = 0.25;
  s.wall_s = 30.0;
  s.position = "t=150.0 s of 600 s";
  s.net_mps = 0.31249;
  s.rules = RuleTotals{9.2, 31, 5};
  return s;
}

TEST(RunProgress, PlainLineShowsEveryFigure) {
  EXPECT_EQ(progress_line(quarter_way()),
            "t=150.0 s of 600 s   25%  1 min 30 s left  net 0.312 m/s (10 s mean)  "
            "rules: common 9.2 a module, specific 31 in all 5");
  ProgressSnapshot s = quarter_way();
  s.net_mps.reset();
  s.rules.reset();
  s.note = "best 0.4 m/s";
  EXPECT_EQ(progress_line(s), "t=150.0 s of 600 s   25%  1 min 30 s left  best 0.4 m/s");
}

TEST(RunProgress, TimeLeftScalesTheWallTimeSoFar) {
  EXPECT_FALSE(time_left_s(0.0, 5.0).has_value());
  EXPECT_DOUBLE_EQ(*time_left_s(0.25, 30.0), 90.0);
  EXPECT_DOUBLE_EQ(*time_left_s(1.0, 30.0), 0.0);
  EXPECT_EQ(duration_text(0.4), "0 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(130.0), "2 min 10 s");
  EXPECT_EQ(duration_text(3900.0), "1 h 05 min");
  EXPECT_EQ(duration_text(-1.0), "?");
}

TEST(RunProgress, OffATerminalOnlyMilestonesPrintALineEach) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressReport report(f, false);
    report.update(quarter_way(), false);
    report.update(quarter_way(), true);
    report.finish();
  }
  EXPECT_EQ(contents(f), progress_line(quarter_way()) + "\n");
  std::fclose(f);
}

TEST(RunProgress, OnATerminalABarIsRedrawnInPlace) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressReport report(f, true);
    ProgressSnapshot s = quarter_way();
    report.update(s, false);
    s.wall_s += 0.05;  // too soon to redraw
    report.update(s, true);
    s.done = 1.0;      // the end is always drawn
    report.update(s, false);
  }
  const std::string text = contents(f);
  EXPECT_EQ(text.rfind("\r[#####...............] t=150.0 s", 0), 0u) << text;
  EXPECT_NE(text.find("\r[####################] t=150.0 s of 600 s  100%  0 s left"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');  // the destructor ends the bar's line
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 2);
  std::fclose(f);
}

TEST(RunProgress, SweepPrintsALineForEveryPoint) {
  const std::string out = test::scratch_dir() + "/sweep";
  const ::vertebra::test::Outcome o = ::vertebra::test::vertebra("sweep --robot configs/snake6.toml --seconds 10 --warmup 0.5 "
                                         "--amplitude 0.6 --frequency 1 --phase-lag 0.5,1 --vertical-amplitude 0 "
                                         "--progress --out " + out);
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_TRUE(::vertebra::test::mentions(o, "gait 1 of 2   50%")) << o.output;
  EXPECT_TRUE(::vertebra::test::mentions(o, "gait 2 of 2  100%  0 s left  net ")) << o.output;
  EXPECT_TRUE(::vertebra::test::mentions(o, "m/s (10 s mean)  score ")) << o.output;
  EXPECT_FALSE(::vertebra::test::mentions(o, "best so far")) << o.output;
}

}  // namespace
}  // namespace vertebra::sim
