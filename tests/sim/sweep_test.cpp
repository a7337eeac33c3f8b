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
  // The body it ran on, in full, so that configs/reference_speeds.toml can say what its speeds hold for.
  ASSERT_TRUE(best["body"].is_object());
  BodySignature recorded;
  for (const auto& [key, value] : best["body"].items()) recorded.emplace_back(key, value.get<double>());
  EXPECT_EQ(recorded.size(), body_signature(config).size());
  EXPECT_EQ(body_difference(recorded, config), "");
}

TEST(Sweep, RejectsTheOtherRobotsGait) {
  auto result = run_sweep(test::shipped("snake6"), single(GaitKind::kMetachronal), {});
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("metachronal"), std::string::npos);
}

TEST(ReferenceSpeeds, ShippedFileHasEverySizeAndFriction) {
  // The sizes the scaling benchmark measures (tools/bench-scaling) on the robot files' anisotropic friction, and
  // the 6s on isotropic friction too (tools/sweep-reference's default set).
  const std::pair<const char*, std::vector<int>> sizes[] = {{"snake6", {4, 6, 8, 12, 16, 24}},
                                                            {"multiped6", {4, 6, 8, 12}}};
  for (const auto& [robot, counts] : sizes) {
    for (int count : counts) {
      for (FrictionModel model : {FrictionModel::kAnisotropic, FrictionModel::kIsotropic}) {
        if (model == FrictionModel::kIsotropic && count != 6) continue;
        RobotConfig config = test::shipped(robot);
        config.set_module_count(count);
        config.friction.model = model;
        auto lookup = load_reference_speed(default_reference_speeds_path(config), config);
        ASSERT_TRUE(lookup.ok()) << lookup.error().message;
        ASSERT_TRUE(lookup->reference.has_value()) << config.name() << " " << to_string(model) << ": "
                                                   << lookup->why_none;
        EXPECT_GT(lookup->reference->speed_mps, 0.0);
        ASSERT_TRUE(lookup->reference->net_speed_mps.has_value());
        EXPECT_GT(*lookup->reference->net_speed_mps, 0.0);
        EXPECT_EQ(lookup->reference->gait, std::string(to_string(gait_for(config.kind))));
      }
    }
  }
}

TEST(ReferenceSpeeds, UnmeasuredSizeHasNoneAndSaysWhy) {
  RobotConfig config = test::shipped("snake6");
  config.set_module_count(13);
  auto lookup = load_reference_speed(default_reference_speeds_path(config), config);
  ASSERT_TRUE(lookup.ok());
  EXPECT_FALSE(lookup->reference.has_value());
  EXPECT_NE(lookup->why_none.find("no reference gait for snake13.anisotropic"), std::string::npos) << lookup->why_none;
}

TEST(ReferenceSpeeds, AnotherBodyOfTheSameSizeHasNoneAndTheDifferenceIsNamed) {
  RobotConfig config = test::shipped("snake6");
  ASSERT_TRUE(config.general());
  config.body.modules.front().length = 0.12;
  auto lookup = load_reference_speed(default_reference_speeds_path(config), config);
  ASSERT_TRUE(lookup.ok());
  EXPECT_FALSE(lookup->reference.has_value());
  EXPECT_NE(lookup->why_none.find("measured on another body: segment_length 0.12 (the reference was measured with 0.1)"),
            std::string::npos)
      << lookup->why_none;

  // The shorthand form of the same body is measured against the same entry, and differs the same way.
  RobotConfig shorthand;
  shorthand.snake.segment_length = 0.12;
  auto same = load_reference_speed(default_reference_speeds_path(shorthand), shorthand);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->why_none, lookup->why_none);
  shorthand.snake.segment_length = 0.10;
  auto found = load_reference_speed(default_reference_speeds_path(shorthand), shorthand);
  ASSERT_TRUE(found.ok());
  EXPECT_TRUE(found->reference.has_value()) << found->why_none;

  // A body of unlike modules records every module: one module longer than the others is named as such.
  RobotConfig unlike = test::shipped("snake6");
  unlike.body.modules.front().count = 5;
  ModuleConfig tail = unlike.body.modules.front();
  tail.count = 1;
  tail.length = 0.12;
  unlike.body.modules.push_back(tail);
  auto other = load_reference_speed(default_reference_speeds_path(unlike), unlike);
  ASSERT_TRUE(other.ok());
  EXPECT_FALSE(other->reference.has_value());
  EXPECT_NE(other->why_none.find("module1_length"), std::string::npos) << other->why_none;

  RobotConfig weak = test::shipped("multiped6");
  weak.servo.max_torque = 0.5;
  lookup = load_reference_speed(default_reference_speeds_path(weak), weak);
  ASSERT_TRUE(lookup.ok());
  EXPECT_FALSE(lookup->reference.has_value());
  EXPECT_NE(lookup->why_none.find("servo_max_torque 0.5"), std::string::npos) << lookup->why_none;

  RobotConfig slippery = test::shipped("snake6");
  slippery.friction.mu_across = 0.8;
  lookup = load_reference_speed(default_reference_speeds_path(slippery), slippery);
  ASSERT_TRUE(lookup.ok());
  EXPECT_NE(lookup->why_none.find("mu_across 0.8"), std::string::npos) << lookup->why_none;
}

TEST(ReferenceSpeeds, AnEntryWithoutABodyIsNotTrusted) {
  const std::string path =
      test::write_file(test::scratch_dir(), "ref.toml", "[snake6.anisotropic]\ngait = \"serpenoid\"\nspeed_mps = 0.5\n");
  auto lookup = load_reference_speed(path, test::shipped("snake6"));
  ASSERT_TRUE(lookup.ok()) << lookup.error().message;
  EXPECT_FALSE(lookup->reference.has_value());
  EXPECT_NE(lookup->why_none.find("does not record gravity"), std::string::npos) << lookup->why_none;
}

TEST(ReferenceSpeeds, ASignatureMatchesItsOwnBodyAndNoOther) {
  const RobotConfig config = test::shipped("snake6");
  const BodySignature body = body_signature(config);
  EXPECT_EQ(body_difference(body, config), "");
  RobotConfig other = config;
  other.control.period = 0.05;
  EXPECT_NE(body_difference(body, other).find("control_period 0.05"), std::string::npos);
}

TEST(ReferenceSpeeds, MalformedEntryIsReported) {
  const std::string path =
      test::write_file(test::scratch_dir(), "ref.toml", "[snake6.anisotropic]\ngait = \"serpenoid\"\nspeed_mps = \"fast\"\n");
  auto reference = load_reference_speed(path, test::shipped("snake6"));
  ASSERT_FALSE(reference.ok());
  EXPECT_NE(reference.error().message.find(path + ":3:"), std::string::npos) << reference.error().message;
  EXPECT_NE(reference.error().message.find("snake6.anisotropic.speed_mps"), std::string::npos);

  const std::string bad_body = test::write_file(test::scratch_dir(), "ref2.toml",
                                                "[snake6.anisotropic]\nspeed_mps = 0.5\nbody = { gravity = \"down\" }\n");
  reference = load_reference_speed(bad_body, test::shipped("snake6"));
  ASSERT_FALSE(reference.ok());
  EXPECT_NE(reference.error().message.find("snake6.anisotropic.body.gravity"), std::string::npos)
      << reference.error().message;
}

}  // namespace
}  // namespace vertebra::sim
