#include "sim_host/gait_runner.hpp"

#include <chrono>
#include <cmath>

namespace vertebra::sim {
namespace {

void set_gait_targets(Plant& plant, const Gait& gait, double t) {
  for (int j = 0; j < plant.joint_count(); ++j) {
    const JointAngles target = gait.target(j, t);
    plant.set_targets(j, target.h, target.v);
  }
}

// One control period with the targets updated every physics step; the reward is computed as Plant::advance does.
StepResult continuous_period(Plant& plant, const Gait& gait, double period) {
  StepResult result;
  result.heading = plant.heading();
  const Vec3 start = plant.com();
  const int steps = std::max(1, static_cast<int>(std::lround(period / plant.step_size())));
  for (int k = 0; k < steps; ++k) {
    set_gait_targets(plant, gait, plant.time());
    plant.advance(plant.step_size());
  }
  result.period = steps * plant.step_size();
  result.time = plant.time();
  result.com = plant.com();
  result.reward_mps = dot(result.com - start, result.heading) / result.period;
  return result;
}

}  // namespace

GaitRunResult run_gait(Plant& plant, const Gait& gait, const GaitRunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double period = plant.config().control.period;
  const auto periods = static_cast<long>(std::ceil(options.seconds / period - 1e-9));
  const double start = plant.time();
  GaitRunResult result;
  double measured_distance = 0.0;
  double measured_seconds = 0.0;
  for (long k = 0; k < periods; ++k) {
    StepResult step;
    if (options.continuous) {
      step = continuous_period(plant, gait, period);
    } else {
      set_gait_targets(plant, gait, plant.time());
      step = plant.advance(period);
    }
    if (options.recorder != nullptr) options.recorder->record(step);
    result.distance_m += step.reward_mps * step.period;
    result.seconds += step.period;
    if (step.time - step.period - start >= options.warmup - 1e-9) {
      measured_distance += step.reward_mps * step.period;
      measured_seconds += step.period;
    }
  }
  result.speed_mps = result.seconds > 0.0 ? result.distance_m / result.seconds : 0.0;
  result.measured_speed_mps = measured_seconds > 0.0 ? measured_distance / measured_seconds : 0.0;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace vertebra::sim
