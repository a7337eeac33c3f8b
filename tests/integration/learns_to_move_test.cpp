// The robots learn gaits that get somewhere: short, fixed-seed learning runs must end with net progress (the
// centre of mass's straight-line displacement over the last 60 s, divided by 60 s) and straightness above stated
// thresholds, a goal run must end closer to its goal than it started, and what the modules were paid for must be
// progress towards the goal, not the speed along the body's own heading. The runs are deterministic (same seed,
// same bytes), so the tests are not flaky; the thresholds come from the learner's measured behaviour and are
// raised as it improves (docs/learning.md reports the 20-seed benchmark).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

constexpr double kSeconds = 120.0;
constexpr double kGoalSeconds = 180.0;

struct Case {
  const char* robot;
  std::uint64_t seed;
  // When these were set (the step alphabet's defaults, the bearing for every module) snake6 seed 2 ended at
  // 0.395 m/s net, straightness 0.78 (71% of its reference gait), and multiped6 seed 2 at 0.225 m/s, 0.97 (87%).
  // The thresholds are about 75% of those, and far above a robot that goes round in circles (a few cm/s of net
  // progress, straightness under 0.3).
  double min_net_mps;
  double min_straightness;
};

void expect_moves(const Case& c) {
  const std::string dir = scratch_dir();
  const nlohmann::json summary = learn(c.robot, kSeconds, c.seed, dir);
  ASSERT_TRUE(summary.contains("net_speed_mps")) << summary.dump(2);
  const double net = summary["net_speed_mps"].get<double>();
  const double straightness = summary["straightness"].get<double>();
  ::testing::Test::RecordProperty("net_speed_mps", std::to_string(net));
  std::printf("%s seed %llu, %.0f s: net progress %.4f m/s (threshold %.3f), straightness %.2f (threshold %.2f), "
              "%.0f%% of the reference\n",
              c.robot, static_cast<unsigned long long>(c.seed), kSeconds, net, c.min_net_mps, straightness,
              c.min_straightness, 100.0 * summary.value("fraction_of_reference", 0.0));
  EXPECT_GT(net, c.min_net_mps);
  EXPECT_GT(straightness, c.min_straightness);
  EXPECT_TRUE(summary["module_failures"].empty());
}

TEST(LearnsToMove, Snake6GetsSomewhere) { expect_moves({"snake6", 2, 0.3, 0.6}); }

TEST(LearnsToMove, Multiped6GetsSomewhere) { expect_moves({"multiped6", 2, 0.16, 0.8}); }

// Sent to a point 5 m away at 60 degrees off its initial heading, the snake reaches it (comes within 0.5 m) and
// ends closer to it than it started. Seed 9 reached it at 133.6 s, came within 0.11 m and ended 0.42 m from it
// after 180 s (measured when this was written).
TEST(LearnsToMove, Snake6ApproachesAGoalPoint) {
  const std::string dir = scratch_dir();
  Mission mission;
  mission.goal.kind = Goal::Kind::kPoint;
  mission.goal.ahead_m = 5.0 * std::cos(60.0 * 3.14159265358979 / 180.0);
  mission.goal.left_m = 5.0 * std::sin(60.0 * 3.14159265358979 / 180.0);
  const nlohmann::json summary = learn("snake6", kGoalSeconds, 9, dir, {}, "", mission);
  const nlohmann::json& goal = summary.at("goal");
  ASSERT_EQ(goal.at("kind"), "point") << summary.dump(2);
  const double start = goal.at("start_distance_m").get<double>();
  const double end = goal.at("final_distance_m").get<double>();
  const double closest = goal.at("closest_distance_m").get<double>();
  std::printf("snake6 seed 9, goal 5 m at 60 degrees: %.2f m at the start, %.2f m at the end, closest %.2f m\n",
              start, end, closest);
  EXPECT_NEAR(start, 5.0, 0.01);
  EXPECT_LT(closest, kGoalReachedRadiusM);
  EXPECT_TRUE(goal.at("reached_s").is_number()) << goal.dump();
  EXPECT_LT(end, start - 1.0);
}

// The reward the modules learned from (log.csv's speed_mps, what REWARD carried) is the centre of mass's
// progress along the goal direction fixed at the start, not the speed along the body's current heading.
TEST(LearnsToMove, TheHeadingProjectedSpeedDecidesNothingByDefault) {
  const std::string dir = scratch_dir();
  const nlohmann::json summary = learn("snake6", 30.0, 2, dir);
  EXPECT_EQ(summary.at("reward"), "goal");
  const nlohmann::json& goal = summary.at("goal");
  ASSERT_EQ(goal.at("kind"), "direction");
  const double gx = goal.at("direction")[0].get<double>();
  const double gy = goal.at("direction")[1].get<double>();
  const auto rows = read_csv(dir + "/log.csv");
  ASSERT_GT(rows.size(), 100u);
  const auto column = [&rows](const std::string& name) {
    for (std::size_t i = 0; i < rows[0].size(); ++i) {
      if (rows[0][i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t x = column("com_x"), y = column("com_y"), reward = column("speed_mps"),
                    heading = column("heading_speed_mps");
  double differs = 0.0;
  for (std::size_t r = 2; r < rows.size(); ++r) {
    const double along = ((std::stod(rows[r][x]) - std::stod(rows[r - 1][x])) * gx +
                          (std::stod(rows[r][y]) - std::stod(rows[r - 1][y])) * gy) / 0.1;
    EXPECT_NEAR(std::stod(rows[r][reward]), along, 2e-5) << "row " << r;  // log.csv rounds to 1e-6 m
    differs = std::max(differs, std::fabs(std::stod(rows[r][heading]) - std::stod(rows[r][reward])));
  }
  EXPECT_GT(differs, 0.01);  // the heading-projected speed is a different series
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
