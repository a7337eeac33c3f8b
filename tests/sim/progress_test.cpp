// Net progress from a centre-of-mass track (progress.hpp), the goal's geometry and command-line forms
// (goal.hpp), and an output directory that still holds an earlier run (run_dir.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "sim_host/goal.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/run_dir.hpp"
#include "support.hpp"

namespace vertebra::sim::test {
namespace {

ComTrack track_of(double seconds, const auto& position) {
  ComTrack t;
  t.period = 0.1;
  const auto n = static_cast<int>(std::lround(seconds / t.period));
  for (int i = 0; i <= n; ++i) t.points.push_back(position(0.1 * i));
  return t;
}

TEST(NetProgress, AStraightLineIsItsOwnSpeedAndPerfectlyStraight) {
  const ComTrack t = track_of(100.0, [](double s) { return Vec3{0.3 * s, 0.1 * s, 0.02}; });
  const NetProgress p = net_progress(t);
  EXPECT_NEAR(p.window_s, 60.0, 1e-9);
  EXPECT_NEAR(p.net_speed_mps, std::hypot(0.3, 0.1), 1e-9);
  EXPECT_NEAR(p.straightness, 1.0, 1e-9);
  EXPECT_NEAR(p.path_speed_mps, p.net_speed_mps, 1e-9);
}

TEST(NetProgress, ACircleMakesNoNetProgressHoweverFastItIsRun) {
  // 0.5 m/s round a circle of radius 0.5 m: one lap every 2 pi s; 60 s is 9.55 laps.
  const ComTrack t = track_of(120.0, [](double s) { return Vec3{0.5 * std::cos(s), 0.5 * std::sin(s), 0.0}; });
  const NetProgress p = net_progress(t);
  EXPECT_LT(p.net_speed_mps, 1.0 / 60.0);  // at most a diameter in a minute
  EXPECT_NEAR(p.path_speed_mps, 0.5, 0.01);
  EXPECT_LT(p.straightness, 0.04);
}

TEST(NetProgress, OnlyTheHorizontalPlaneCountsAndAShortTrackUsesItsWholeLength) {
  const ComTrack t = track_of(20.0, [](double s) { return Vec3{0.2 * s, 0.0, 0.1 * std::sin(10.0 * s)}; });
  const NetProgress p = net_progress(t);
  EXPECT_NEAR(p.window_s, 20.0, 1e-9);
  EXPECT_NEAR(p.net_speed_mps, 0.2, 1e-9);
  EXPECT_NEAR(p.straightness, 1.0, 1e-9);
  EXPECT_EQ(net_progress(ComTrack{}).net_speed_mps, 0.0);
}

TEST(NetProgress, TimeToASpeedWatchesTheTenSecondNetSpeed) {
  // Still for 30 s, then 0.2 m/s.
  const ComTrack t = track_of(60.0, [](double s) { return Vec3{s < 30.0 ? 0.0 : 0.2 * (s - 30.0), 0.0, 0.0}; });
  const auto half = time_to_net_speed(t, 0.1);  // 5 s of motion in the last 10 s
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(*half, 35.0, 0.11);
  EXPECT_FALSE(time_to_net_speed(t, 0.25).has_value());
  EXPECT_EQ(running_net_speed(t).size(), t.points.size() - 100u);
}

TEST(Goal, DirectionsAndPointsAreInTheStartFrame) {
  const Vec3 com{1.0, 2.0, 0.02};
  const Vec3 heading{0.0, 1.0, 0.0};  // facing +y
  auto left = goal_from_heading_deg(90.0);
  ASSERT_TRUE(left.ok());
  const WorldGoal w = resolve_goal(*left, com, heading);
  EXPECT_NEAR(w.direction.x, -1.0, 1e-12);  // 90 degrees counterclockwise from +y is -x
  EXPECT_NEAR(w.direction.y, 0.0, 1e-12);
  EXPECT_NEAR(goal_bearing(w, com, heading), std::numbers::pi / 2.0, 1e-12);
  auto point = parse_goal_point("3,-1");
  ASSERT_TRUE(point.ok());
  const WorldGoal p = resolve_goal(*point, com, heading);
  EXPECT_NEAR(p.point.x, 2.0, 1e-12);  // 1 m to the right of a robot facing +y is +x
  EXPECT_NEAR(p.point.y, 5.0, 1e-12);
  EXPECT_NEAR(goal_distance(p, com), std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(goal_progress(p, com, p.point), std::sqrt(10.0), 1e-12);  // arriving is the whole distance
  EXPECT_NEAR(goal_progress(w, com, Vec3{0.0, 2.0, 0.0}), 1.0, 1e-12);  // 1 m along -x
}

TEST(Goal, BadCommandLineFormsSayWhatIsWrong) {
  for (const char* bad : {"", "3", "3,", ",4", "3,4,5", "a,b", "nan,1", "1,inf", "0,0"}) {
    auto g = parse_goal_point(bad);
    ASSERT_FALSE(g.ok()) << bad;
    EXPECT_NE(g.error().message.find("--goal"), std::string::npos) << g.error().message;
  }
  EXPECT_FALSE(goal_from_heading_deg(std::nan("")).ok());
  EXPECT_FALSE(goal_from_heading_deg(400.0).ok());
  EXPECT_EQ(parse_reward_kind("goal"), RewardKind::kGoal);
  EXPECT_EQ(parse_reward_kind("heading"), RewardKind::kHeading);
  EXPECT_FALSE(parse_reward_kind("speed").has_value());
}

TEST(RunDir, AnEarlierRunIsRefusedOrClearedButNothingElseIsTouched) {
  const std::string dir = scratch_dir();
  write_file(dir, "summary.json", "{}");
  write_file(dir, "notes.txt", "mine");
  std::filesystem::create_directories(dir + "/rules");
  write_file(dir + "/rules", "module_1.txt", "forall i: (y=0) -> r=0.1 (n=3)");
  auto refused = prepare_run_dir(dir, false);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("summary.json, rules"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("--overwrite"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  ASSERT_TRUE(prepare_run_dir(dir, true).ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/rules"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/notes.txt"));
  EXPECT_TRUE(prepare_run_dir(dir, false).ok());  // nothing of a run is left
  EXPECT_TRUE(prepare_run_dir(dir + "/new/deeper", false).ok());
}

TEST(RunDir, AnEarlierDecisionsFileIsRefusedOrCleared) {
  // A run that writes no decisions.csv (sim, hil) must not leave an earlier learn run's beside its own files.
  const std::string dir = scratch_dir();
  write_file(dir, "decisions.csv", "t,m1_rule\n0.1,random\n");
  auto refused = prepare_run_dir(dir, false);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("decisions.csv"), std::string::npos) << refused.error().message;
  ASSERT_TRUE(prepare_run_dir(dir, true).ok());
  EXPECT_FALSE(std::filesystem::exists(dir + "/decisions.csv"));
}

}  // namespace
}  // namespace vertebra::sim::test
