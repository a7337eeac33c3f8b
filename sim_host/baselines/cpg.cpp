#include "sim_host/baselines/cpg.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vertebra::sim::baselines {

CoupledOscillators::CoupledOscillators(int modules, double coupling)
    : phases_(static_cast<std::size_t>(std::max(modules, 0)), 0.0),
      rates_(phases_.size(), 0.0),
      coupling_(coupling) {}

void CoupledOscillators::advance(std::span<const OscillatorParams> params, double seconds) {
  constexpr double kMaxStep = 0.01;
  const int steps = std::max(1, static_cast<int>(std::ceil(seconds / kMaxStep - 1e-9)));
  const double dt = seconds / steps;
  const std::size_t n = std::min(phases_.size(), params.size());
  for (int s = 0; s < steps; ++s) {
    for (std::size_t i = 0; i < n; ++i) {
      double rate = 2.0 * std::numbers::pi * params[i].frequency_hz;
      if (i > 0) rate += coupling_ * std::sin(phases_[i - 1] - params[i].phase_lag - phases_[i]);
      if (i + 1 < n) rate += coupling_ * std::sin(phases_[i + 1] + params[i + 1].phase_lag - phases_[i]);
      rates_[i] = rate;
    }
    for (std::size_t i = 0; i < n; ++i) {
      // Kept in [0, 2 pi): the phase only enters through sines, and a bounded value keeps its precision.
      phases_[i] = std::fmod(phases_[i] + rates_[i] * dt, 2.0 * std::numbers::pi);
      if (phases_[i] < 0.0) phases_[i] += 2.0 * std::numbers::pi;
    }
  }
}

JointAngles CoupledOscillators::targets(int module, const OscillatorParams& p, RobotKind kind) const {
  const double phi = phase(module);
  if (kind == RobotKind::kMultiped) return {p.amplitude * std::sin(phi), kLiftAmplitude * std::sin(phi + kLiftPhase)};
  return {p.amplitude * std::sin(phi), 0.0};
}

}  // namespace vertebra::sim::baselines
