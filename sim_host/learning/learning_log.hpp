// The learning run's own outputs, next to the recorder's log.csv / summary.json / trajectory.bin:
//   DIR/learning.csv      one row per control period:
//                         t,speed_mps,reward,common_rules,specific_rules,random_share, then per module i from 1
//                         m<i>_common,m<i>_specific,m<i>_random.
//                         speed_mps is the measured reward, reward what REWARD carried (1e-4 m/s resolution);
//                         common_rules is the mean over modules of each one's common laws (they learn them from
//                         the same pooled window, so the counts agree closely), specific_rules the sum of the
//                         modules' specific laws, random_share the fraction of modules whose output was random.
//   DIR/rules/module_<i>.txt  written by the runner (write_rule_file).
// finish() adds the learning metrics to the summary: final_speed_mps (mean over the last 60 s, or the whole run
// when shorter), final_speed_body_lengths_per_s, time_to_80pct_s (the first time the 10 s running mean reaches
// 80% of the final speed; null when it never does or the final speed is not positive), reference_speed_mps,
// rule counts, and first_common_rule_s / first_specific_rule_s.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/learning/plant_node.hpp"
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
  // Metrics over the rows written so far, into `summary`; closes the file.
  Result<void> finish(nlohmann::json& summary, double period, double body_length,
                      std::optional<double> reference_speed_mps);

 private:
  LearningLog(std::FILE* file, std::string path, int modules);
  std::FILE* file_ = nullptr;
  std::string path_;
  int modules_ = 0;
  bool failed_ = false;
  std::vector<double> speeds_;
  std::vector<double> random_share_;
  std::optional<double> first_common_;
  std::optional<double> first_specific_;
  double common_final_ = 0.0;
  int specific_final_ = 0;
};

// DIR/rules/module_<i>.txt from already formatted rule lines.
Result<void> write_rule_file(const std::string& dir, int module, const std::vector<std::string>& lines);

}  // namespace vertebra::sim::learning
