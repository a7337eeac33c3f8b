// The sweep: grid enumeration, choosing the best point, the files it writes; the reference speeds file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim_host/reference_speeds.hpp"
#include "sim_host/sweep.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

SweepGrid single(GaitKind kind) {
  SweepGrid grid;
  grid.kind = kind;
  const Gait defaults = Gait::defaults(kind);
  for (std::size_t p = 0; p < gait_parameters(kind).size(); ++p) grid.values.push_back({defaults.values[p]});
  return grid;
}

TEST(SweepGrid, EnumeratesEveryCombinationOnce) {
  SweepGrid grid = single(GaitKind::kSerpenoid);
  grid.values[0] = {0.4, 0.8};
  grid.values[1] = {0.5, 1.0, 1.5};
  EXPECT_EQ(grid.points().size(), 6u);
  // A vertical phase is only varied where there is a vertical wave.
  grid.values[3] = {0.0, 0.3};
  grid.values[4] = {0.0, 1.0, 2.0};
  EXPECT_EQ(grid.points().size(), 6u * (1u + 3u));
  grid.values[2].clear();
  EXPECT_TRUE(grid.points().empty());
}

TEST(SweepGrid, DefaultGridsAreSmall) {
  // A few minutes per robot on one core at a few hundred times real time.
  EXPECT_LE(SweepGrid::defaults(GaitKind::kSerpenoid).points().size(), 1000u);
  EXPECT_LE(SweepGrid::defaults(GaitKind::kMetachronal).points().size(), 1000u);
  EXPECT_GE(SweepGrid::defaults(GaitKind::kSerpenoid).points().size(), 100u);
}

TEST(Sweep, FindsTheMovingGaitAndWritesItsFiles) {
  const RobotConfig config = test::shipped("snake6");
  SweepGrid grid = single(GaitKind::kSerpenoid);
  grid.values[0] = {0.0, 0.8};
  SweepOptions options;
  options.seconds = 4.0;
  options.warmup = 1.0;
  int calls = 0;
  options.progress = [&calls](std::size_t, std::size_t n, const Gait&, const GaitRunResult&) {
    ++calls;
    EXPECT_EQ(n, 2u);
  };
  auto result = run_sweep(config, grid, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->points.size(), 2u);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(result->best, 1u);
  EXPECT_GT(result->points[1].speed_mps, 0.2);
  EXPECT_LT(std::abs(result->points[0].speed_mps), 0.01);

  const std::string dir = test::scratch_dir();
  ASSERT_TRUE(write_sweep(dir, config, *result, options, 0.625).ok());
  const std::string csv = test::read_file(dir + "/sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "amplitude,frequency,phase_lag,vertical_amplitude,vertical_phase,speed_mps,speed_body_lengths_per_s");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  const auto best = nlohmann::json::parse(test::read_file(dir + "/best.json"));
  EXPECT_EQ(best["robot"], "snake6");
  EXPECT_EQ(best["friction"], "anisotropic");
  EXPECT_EQ(best["gait"], "serpenoid");
  EXPECT_DOUBLE_EQ(best["parameters"]["amplitude"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(best["speed_mps"].get<double>(), result->points[1].speed_mps);
}

TEST(Sweep, RejectsTheOtherRobotsGait) {
  auto result = run_sweep(test::shipped("snake6"), single(GaitKind::kMetachronal), {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("metachronal"), std::string::npos);
}

TEST(ReferenceSpeeds, ShippedFileHasEveryRobotAndFriction) {
  for (const char* robot : {"snake6", "multiped6"}) {
    for (FrictionModel model : {FrictionModel::kAnisotropic, FrictionModel::kIsotropic}) {
      RobotConfig config = test::shipped(robot);
      config.friction.model = model;
      const std::string path = default_reference_speeds_path(config);
      auto reference = load_reference_speed(path, config);
      ASSERT_TRUE(reference.ok()) << reference.error().message;
      ASSERT_TRUE(reference->has_value()) << robot << " " << to_string(model);
      EXPECT_GT((*reference)->speed_mps, 0.0);
      EXPECT_EQ((*reference)->gait, std::string(to_string(gait_for(config.kind))));
    }
  }
}

TEST(ReferenceSpeeds, UnknownRobotHasNone) {
  RobotConfig config = test::shipped("snake6");
  config.set_module_count(13);
  auto reference = load_reference_speed(default_reference_speeds_path(config), config);
  ASSERT_TRUE(reference.ok());
  EXPECT_FALSE(reference->has_value());
}

TEST(ReferenceSpeeds, MalformedEntryIsReported) {
  const std::string path =
      test::write_file(test::scratch_dir(), "ref.toml", "[snake6.anisotropic]\ngait = \"serpenoid\"\nspeed_mps = \"fast\"\n");
  auto reference = load_reference_speed(path, test::shipped("snake6"));
  ASSERT_FALSE(reference.ok());
  EXPECT_NE(reference.error().message.find(path + ":3:"), std::string::npos) << reference.error().message;
  EXPECT_NE(reference.error().message.find("snake6.anisotropic.speed_mps"), std::string::npos);
}

}  // namespace
}  // namespace vertebra::sim
