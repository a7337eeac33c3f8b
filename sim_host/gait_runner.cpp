#include "sim_host/gait_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim_host/progress.hpp"

namespace vertebra::sim {
namespace {

// The amplitudes of the horizontal and vertical components, for quantization.
JointAngles amplitudes(const Gait& gait) {
  if (gait.kind == GaitKind::kSerpenoid) return {gait.values[0], gait.values[3]};
  return {gait.values[0], gait.values[1]};
}

void set_gait_targets(Plant& plant, const Gait& gait, double t, int levels) {
  const JointAngles amplitude = amplitudes(gait);
  for (int j = 0; j < plant.joint_count(); ++j) {
    const JointAngles target = gait.target(j, t);
    plant.set_targets(j, quantize(target.h, amplitude.h, levels), quantize(target.v, amplitude.v, levels));
  }
}

// One control period with the targets updated every physics step; the reward is computed as Plant::advance does.
StepResult continuous_period(Plant& plant, const Gait& gait, double period, int levels) {
  const Vec3 start_heading = plant.heading();
  const Vec3 start = plant.com();
  const int steps = std::max(1, static_cast<int>(std::lround(period / plant.step_size())));
  for (int k = 0; k < steps; ++k) {
    set_gait_targets(plant, gait, plant.time(), levels);
    plant.advance(plant.step_size());
  }
  return plant.period_result(start, start_heading, steps * plant.step_size());
}

}  // namespace

double quantize(double value, double amplitude, int levels) {
  if (levels < 2 || !(amplitude > 0.0)) return value;
  const double spacing = 2.0 * amplitude / (levels - 1);
  const double index = std::clamp(std::round((value + amplitude) / spacing), 0.0, static_cast<double>(levels - 1));
  return index * spacing - amplitude;
}

GaitRunResult run_gait(Plant& plant, const Gait& gait, const GaitRunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double period = plant.config().control.period;
  const auto periods = static_cast<long>(std::ceil(options.seconds / period - 1e-9));
  const double start = plant.time();
  for (int joint : options.limp) plant.set_limp(joint, true);
  GaitRunResult result;
  double measured_distance = 0.0;
  double measured_seconds = 0.0;
  ComTrack track{period, {plant.com()}};
  for (long k = 0; k < periods; ++k) {
    StepResult step;
    if (options.continuous) {
      step = continuous_period(plant, gait, period, options.levels);
    } else {
      set_gait_targets(plant, gait, plant.time(), options.levels);
      step = plant.advance(period);
    }
    if (options.recorder != nullptr) options.recorder->record(step);
    track.points.push_back(step.com);
    result.distance_m += step.reward_mps * step.period;
    result.seconds += step.period;
    if (step.time - step.period - start >= options.warmup - 1e-9) {
      measured_distance += step.reward_mps * step.period;
      measured_seconds += step.period;
    }
  }
  result.speed_mps = result.seconds > 0.0 ? result.distance_m / result.seconds : 0.0;
  result.measured_speed_mps = measured_seconds > 0.0 ? measured_distance / measured_seconds : 0.0;
  const NetProgress net = net_progress(track, kRunningWindowS);
  if (net.window_s >= kRunningWindowS - 1e-9) result.running_net_mps = net.net_speed_mps;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace vertebra::sim
