// The run files: log.csv columns and rows, identical logs for identical seeds, summary.json, trajectory.bin.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/gait_runner.hpp"
#include "sim_host/recorder.hpp"
#include "sim_host/trajectory.hpp"
#include "support.hpp"

namespace vertebra::sim {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

// A recorded run of `seconds` of the robot's default gait into `dir`.
void record_run(const RobotConfig& config, std::uint64_t seed, double seconds, const std::string& dir,
                RecorderOptions options = {}) {
  auto plant = Plant::create(config, seed);
  ASSERT_TRUE(plant.ok());
  auto recorder = RunRecorder::open(dir, *plant, options);
  ASSERT_TRUE(recorder.ok()) << recorder.error().message;
  GaitRunOptions run;
  run.seconds = seconds;
  run.recorder = recorder->get();
  run_gait(*plant, Gait::defaults(gait_for(config.kind)), run);
  (*recorder)->summary()["learner"] = "none";
  (*recorder)->summary()["seed"] = seed;  // a caller's key wins
  ASSERT_TRUE((*recorder)->finish().ok());
}

TEST(Recorder, LogHasOneRowPerPeriodAndItsDocumentedColumns) {
  const std::string dir = test::scratch_dir();
  record_run(test::shipped("snake6"), 1, 2.0, dir);
  const auto rows = lines(test::read_file(dir + "/log.csv"));
  ASSERT_EQ(rows.size(), 1u + 20u);
  const auto header = fields(rows[0]);
  ASSERT_EQ(header.size(), 7u + 4u * 5u);
  EXPECT_EQ(rows[0].substr(0, 82), "t,com_x,com_y,com_z,speed_mps,heading_speed_mps,bearing_rad,j1_h,j1_v,j1_h_target,");
  EXPECT_EQ(header.back(), "j5_v_target");
  EXPECT_EQ(fields(rows[1])[0], "0.100000");
  EXPECT_EQ(fields(rows[20])[0], "2.000000");
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(fields(rows[r]).size(), header.size());
}

TEST(Recorder, MultipedLogHasOneJointPerModule) {
  const std::string dir = test::scratch_dir();
  record_run(test::shipped("multiped6"), 1, 1.0, dir);
  const auto header = fields(lines(test::read_file(dir + "/log.csv"))[0]);
  EXPECT_EQ(header.size(), 7u + 4u * 6u);
  EXPECT_EQ(header.back(), "j6_v_target");
}

TEST(Recorder, SameSeedGivesIdenticalLogs) {
  const std::string dir = test::scratch_dir();
  for (const char* robot : {"snake6", "multiped6"}) {
    record_run(test::shipped(robot), 42, 5.0, dir + "/a");
    record_run(test::shipped(robot), 42, 5.0, dir + "/b");
    const std::string a = test::read_file(dir + "/a/log.csv");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a, test::read_file(dir + "/b/log.csv")) << robot;
  }
}

TEST(Recorder, InterleavedPlantsStayDeterministic) {
  // Two plants stepped in turn in one thread give the same logs as each run alone: each world keeps its own
  // solver-ordering generator.
  const std::string dir = test::scratch_dir();
  record_run(test::shipped("snake6"), 5, 3.0, dir + "/alone");
  auto a = Plant::create(test::shipped("snake6"), 5);
  auto b = Plant::create(test::shipped("snake6"), 6);
  ASSERT_TRUE(a.ok() && b.ok());
  auto recorder = RunRecorder::open(dir + "/interleaved", *a);
  ASSERT_TRUE(recorder.ok());
  const Gait gait = Gait::defaults(GaitKind::kSerpenoid);
  for (int k = 0; k < 30; ++k) {
    for (Plant* p : {&*a, &*b}) {
      for (int j = 0; j < p->joint_count(); ++j) {
        const JointAngles t = gait.target(j, p->time());
        p->set_targets(j, t.h, t.v);
      }
    }
    const StepResult step = a->advance();
    b->advance();
    (*recorder)->record(step);
  }
  ASSERT_TRUE((*recorder)->finish().ok());
  EXPECT_EQ(test::read_file(dir + "/alone/log.csv"), test::read_file(dir + "/interleaved/log.csv"));
}

TEST(Recorder, SummaryHasTheRequiredKeysAndCallerKeys) {
  const std::string dir = test::scratch_dir();
  record_run(test::shipped("snake6"), 9, 4.0, dir);
  const auto summary = nlohmann::json::parse(test::read_file(dir + "/summary.json"));
  for (const char* key : {"seconds", "distance_m", "speed_mps", "speed_body_lengths_per_s", "body_length_m", "seed"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_NEAR(summary["seconds"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(summary["body_length_m"].get<double>(), 0.625, 1e-12);
  EXPECT_EQ(summary["seed"].get<int>(), 9);
  EXPECT_EQ(summary["learner"], "none");
  const double speed = summary["speed_mps"].get<double>();
  EXPECT_NEAR(speed, summary["distance_m"].get<double>() / 4.0, 1e-9);
  EXPECT_NEAR(summary["speed_body_lengths_per_s"].get<double>(), speed / 0.625, 1e-9);

  // distance_m is the sum of the logged per-period speeds times the period.
  double distance = 0.0;
  const auto rows = lines(test::read_file(dir + "/log.csv"));
  for (std::size_t r = 1; r < rows.size(); ++r) distance += std::stod(fields(rows[r])[4]) * 0.1;
  EXPECT_NEAR(distance, summary["distance_m"].get<double>(), 1e-4);
}

TEST(Trajectory, ReadsBackEveryFrame) {
  const std::string dir = test::scratch_dir();
  RecorderOptions options;
  options.frame_rate = 30.0;
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  auto recorder = RunRecorder::open(dir, *plant, options);
  ASSERT_TRUE(recorder.ok());
  GaitRunOptions run;
  run.seconds = 3.0;
  run.recorder = recorder->get();
  run_gait(*plant, Gait::defaults(GaitKind::kSerpenoid), run);
  ASSERT_TRUE((*recorder)->finish().ok());

  auto trajectory = read_trajectory(dir + "/trajectory.bin");
  ASSERT_TRUE(trajectory.ok()) << trajectory.error().message;
  EXPECT_DOUBLE_EQ(trajectory->frame_rate, 30.0);
  EXPECT_DOUBLE_EQ(trajectory->step, 0.005);
  ASSERT_EQ(trajectory->bodies.size(), 6u);
  EXPECT_EQ(trajectory->bodies[0].name, "segment1");
  ASSERT_EQ(trajectory->shapes.size(), 6u);
  EXPECT_FLOAT_EQ(trajectory->shapes[0].size[0], 0.10f);
  ASSERT_EQ(trajectory->frames.size(), 91u);  // t = 0 and 30 per second for 3 s
  EXPECT_DOUBLE_EQ(trajectory->frames[0].t, 0.0);
  // Frame k falls on the physics step nearest to k / 30 s.
  for (std::size_t f = 0; f < trajectory->frames.size(); ++f) {
    EXPECT_NEAR(trajectory->frames[f].t, static_cast<double>(f) / 30.0, 0.0025 + 1e-9) << f;
  }
  const Pose last = trajectory->frames.back().poses[3];
  EXPECT_NEAR(last.position.x, plant->body_pose(3).position.x, 1e-5);
  EXPECT_NEAR(last.orientation.w, plant->body_pose(3).orientation.w, 1e-5);
}

TEST(Trajectory, RejectsForeignAndTruncatedFiles) {
  const std::string dir = test::scratch_dir();
  const std::string foreign = test::write_file(dir, "foreign.bin", "definitely not a trajectory");
  auto bad = read_trajectory(foreign);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("bad magic"), std::string::npos);

  record_run(test::shipped("snake6"), 1, 1.0, dir + "/run");
  std::string bytes = test::read_file(dir + "/run/trajectory.bin");
  bytes.resize(bytes.size() - 10);
  const std::string cut = test::write_file(dir, "cut.bin", bytes);
  auto truncated = read_trajectory(cut);
  ASSERT_FALSE(truncated.ok());
  EXPECT_NE(truncated.error().message.find("truncated frame"), std::string::npos);
  EXPECT_FALSE(read_trajectory(dir + "/missing.bin").ok());
}

TEST(Recorder, UnwritableDirectoryIsNamed) {
  const std::string dir = test::scratch_dir();
  const std::string file = test::write_file(dir, "occupied", "a file where the directory should go");
  auto plant = Plant::create(test::shipped("snake6"), 1);
  ASSERT_TRUE(plant.ok());
  auto recorder = RunRecorder::open(file + "/out", *plant);
  ASSERT_FALSE(recorder.ok());
  EXPECT_NE(recorder.error().message.find(file + "/out"), std::string::npos);
}

}  // namespace
}  // namespace vertebra::sim
