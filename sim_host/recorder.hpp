// RunRecorder: the files every run leaves in its output directory.
//   DIR/log.csv         one row per control period (record() after each Plant::advance):
//                       t,com_x,com_y,com_z,speed_mps,heading_speed_mps,bearing_rad, then for each joint i from 1:
//                       j<i>_h,j<i>_v,j<i>_h_target,j<i>_v_target. t is the end of the period (s); com in m;
//                       speed_mps the period's reward, heading_speed_mps the speed along the body's heading,
//                       bearing_rad the goal's direction from the heading at t; angles measured at t, targets
//                       those held during the period (rad).
//   DIR/summary.json    written by finish(): seconds, distance_m, speed_mps, the net progress over the last
//                       minute (net_speed_mps, straightness, path_speed_mps; progress.hpp), the goal, seed and
//                       more (docs/simulator.md); callers add keys with summary().
//   DIR/trajectory.bin  every body's pose at `frame_rate` frames per simulated second (trajectory.hpp).
// Other writers (the learning runner's learning.csv) put their files in directory() themselves.
#pragma once

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim_host/plant.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/recent_track.hpp"
#include "sim_host/result.hpp"
#include "sim_host/trajectory.hpp"

namespace vertebra::sim {

struct RecorderOptions {
  double frame_rate = 30.0;  // trajectory frames per simulated second
  bool trajectory = true;    // write trajectory.bin
};

class RunRecorder {
 public:
  // Creates DIR (and its parents) and the files, and attaches to the plant's step hook for the trajectory. The
  // plant must outlive the recorder and stay where it is.
  static Result<std::unique_ptr<RunRecorder>> open(const std::string& out_dir, Plant& plant,
                                                   RecorderOptions options = {});
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // One log.csv row for the period that `period` describes; call right after Plant::advance.
  void record(const StepResult& period);

  // Keys the caller adds to summary.json (they override the recorder's own on a clash).
  nlohmann::json& summary() { return extra_; }
  // The summary as it would be written now.
  nlohmann::json summary_now() const;

  // Writes summary.json, closes every file, detaches from the plant. An Error names the file that failed.
  Result<void> finish();

  const std::string& directory() const { return dir_; }
  double distance_m() const { return distance_; }
  // The net progress over the last `window` seconds (at most a minute) of the recorded periods (progress.hpp).
  NetProgress net_progress(double window = kNetWindowS) const { return track_.net_progress(window); }
  double seconds() const { return seconds_; }

 private:
  RunRecorder(std::string dir, Plant& plant);

  std::string dir_;
  Plant& plant_;
  std::FILE* log_ = nullptr;
  std::optional<TrajectoryWriter> trajectory_;
  nlohmann::json extra_ = nlohmann::json::object();
  double start_time_ = 0.0;
  Vec3 start_com_;
  RecentTrack track_;                     // the centre of mass over the last minute
  double closest_goal_m_ = -1.0;          // a goal point's closest approach so far (< 0: none yet)
  double closest_goal_time_s_ = 0.0;
  std::optional<double> goal_reached_s_;  // first time within kGoalReachedRadiusM
  double distance_ = 0.0;
  double seconds_ = 0.0;
  bool log_failed_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point wall_start_;
};

// Appends "%.6f" formatted values; shared by the CSV writers so every file uses one number format.
void append_csv_number(std::string& line, double value);

// log.csv's header for a body of `joints` joints, and one row of it: the time, the centre of mass, the speed
// (what the run was paid, without any shaping), the heading speed, the goal bearing, then each joint's angles
// and targets as `plant` has them now. Every runner that writes log.csv (the recorder, the baselines) uses these.
std::string log_csv_header(int joints);
std::string log_csv_row(double t, Vec3 com, double speed, double heading_speed, double bearing, const Plant& plant);

}  // namespace vertebra::sim
