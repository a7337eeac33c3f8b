// Robots of one's own, from a robot file alone: the general body form ([[robot.module]]).
//   - The example quadruped (examples/quadruped/quadruped4.toml: four rigid modules, legs at the front and the
//     back) loads, gets its wiring from its structure (two neurons, the rear legs' hearing the front legs') and
//     learns to walk past a stated threshold on a fixed seed.
//   - snake6 and multiped6 written in the general form (configs/) run exactly as the same bodies written in the
//     shorthand form (tests/integration/data/*_shorthand.toml, the files as they were): the same seed gives the
//     same files, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "sim_host/body_plan.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/plant.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

constexpr const char* kQuadruped = "examples/quadruped/quadruped4.toml";

TEST(ModularBody, TheQuadrupedsWiringFollowsFromItsStructure) {
  const LoadedConfig config = shipped(kQuadruped);
  EXPECT_EQ(config.robot.kind, RobotKind::kMultiped);  // its modules drive legs
  EXPECT_EQ(config.robot.name(), "quadruped4");
  EXPECT_FALSE(config.robot.resizable());

  const BodyPlan plan = body_plan(config.robot);
  ASSERT_EQ(plan.modules.size(), 4u);
  ASSERT_EQ(plan.drives.size(), 2u);  // a neuron for each leg pair; the legless modules have none
  EXPECT_EQ(plan.drives[0].kind, DriveKind::kLegPair);
  EXPECT_EQ(plan.drives[0].module, 0);
  EXPECT_EQ(plan.drives[1].kind, DriveKind::kLegPair);
  EXPECT_EQ(plan.drives[1].module, 3);
  ASSERT_EQ(plan.groups.size(), 1u);  // all rigid: one trunk

  // The profile: two modules; module 2 (a follower) hears module 1's last phase, the head its own.
  const app::RobotProfile profile = profile_of(config);
  EXPECT_EQ(profile.modules, 2);
  EXPECT_EQ(profile.alphabet_kind, app::AlphabetKind::kStep);
  EXPECT_EQ(profile.inputs[0].source, app::InputSource::kFeederOutput);
  EXPECT_EQ(profile.inputs[0].scope, app::InputScope::kFollowers);
  EXPECT_EQ(profile.inputs[1].source, app::InputSource::kOwnOutput);
  EXPECT_EQ(profile.inputs[1].scope, app::InputScope::kHead);
  EXPECT_EQ(profile.left_sign, app::kMultipedLeftSign);

  // The body: one trunk and four legs; joint 0 is the front legs, joint 1 the rear legs (module 4's).
  auto plant = create_plant(config.robot, profile, 1);
  ASSERT_TRUE(plant.ok()) << plant.error().message;
  ASSERT_EQ(plant->body_count(), 5);
  EXPECT_EQ(plant->body(0).name, "trunk");
  EXPECT_NEAR(plant->body(0).mass, 0.8, 1e-12);
  EXPECT_EQ(plant->joint_count(), 2);
  std::vector<std::string> names;
  for (int i = 0; i < plant->actuator_count(); ++i) {
    names.push_back(plant->actuator(i).name + "@" + std::to_string(plant->actuator(i).command));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"leg1L@0", "leg1R@0", "leg4L@1", "leg4R@1"}));
  // Standing on its feet: the trunk's mid-plane at the shins' length.
  EXPECT_NEAR(plant->com().z, 0.07, 0.02);
}

// Seed 2, 120 s, when this was written: 0.104 m/s net (51% of its reference gait), straightness 0.94. The
// thresholds are about 75% of those, and far above a body that only shuffles (a few cm/s, straightness < 0.5).
TEST(ModularBody, TheQuadrupedLearnsToWalk) {
  const nlohmann::json summary = learn(kQuadruped, 120.0, 2, scratch_dir());
  ASSERT_TRUE(summary.contains("net_speed_mps")) << summary.dump(2);
  const double net = summary["net_speed_mps"].get<double>();
  const double straightness = summary["straightness"].get<double>();
  std::printf("quadruped4 seed 2, 120 s: net %.4f m/s, straightness %.2f, %.0f%% of the reference\n", net,
              straightness, 100.0 * summary.value("fraction_of_reference", 0.0));
  EXPECT_GT(net, 0.075);
  EXPECT_GT(straightness, 0.8);
  EXPECT_TRUE(summary.contains("fraction_of_reference")) << "quadruped4 has a reference entry for its body";
  EXPECT_EQ(summary["modules"].get<int>(), 2);
}

// Every file of two runs, byte for byte; summary.json without what names the file or measures the wall clock.
void expect_same_run(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(a)) {
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), a).string());
  }
  ASSERT_GE(files.size(), 5u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    ASSERT_TRUE(fs::exists(fs::path(b) / f));
    if (f != "summary.json") {
      EXPECT_TRUE(read_file(a + "/" + f) == read_file(b + "/" + f)) << "the files differ";
      continue;
    }
    nlohmann::json sa = nlohmann::json::parse(read_file(a + "/" + f));
    nlohmann::json sb = nlohmann::json::parse(read_file(b + "/" + f));
    for (const char* key : {"config", "command_line", "real_time_factor", "wall_seconds"}) {
      sa.erase(key);
      sb.erase(key);
    }
    EXPECT_EQ(sa.dump(2), sb.dump(2));
  }
}

void expect_rewrite_changes_nothing(const std::string& robot) {
  const LoadedConfig general = shipped(robot);
  const LoadedConfig shorthand = shipped("tests/integration/data/" + robot + "_shorthand.toml");
  ASSERT_TRUE(general.robot.general());
  ASSERT_FALSE(shorthand.robot.general());
  EXPECT_EQ(general.robot.name(), shorthand.robot.name());
  const std::string dirs[2] = {scratch_dir("general"), scratch_dir("shorthand")};
  const LoadedConfig* configs[2] = {&general, &shorthand};
  for (int k = 0; k < 2; ++k) {
    LearnOptions options;
    options.seconds = 20.0;
    options.seed = 3;
    options.out = dirs[k];
    auto summary = run_learn(*configs[k], profile_of(*configs[k]), options);
    ASSERT_TRUE(summary.ok()) << summary.error().message;
  }
  expect_same_run(dirs[0], dirs[1]);
}

TEST(ModularBody, Snake6InTheGeneralFormRunsAsBefore) { expect_rewrite_changes_nothing("snake6"); }

TEST(ModularBody, Multiped6InTheGeneralFormRunsAsBefore) { expect_rewrite_changes_nothing("multiped6"); }

}  // namespace
}  // namespace vertebra::sim::lockstep::test
