// The run-directory reader: a gait run and a learning run load; the net progress series of a straight line is
// its speed; a missing directory, a missing or malformed log.csv, and a bad trajectory.bin are Errors naming
// the file (and the line); the goal is read from summary.json.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim_host/viz/run_data.hpp"
#include "sim_host/viz/run_plots.hpp"
#include "support.hpp"

namespace vertebra::viz::test {
namespace {

TEST(LoadRun, GaitRunHasTrajectoryAndLog) {
  const std::string dir = scratch_dir();
  make_gait_run(dir);
  auto run = load_run(dir);
  ASSERT_TRUE(run.ok()) << run.error().message;
  ASSERT_TRUE(run->trajectory.has_value());
  EXPECT_GT(run->trajectory->frames.size(), 10u);
  EXPECT_EQ(run->trajectory->shapes.size(), 6u);
  EXPECT_GT(run->log.rows.size(), 10u);
  EXPECT_TRUE(run->learning.rows.empty());
}

TEST(LoadRun, StraightLineNetProgressIsItsSpeed) {
  const std::string dir = scratch_dir();
  make_learning_run(dir, 0.2, 30.0);
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_TRUE(run.ok()) << run.error().message;
  EXPECT_DOUBLE_EQ(run->period, 0.1);
  ASSERT_TRUE(run->reference_net_speed_mps.has_value());
  EXPECT_DOUBLE_EQ(*run->reference_net_speed_mps, 0.56);
  EXPECT_EQ(run->goal.kind, GoalMark::Kind::kDirection);
  const auto series = net_progress_series(*run);
  ASSERT_FALSE(series.empty());
  // The track's first point is the first period's (no trajectory gives t = 0), so the first window is a
  // period short; from then on the straight line gives its speed.
  for (std::size_t i = 1; i < series.size(); ++i) EXPECT_NEAR(series[i].second, 0.2, 1e-3) << "at " << series[i].first;
}

TEST(LoadRun, MissingDirectoryIsNamed) {
  auto run = load_run("/nonexistent/run");
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("/nonexistent/run"), std::string::npos);
}

TEST(LoadRun, MissingTrajectoryIsNamedWhenNeeded) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  auto run = load_run(dir);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("trajectory.bin"), std::string::npos);
}

TEST(LoadRun, BadCsvLineIsNamed) {
  const std::string dir = scratch_dir();
  write_file(dir, "log.csv", "t,com_x,com_y,speed_mps\n0.1,0,0,0\n0.2,zero,0,0\n0.3,0,0,0\n");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("log.csv:3"), std::string::npos) << run.error().message;
}

TEST(LoadRun, LogWithoutTheNeededColumnsIsNamed) {
  const std::string dir = scratch_dir();
  write_file(dir, "log.csv", "t,x\n0.1,0\n");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("com_x"), std::string::npos) << run.error().message;
}

TEST(LoadRun, HalfWrittenLastLineIsDropped) {
  const std::string dir = scratch_dir();
  write_file(dir, "log.csv", "t,com_x,com_y,speed_mps\n0.1,0,0,0\n0.2,0.1,0,1\n0.3,0.2");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_TRUE(run.ok()) << run.error().message;
  EXPECT_EQ(run->log.rows.size(), 2u);
}

TEST(LoadRun, BadTrajectoryIsNamed) {
  const std::string dir = scratch_dir();
  make_gait_run(dir);
  write_file(dir, "trajectory.bin", "garbage");
  auto run = load_run(dir);
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("trajectory.bin"), std::string::npos);
}

TEST(LoadRun, BadSummaryIsNamed) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  write_file(dir, "summary.json", "{ not json");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("summary.json"), std::string::npos);
}

TEST(LoadRun, DecisionsAreReadWhenThere) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  auto without = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_TRUE(without.ok()) << without.error().message;
  EXPECT_TRUE(without->decisions.empty());
  write_file(dir, "decisions.csv",
             "t,m1_rule,m2_rule\n0.100000,random,forall i: (x1=2) & (y=4) -> r=0.173 (n=57)\n"
             "0.200000,forall i: (i=1) & (y=0) -> r=-0.010 (n=3),none\n0.300000,rand");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_TRUE(run.ok()) << run.error().message;
  ASSERT_EQ(run->decisions.t.size(), 2u) << "the half-written last line is left out";
  ASSERT_EQ(run->decisions.rules[0].size(), 2u);
  EXPECT_EQ(run->decisions.rules[0][0], "random");
  EXPECT_EQ(run->decisions.rules[0][1], "forall i: (x1=2) & (y=4) -> r=0.173 (n=57)");
  EXPECT_EQ(run->decisions.rules[1][1], "none");
  EXPECT_EQ(run->decisions.row_at(0.05), -1);
  EXPECT_EQ(run->decisions.row_at(0.1), 0);
  EXPECT_EQ(run->decisions.row_at(0.25), 1);
  EXPECT_EQ(run->decisions.row_at(9.0), 1);
}

TEST(LoadRun, BadDecisionsLineIsNamed) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  write_file(dir, "decisions.csv", "t,m1_rule,m2_rule\n0.1,random,random\n0.2,random\n0.3,random,random\n");
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_FALSE(run.ok());
  EXPECT_NE(run.error().message.find("decisions.csv:3"), std::string::npos) << run.error().message;
}

TEST(GoalFromSummary, PointAndDirection) {
  const auto point = goal_from_summary(nlohmann::json::parse(R"({"goal": {"kind": "point", "point": [2, 1]}})"));
  EXPECT_EQ(point.kind, GoalMark::Kind::kPoint);
  EXPECT_DOUBLE_EQ(point.point.x, 2.0);
  EXPECT_GT(point.radius_m, 0.0);
  const auto none = goal_from_summary(nlohmann::json::parse(R"({"goal": {"kind": "point", "point": "here"}})"));
  EXPECT_EQ(none.kind, GoalMark::Kind::kNone);
}

TEST(LearningCurves, ThreePanelsForALearningRunOneForAGait) {
  const std::string dir = scratch_dir();
  make_learning_run(dir);
  auto run = load_run(dir, {.trajectory = false, .log = true});
  ASSERT_TRUE(run.ok());
  const Figure f = learning_curves_figure(*run);
  ASSERT_EQ(f.panels.size(), 3u);
  bool net = false;
  for (const Series& s : f.panels[0].series) net = net || s.label == "net progress";
  EXPECT_TRUE(net) << "the progress panel shows net progress";

  const std::string gait = scratch_dir("gait");
  make_gait_run(gait);
  auto scripted = load_run(gait);
  ASSERT_TRUE(scripted.ok());
  EXPECT_EQ(learning_curves_figure(*scripted).panels.size(), 1u);
}

TEST(RunningMean, AveragesWhatThereIsSoFar) {
  EXPECT_EQ(running_mean({2, 4, 6, 8}, 2), (std::vector<double>{2, 3, 5, 7}));
  EXPECT_TRUE(running_mean({}, 3).empty());
}

}  // namespace
}  // namespace vertebra::viz::test
