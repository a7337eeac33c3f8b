// The learning metrics on synthetic speed series (speed_series.hpp), against values worked out by hand: final
// speed = mean over the last 60 s (the whole run when shorter); time_to_80pct = the end of the first 10 s window
// whose mean speed reaches 80% of the final speed; null when the final speed is not positive or no 10 s window
// exists. And the learning.csv / summary keys LearningLog writes. tests/sim/streaming_progress_test.cpp checks
// the streaming figures against the loops over a stored series, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim_host/lockstep/learning_log.hpp"
#include "support.hpp"

namespace vertebra::sim::lockstep::test {
namespace {

// Periods of 0.125 s (exact in binary): 80 samples per 10 s, 480 per 60 s.
constexpr double kPeriod = 0.125;

std::vector<double> series(std::initializer_list<std::pair<double, double>> pieces) {
  // (seconds, speed) pieces, one after the other.
  std::vector<double> s;
  for (const auto& [seconds, speed] : pieces) {
    const auto n = static_cast<std::size_t>(std::llround(seconds / kPeriod));
    s.insert(s.end(), n, speed);
  }
  return s;
}

TEST(LearningMetrics, StepUpAfterAMinute) {
  // 0 for 60 s, then 0.25 m/s for 60 s: final 0.25; the 10 s mean reaches 0.2 when 64 of its 80 samples are
  // 0.25, i.e. at sample 480 + 64 = 544, t = 544 x 0.125 = 68 s.
  const SpeedFigures m = speed_figures(series({{60, 0.0}, {60, 0.25}}), kPeriod);
  EXPECT_DOUBLE_EQ(m.final_speed_mps, 0.25);
  EXPECT_DOUBLE_EQ(m.final_window_s, 60.0);
  ASSERT_TRUE(m.time_to_80pct_s.has_value());
  EXPECT_NEAR(*m.time_to_80pct_s, 68.0, 1e-9);
}

TEST(LearningMetrics, FinalSpeedIsTheLastMinuteOnly) {
  // 1.0 for 30 s, 0.5 for 30 s, then 0.125 for 30 s and 0.375 for 30 s: the last 60 s average 0.25.
  const SpeedFigures m = speed_figures(series({{30, 1.0}, {30, 0.5}, {30, 0.125}, {30, 0.375}}), kPeriod);
  EXPECT_DOUBLE_EQ(m.final_speed_mps, 0.25);
  // The very first 10 s window (mean 1.0) already beats 0.2.
  ASSERT_TRUE(m.time_to_80pct_s.has_value());
  EXPECT_NEAR(*m.time_to_80pct_s, 10.0, 1e-9);
}

TEST(LearningMetrics, LinearRamp) {
  // Speed i x 0.001 m/s at sample i for 800 samples (100 s): the last 480 samples (320..799) average
  // 0.001 x 559.5 = 0.5595; 80% is 0.4476. The 10 s mean ending at sample i is 0.001 x (i - 39.5), first
  // >= 0.4476 at i = 487.1 -> i = 488, t = 489 x 0.125 = 61.125 s.
  std::vector<double> s;
  for (int i = 0; i < 800; ++i) s.push_back(0.001 * i);
  const SpeedFigures m = speed_figures(s, kPeriod);
  EXPECT_NEAR(m.final_speed_mps, 0.5595, 1e-12);
  ASSERT_TRUE(m.time_to_80pct_s.has_value());
  EXPECT_NEAR(*m.time_to_80pct_s, 61.125, 1e-9);
}

TEST(LearningMetrics, ShortRunsUseTheWholeRun) {
  // 40 s: 0.1 for 20 s, 0.3 for 20 s -> final 0.2 over 40 s; 80% = 0.16, reached when 24 of the last 80 samples
  // are 0.3 (0.1 x 56 + 0.3 x 24 = 12.8 = 0.16 x 80): sample 160 + 24 = 184, t = 23 s.
  const SpeedFigures m = speed_figures(series({{20, 0.1}, {20, 0.3}}), kPeriod);
  EXPECT_NEAR(m.final_speed_mps, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(m.final_window_s, 40.0);
  ASSERT_TRUE(m.time_to_80pct_s.has_value());
  EXPECT_NEAR(*m.time_to_80pct_s, 23.0, 0.13);  // one period of slack: 0.16 is not exact in binary
}

TEST(LearningMetrics, NullCases) {
  // Never moved, moved backwards, no data, no 10 s window yet, a bad period.
  for (const auto& s : {series({{120, 0.0}}), series({{120, -0.05}}), std::vector<double>{}}) {
    const SpeedFigures m = speed_figures(s, kPeriod);
    EXPECT_LE(m.final_speed_mps, 0.0);
    EXPECT_FALSE(m.time_to_80pct_s.has_value());
  }
  const SpeedFigures brief = speed_figures(series({{5, 0.3}}), kPeriod);
  EXPECT_DOUBLE_EQ(brief.final_speed_mps, 0.3);
  EXPECT_DOUBLE_EQ(brief.final_window_s, 5.0);
  EXPECT_FALSE(brief.time_to_80pct_s.has_value());
  const SpeedFigures no_period = speed_figures(series({{60, 0.3}}), 0.0);
  EXPECT_DOUBLE_EQ(no_period.final_speed_mps, 0.0);
  EXPECT_FALSE(no_period.time_to_80pct_s.has_value());
}

ModuleView view(std::uint16_t common, std::uint16_t specific, bool random, std::uint8_t output = 0) {
  ModuleView v;
  v.common_rules = common;
  v.specific_rules = specific;
  v.random_output = random;
  v.output = output;
  return v;
}

// A straight track along x at `speed` m/s for `seconds`, sampled every 0.1 s.
ComTrack straight_track(double speed, double seconds) {
  ComTrack t;
  t.period = 0.1;
  const auto n = static_cast<int>(std::lround(seconds / t.period));
  for (int i = 0; i <= n; ++i) t.points.push_back({speed * t.period * i, 0.0, 0.02});
  return t;
}

CycleResult cycle(double speed, Vec3 com = {}) {
  CycleResult c;
  c.step.period = 0.1;
  c.step.com = com;
  c.step.reward_mps = speed;
  c.step.heading_speed_mps = 2.0 * speed;
  c.reward_raw = static_cast<std::int16_t>(std::lround(speed * 10000.0));
  return c;
}

// A run of 0.1 s periods starting where straight_track() starts.
LearningStart start_with(const std::optional<ReferenceSpeed>& reference) {
  LearningStart start;
  start.period = 0.1;
  start.com = {0.0, 0.0, 0.02};
  start.reference = reference;
  return start;
}

TEST(LearningLog, WritesTheDocumentedColumnsAndSummaryKeys) {
  const std::string dir = scratch_dir();
  ReferenceSpeed reference;
  reference.gait = "serpenoid";
  reference.speed_mps = 0.3;
  reference.net_speed_mps = 0.4;
  auto log = LearningLog::open(dir, 2, start_with(reference));
  ASSERT_TRUE(log.ok()) << log.error().message;
  log->row(0.1, cycle(0.01), {view(0, 0, true), view(0, 0, true)});
  log->row(0.2, cycle(0.02), {view(2, 0, false), view(1, 0, true)});
  log->row(0.3, cycle(0.03), {view(3, 1, false, 4), view(3, 2, false, 2)});
  nlohmann::json summary;
  // The run's net progress: 0.1 m/s along x for 30 s, so 25% of the reference's net speed.
  ASSERT_TRUE(log->finish(summary, 0.5, net_progress(straight_track(0.1, 30.0))).ok());

  const auto rows = read_csv(dir + "/learning.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t", "speed_mps", "reward", "common_rules", "specific_rules",
                                               "random_share", "m1_common", "m1_specific", "m1_random", "m1_output",
                                               "m2_common", "m2_specific", "m2_random", "m2_output"}));
  ASSERT_EQ(rows[2].size(), 14u);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][0]), 0.2);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][1]), 0.02);
  EXPECT_DOUBLE_EQ(std::stod(rows[2][3]), 1.5);  // mean of the modules' common laws
  EXPECT_EQ(rows[2][4], "0");
  EXPECT_DOUBLE_EQ(std::stod(rows[2][5]), 0.5);
  EXPECT_EQ(rows[3][4], "3");  // specific laws summed
  EXPECT_EQ((std::vector<std::string>(rows[3].begin() + 6, rows[3].end())),
            (std::vector<std::string>{"3", "1", "0", "4", "3", "2", "0", "2"}));

  // Net speed 0.1 of the reference's 0.4; half of it never reached (0.3 s of rows: no 10 s window).
  EXPECT_NEAR(summary["fraction_of_reference"].get<double>(), 0.25, 1e-9);
  EXPECT_DOUBLE_EQ(summary["reference_net_speed_mps"].get<double>(), 0.4);
  EXPECT_EQ(summary["reference"]["gait"], "serpenoid");
  EXPECT_TRUE(summary["time_to_half_reference_s"].is_null());
  EXPECT_TRUE(summary["time_to_80pct_reference_s"].is_null());
  // From the per-period speeds: the reward and, under its own name, the speed along the heading.
  EXPECT_NEAR(summary["reward_speed_mps"].get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(summary["heading_speed_mps"].get<double>(), 0.04, 1e-12);
  EXPECT_TRUE(summary["heading_time_to_80pct_own_s"].is_null());  // 0.3 s of data: no 10 s window
  EXPECT_NEAR(summary["first_common_rule_s"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(summary["first_specific_rule_s"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(summary["random_share_last_60s"].get<double>(), (1.0 + 0.5 + 0.0) / 3.0, 1e-12);
  EXPECT_TRUE(summary.contains("common_rules"));
  EXPECT_TRUE(summary.contains("specific_rules"));
}

TEST(LearningLog, TimesToTheReferenceComeFromTheTenSecondNetSpeed) {
  const std::string dir = scratch_dir();
  ReferenceSpeed reference;
  reference.net_speed_mps = 0.5;
  auto log = LearningLog::open(dir, 1, start_with(reference));
  ASSERT_TRUE(log.ok()) << log.error().message;
  // Standing still for 20 s, then 0.45 m/s straight for 40 s: the rows carry the centre of mass.
  ComTrack track = straight_track(0.0, 20.0);
  for (int i = 1; i <= 400; ++i) track.points.push_back({0.045 * i, 0.0, 0.02});
  for (std::size_t i = 1; i < track.points.size(); ++i) {
    log->row(0.1 * static_cast<double>(i), cycle(0.0, track.points[i]), {view(0, 0, true)});
  }
  nlohmann::json summary;
  ASSERT_TRUE(log->finish(summary, 0.5, net_progress(track)).ok());
  // 50% of 0.5 m/s over the preceding 10 s needs 2.5 m: 5.6 s of motion, t = 25.6; 80% needs 4 m: t = 28.9.
  EXPECT_NEAR(summary["time_to_half_reference_s"].get<double>(), 25.6, 1e-9);
  EXPECT_NEAR(summary["time_to_80pct_reference_s"].get<double>(), 28.9, 1e-9);
  // Over the last 60 s: 18 m, 0.3 m/s, 60% of the reference.
  EXPECT_NEAR(summary["fraction_of_reference"].get<double>(), 0.6, 1e-9);
}

TEST(LearningLog, NoReferenceMeansNoFractionAndSaysWhy) {
  const std::string dir = scratch_dir();
  auto log = LearningLog::open(dir, 1, start_with(std::nullopt));
  ASSERT_TRUE(log.ok()) << log.error().message;
  nlohmann::json summary;
  ASSERT_TRUE(log->finish(summary, 0.5, net_progress(straight_track(0.2, 20.0))).ok());
  EXPECT_TRUE(summary["fraction_of_reference"].is_null());
  EXPECT_TRUE(summary["time_to_half_reference_s"].is_null());
  EXPECT_NE(summary["no_fraction_because"].get<std::string>().find("no reference gait"), std::string::npos);
}

TEST(LearningLog, AnUnwritableDirectoryIsAnError) {
  const std::string dir = scratch_dir();
  const std::string blocker = write_file(dir, "file", "not a directory");
  auto log = LearningLog::open(blocker + "/sub", 2, start_with(std::nullopt));
  ASSERT_FALSE(log.ok());
  EXPECT_NE(log.error().message.find("learning.csv"), std::string::npos) << log.error().message;
}

}  // namespace
}  // namespace vertebra::sim::lockstep::test
