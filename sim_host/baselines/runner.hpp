// `vertebra baseline`: a baseline controller in the same plant as the learner (`vertebra learn`), with the same
// 0.1 s control period, mission (the goal reward, and the multiped's turn credit), seed and budget of simulated
// seconds, writing log.csv, learning.csv and summary.json with the same figures (baseline_log.hpp), so that
// tools/bench-compare judges every method by the same code (docs/comparison.md).
//   spsa  SPSA over a chain of coupled oscillators (cpg.hpp, spsa.hpp): online, one shared reward, no resets;
//         each module perturbs and updates its own amplitude, frequency and phase lag.
//   es    a (mu + lambda) evolution strategy (es.hpp) over the scripted gait's five parameters (serpenoid or
//         metachronal, gaits.hpp): episodic, each evaluation on a reset robot; every simulated second counts,
//         the resets' settling included; the end of the budget walks the best gait found.
//   q     tabular Q-learning per module (qlearning.hpp) over the neuron's own inputs and outputs: the robot
//         profile's step alphabet, read through the profile (robot_profile.hpp) as the module node reads it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/baselines/settings.hpp"
#include "sim_host/goal.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::baselines {

struct BaselineOptions {
  double seconds = 600.0;
  std::uint64_t seed = 1;
  std::string out;           // output directory
  Mission mission;           // the goal and the reward (goal.hpp); a goal point is refused by es (its resets)
  std::string command_line;  // recorded in summary.json
  bool progress = false;     // a line on stderr every 60 simulated seconds
  // Called once the settings are checked and before anything is written (the CLI prepares --out there).
  std::function<Result<void>()> before_writing;
};

// Runs the method and writes DIR/{log.csv,learning.csv,summary.json} (staged: run_dir.hpp's StagedRun).
// Returns the summary.
Result<nlohmann::json> run_baseline(const LoadedConfig& config, const app::RobotProfile& profile,
                                    const BaselineSettings& settings, const BaselineOptions& options);

}  // namespace vertebra::sim::baselines
