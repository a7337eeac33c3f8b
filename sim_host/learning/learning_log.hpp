// The learning run's own outputs, next to the recorder's log.csv / summary.json / trajectory.bin:
//   DIR/learning.csv      one row per control period:
//                         t,speed_mps,reward,common_rules,specific_rules,random_share, then per module i from 1
//                         m<i>_common,m<i>_specific,m<i>_random,m<i>_output (the output index its SAMPLE carried).
//                         speed_mps is the measured reward, reward what REWARD carried (1e-4 m/s resolution);
//                         common_rules is the mean over modules of each one's common laws (they learn them from
//                         the same pooled window, so the counts agree closely), specific_rules the sum of the
//                         modules' specific laws, random_share the fraction of modules whose output was random.
//   DIR/rules/module_<i>.txt  written by the runner (write_rule_file).
// finish() adds the learning metrics to the summary (docs/learning.md, "Output files"):
// - from the centre of mass's track (progress.hpp): fraction_of_reference (the run's net speed over the last
//   60 s, which the recorder reports as net_speed_mps, over the reference gait's net speed),
//   time_to_half_reference_s and time_to_80pct_reference_s (the first time the net speed over the preceding 10 s
//   reaches 50% / 80% of the reference's net speed; null when never);
// - from the per-period speeds: reward_speed_mps (the mean reward over the last 60 s) and heading_speed_mps (the
//   mean speed along the body's heading, the seed's measure, which a circling robot scores on), with
//   heading_time_to_80pct_own_s (the first time its 10 s running mean reaches 80% of the run's own final
//   heading speed);
// - rule counts, first_common_rule_s / first_specific_rule_s, random_share_last_60s.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/learning/learning_progress.hpp"
#include "sim_host/learning/plant_node.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/reference_speeds.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::learning {

struct LearningMetrics {
  double final_speed_mps = 0.0;
  double final_window_s = 0.0;
  std::optional<double> time_to_80pct_s;
  std::optional<double> first_common_rule_s;
  std::optional<double> first_specific_rule_s;
  double random_share_last_60s = 0.0;
};

// The metrics of a speed series sampled every `period` seconds (speeds[i] covers [i*period, (i+1)*period]).
LearningMetrics compute_metrics(const std::vector<double>& speeds, double period);

class LearningLog {
 public:
  static Result<LearningLog> open(const std::string& dir, int modules);
  LearningLog(LearningLog&&) noexcept;
  LearningLog& operator=(LearningLog&&) noexcept;
  ~LearningLog();

  void row(double t, const CycleResult& cycle, const std::vector<ModuleView>& views);
  // Metrics over the rows written so far and the run's track, into `summary`; closes the file. `reference` is
  // the reference gait for this body, if there is one.
  Result<void> finish(nlohmann::json& summary, double period, double body_length, const ComTrack& track,
                      const std::optional<ReferenceSpeed>& reference);

 private:
  LearningLog(std::FILE* file, std::string path, int modules);
  std::FILE* file_ = nullptr;
  std::string path_;
  int modules_ = 0;
  bool failed_ = false;
  std::vector<double> speeds_;          // the reward
  std::vector<double> heading_speeds_;  // along the body's heading
  std::vector<double> random_share_;
  std::optional<double> first_common_;
  std::optional<double> first_specific_;
  double common_final_ = 0.0;
  int specific_final_ = 0;
};

// DIR/rules/module_<i>.txt from already formatted rule lines.
Result<void> write_rule_file(const std::string& dir, int module, const std::vector<std::string>& lines);

}  // namespace vertebra::sim::learning
