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
// - from the per-period speeds (speed_series.hpp): reward_speed_mps (the mean reward over the last 60 s) and
//   heading_speed_mps (the mean speed along the body's heading, the seed's measure, which a circling robot scores
//   on), with heading_time_to_80pct_own_s (the first time its 10 s running mean reaches 80% of the run's own final
//   heading speed);
// - rule counts, first_common_rule_s / first_specific_rule_s, random_share_last_60s.
// Every figure is computed as the rows come, in memory that does not grow with the run, so a run of days costs
// what a run of minutes does; the one exception is named in speed_series.hpp (the record highs of a 10 s mean).
#pragma once

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/lockstep/learning_progress.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/net_speed_watch.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/recent_values.hpp"
#include "sim_host/reference_speeds.hpp"
#include "sim_host/result.hpp"
#include "sim_host/speed_series.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim::lockstep {

// What the metrics need to know before the first row.
struct LearningStart {
  double period = 0.1;                      // the control period, s
  Vec3 com;                                 // the centre of mass at t = 0
  std::optional<ReferenceSpeed> reference;  // the reference gait for this body, if there is one
  std::string no_reference_because;         // if there is none: why (no entry for this size, another body)
};

class LearningLog {
 public:
  static Result<LearningLog> open(const std::string& dir, int modules, const LearningStart& start);

  void row(double t, const CycleResult& cycle, const std::vector<ModuleView>& views);
  // The metrics of the rows written so far into `summary`, `net` being the run's net progress over the last 60 s
  // (the recorder's); closes the file.
  Result<void> finish(nlohmann::json& summary, double body_length, const NetProgress& net);

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  using File = std::unique_ptr<std::FILE, FileCloser>;

  LearningLog(File file, std::string path, const LearningStart& start);
  File file_;
  std::string path_;
  bool failed_ = false;
  std::optional<ReferenceSpeed> reference_;
  std::string no_reference_because_;
  std::optional<double> reference_net_;  // the reference's net speed, when it is positive
  NetSpeedWatch reference_times_;        // when the 10 s net speed reached 50% and 80% of reference_net_
  SpeedSeries reward_;
  SpeedSeries heading_;
  RecentValues<double> random_share_;    // the last 60 s
  std::optional<double> first_common_;
  std::optional<double> first_specific_;
  double common_final_ = 0.0;
  int specific_final_ = 0;
};

// DIR/rules/module_<i>.txt from already formatted rule lines.
Result<void> write_rule_file(const std::string& dir, int module, const std::vector<std::string>& lines);

}  // namespace vertebra::sim::lockstep
