// What `--progress` shows of a learning run (learn in process, sim over SocketCAN): run_progress.hpp's snapshot
// from the simulated time, the centre of mass's track and every module's latest STATUS.
#pragma once

#include <chrono>
#include <vector>

#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/run_progress.hpp"

namespace vertebra::sim::lockstep {

// The rule counts of one period over every module (learning.csv's common_rules and specific_rules).
RuleTotals rule_totals(const std::vector<ModuleView>& views);

// At simulated time `t` of a run of `total_s`, `wall_s` into it. `net`: the net progress over the last 10 s
// (kRunningWindowS) of the centre of mass's track, left out until the track is that long.
ProgressSnapshot learning_progress(double t, double total_s, double wall_s, const NetProgress& net,
                                   const std::vector<ModuleView>& views);

// A learning run's `--progress` on stderr: cycle() after every control period, with a plain line due every 10
// simulated seconds and at the end (run_progress.hpp); the wall time counts from construction.
class LearningProgress {
 public:
  LearningProgress(double total_s, double period);
  // `net`: as for learning_progress(), e.g. RunRecorder::net_progress(kRunningWindowS).
  void cycle(double t, const NetProgress& net, const std::vector<ModuleView>& views);
  void finish() { report_.finish(); }

 private:
  double total_s_;
  double period_;
  double next_line_s_;
  std::chrono::steady_clock::time_point start_;
  ProgressReport report_;
};

}  // namespace vertebra::sim::lockstep
