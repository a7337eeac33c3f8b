// snake6 learns to move: a short, fixed-seed learning run on anisotropic friction must end with a forward speed
// above a stated threshold. The run is deterministic (same seed, same bytes), so the test is not flaky; the
// threshold is set from the learner's measured behaviour and is raised as the learner improves (docs report the
// figures of the full 600 s benchmark).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "support.hpp"

namespace vertebra::sim::learning::test {
namespace {

constexpr std::uint64_t kSeed = 8;
constexpr double kSeconds = 180.0;
// When this threshold was set (optimistic decisions, commit 48e9632) this run ended at 0.3506 m/s, 61% of the
// best scripted serpenoid (0.57 m/s): seed 8 finds the travelling wave within its first 100 s. The threshold is
// about half of that, well above the 0.06 m/s of a run that settles on a convention instead (seed 1), and is
// raised as the learner improves. The median over seeds is the benchmark's (docs/learning.md).
constexpr double kMinFinalSpeedMps = 0.175;

TEST(LearnsToMove, Snake6EndsFasterThanTheThreshold) {
  const std::string dir = scratch_dir();
  const nlohmann::json summary = learn("snake6", kSeconds, kSeed, dir);
  ASSERT_TRUE(summary.contains("final_speed_mps")) << summary.dump(2);
  const double speed = summary["final_speed_mps"].get<double>();
  RecordProperty("final_speed_mps", std::to_string(speed));
  std::printf("snake6 seed %llu, %.0f s: final speed %.4f m/s (threshold %.4f), %s common laws per module, %s "
              "specific in all\n",
              static_cast<unsigned long long>(kSeed), kSeconds, speed, kMinFinalSpeedMps,
              summary["common_rules"].dump().c_str(), summary["specific_rules"].dump().c_str());
  EXPECT_GT(speed, kMinFinalSpeedMps);
  EXPECT_TRUE(summary["module_failures"].empty());
}

}  // namespace
}  // namespace vertebra::sim::learning::test
