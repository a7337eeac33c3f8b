// Runs a scripted gait on a plant. By default the targets are sampled once per control period and held, as a
// controller that decides every period (the learner) would do; `continuous` updates them every physics step.
// `levels` >= 2 also rounds every target to that many evenly spaced levels in [-amplitude, +amplitude], as a
// controller with a quantized output alphabet would emit (with phase_lag = 2 pi f x period each joint then
// repeats its head-side neighbour one period late: the learner's wiring).
#pragma once

#include <optional>
#include <vector>

#include "sim_host/gaits.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/recorder.hpp"

namespace vertebra::sim {

struct GaitRunOptions {
  double seconds = 20.0;       // simulated time of the run (whole control periods, rounded up)
  double warmup = 0.0;         // s at the start left out of measured_speed_mps (the gait's start transient)
  bool continuous = false;     // update targets every physics step instead of every control period
  int levels = 0;              // quantize targets to this many levels (0: no quantization)
  RunRecorder* recorder = nullptr;  // when set, gets every period
  // Joints (0-based) held limp for the whole run, as a dead module's: what a gait can still do around them.
  std::vector<int> limp;
};

struct GaitRunResult {
  double seconds = 0.0;             // simulated
  double distance_m = 0.0;          // sum of reward x period (progress along the moving heading)
  double speed_mps = 0.0;           // distance_m / seconds
  double measured_speed_mps = 0.0;  // the same over the periods after `warmup`
  // Net progress over the last 10 s (progress.hpp, kRunningWindowS); none for a run shorter than that.
  std::optional<double> running_net_mps;
  double wall_seconds = 0.0;
};

GaitRunResult run_gait(Plant& plant, const Gait& gait, const GaitRunOptions& options);

// `value` rounded to the nearest of `levels` evenly spaced levels in [-amplitude, amplitude].
double quantize(double value, double amplitude, int levels);

}  // namespace vertebra::sim
