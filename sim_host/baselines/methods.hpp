// The three methods' control loops, for the runner (runner.cpp): each opens its log in `dir`, runs the budget,
// and returns the log (for the runner to finish) with the method's own summary keys.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/baselines/baseline_log.hpp"
#include "sim_host/baselines/runner.hpp"
#include "sim_host/baselines/settings.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::baselines {

struct MethodRun {
  const LoadedConfig& config;
  const app::RobotProfile& profile;
  const BaselineSettings& settings;
  const BaselineOptions& options;
  std::string dir;  // where the files go (the staging folder)
  long periods = 0; // the budget in control periods
};

struct MethodOutcome {
  BaselineLog log;
  nlohmann::json keys = nlohmann::json::object();
  double body_length = 0.0;
};

// A method's outcome with its files open in `dir` (log.csv for every joint of `plant`, learning.csv with the
// method's `columns`) and the log started at the plant's present state: the first thing every method does.
Result<MethodOutcome> start_outcome(const std::string& dir, const Plant& plant, std::vector<std::string> columns,
                                    double period);

Result<MethodOutcome> run_spsa(const MethodRun& run);
Result<MethodOutcome> run_es(const MethodRun& run);
Result<MethodOutcome> run_q(const MethodRun& run);

// The seed of stream `index` of run seed `seed` (modules, episodes): lockstep::module_seed's splitmix64.
std::uint64_t stream_seed(std::uint64_t seed, int index);

// A "t=... s" line on stderr every 60 simulated seconds, with BaselineOptions::progress.
void report_progress(const MethodRun& run, const BaselineLog& log, double& next);

}  // namespace vertebra::sim::baselines
