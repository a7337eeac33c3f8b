// The files of a baseline run, with the figures of `vertebra learn` so that the same code judges both:
//   DIR/log.csv       the recorder's columns (recorder.hpp): t,com_x,com_y,com_z,speed_mps,heading_speed_mps,
//                     bearing_rad, then j<i>_h,j<i>_v,j<i>_h_target,j<i>_v_target per joint;
//   DIR/learning.csv  t,speed_mps,reward, then the method's own columns (what it ran in that period);
//   DIR/summary.json  the learning run's figures (docs/learning.md, "Output files"): net_speed_mps,
//                     straightness, fraction_of_reference, time_to_half_reference_s, time_to_80pct_reference_s
//                     (progress.hpp, from the centre of mass's track), reward_speed_mps, heading_speed_mps, and
//                     the method, its settings, the resets it made.
// An episodic method resets the robot between evaluations: a new plant, standing at the start pose. Its track is
// stitched: every episode starts where the last one ended (the centre of mass's horizontal offset is carried
// over), and the settling time of a reset is logged as periods in which the robot stands still, so that every
// simulated second the method spends is on the time axis and in the figures. The goal direction is the same in
// every episode's start frame.
#pragma once

#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/plant.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::baselines {

class BaselineLog {
 public:
  // `joints`: the plant's joint_count() (log.csv's rows have each of its joints); `columns`: the method's
  // learning.csv columns after t,speed_mps,reward.
  static Result<BaselineLog> open(const std::string& dir, int joints, std::vector<std::string> columns,
                                  double period);
  BaselineLog(BaselineLog&&) noexcept;
  BaselineLog& operator=(BaselineLog&&) = delete;
  BaselineLog(const BaselineLog&) = delete;
  BaselineLog& operator=(const BaselineLog&) = delete;
  ~BaselineLog();

  // The first plant of the run: the track starts at its centre of mass.
  void start(const Plant& plant);
  // A reset onto `plant`, freshly built: the track goes on from where it was, and `seconds` of settling are
  // logged as periods standing still, with `values` in the method's columns.
  void reset(const Plant& plant, double seconds, std::span<const double> values);
  // One control period of `plant`, just after Plant::advance.
  void record(const Plant& plant, const StepResult& step, std::span<const double> values);

  // Simulated seconds logged so far (every period, resets included).
  double time() const { return static_cast<double>(periods_) * period_; }
  int resets() const { return resets_; }
  const ComTrack& track() const { return track_; }

  // Closes the files and adds the figures to `summary`; an Error names the file that failed.
  Result<void> finish(nlohmann::json& summary, const RobotConfig& robot, double body_length);

 private:
  BaselineLog(std::FILE* log, std::FILE* learning, std::string dir, std::size_t columns, double period);
  void row(const Plant& plant, double speed, double heading_speed, double paid, Vec3 com,
           std::span<const double> values);

  std::FILE* log_ = nullptr;
  std::FILE* learning_ = nullptr;
  std::string dir_;
  std::size_t columns_ = 0;
  double period_ = 0.1;
  long periods_ = 0;
  int resets_ = 0;
  double reset_seconds_ = 0.0;
  Vec3 offset_;  // added to the current plant's centre of mass (horizontal only)
  ComTrack track_;
  std::vector<double> speeds_;          // the reward (progress towards the goal), per period
  std::vector<double> heading_speeds_;  // along the body's heading, per period
  double distance_ = 0.0;
  bool failed_ = false;
};

}  // namespace vertebra::sim::baselines
