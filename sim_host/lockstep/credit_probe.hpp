// The credit probe: how much one module's decision moves the reward it is credited with, under a scripted
// policy. It answers the question the learner's law test faces: is the effect of "do the right thing" large
// enough, next to the spread of the reward, to be significant in the samples a window holds?
//
// The scripted policy is the travelling wave a cycle alphabet (app::snake_cycle_profile,
// app::multiped_cycle_profile) is built for: the head advances one phase per control period, every follower
// repeats its feeder's phase of the period before. Each period each module takes the wave's output with
// probability `head` (the head) or `follow` (the followers), and a uniformly random output otherwise (which may
// happen to be the wave's). A decision is credited as the module node credits it: the mean reward over the
// `horizon` periods from its own on. The probe splits every module's decisions into "wave" (it output what the
// wave asked for) and "other" and reports both means, the standardised difference d (difference over the
// group's standard deviation) and the samples per side a one-sided Welch test at `alpha` needs to find the
// difference half of the time, 2 (z_alpha / d)^2.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/goal.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::lockstep {

struct CreditOptions {
  double head = 1.0;          // probability the head follows the wave
  double follow = 1.0;        // probability a follower does
  int horizon = 0;            // periods a decision is credited with; 0 = the profile's reward_horizon
  double seconds = 300.0;     // simulated, after the warm-up
  double warmup = 10.0;       // simulated seconds left out of every figure
  std::uint64_t seed = 1;     // the plant's and the policy's
  Mission mission;            // what the reward pays for (goal.hpp)
};

struct CreditGroup {
  std::uint64_t wave_n = 0;
  double wave_mean = 0.0;     // m/s, mean credited reward of the decisions that followed the wave
  std::uint64_t other_n = 0;
  double other_mean = 0.0;
  double sd = 0.0;            // m/s, standard deviation of the credited reward over all the group's decisions
  double d = 0.0;             // (wave_mean - other_mean) / sd; 0 when a side is empty or sd is 0
  double samples_needed = 0;  // per side, 2 (z_alpha / d)^2; infinity when d <= 0, NaN when a side is empty
};

struct CreditResult {
  double speed_mps = 0.0;     // mean reward over the measured periods
  int periods = 0;            // measured periods
  int horizon = 0;
  double alpha = 0.0;
  CreditGroup head;
  CreditGroup followers;
};

// Runs the probe. The profile must have a cycle alphabet (its wave is defined by output index + 1); the error
// says so otherwise.
Result<CreditResult> run_credit_probe(const LoadedConfig& config, const app::RobotProfile& profile,
                                      const CreditOptions& options);

nlohmann::json to_json(const CreditResult& result);

}  // namespace vertebra::sim::lockstep
