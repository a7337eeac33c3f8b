#include "sim_host/baselines/spsa.hpp"

#include <algorithm>
#include <cmath>

namespace vertebra::sim::baselines {

ModuleSpsa::ModuleSpsa(std::vector<double> start, std::vector<bool> circular, SpsaGains gains, std::uint64_t seed)
    : theta_(std::move(start)), delta_(theta_.size(), 1.0), circular_(std::move(circular)), gains_(gains),
      random_(seed) {
  circular_.resize(theta_.size(), false);
  for (std::size_t k = 0; k < theta_.size(); ++k) theta_[k] = bounded(k, theta_[k]);
}

double ModuleSpsa::bounded(std::size_t k, double value) const {
  if (circular_[k]) return value - std::floor(value);
  return std::clamp(value, 0.0, 1.0);
}

void ModuleSpsa::perturb() {
  for (double& d : delta_) d = random_.sign();
}

std::vector<double> ModuleSpsa::trial(bool plus) const {
  std::vector<double> out(theta_.size());
  const double c = plus ? gains_.perturbation : -gains_.perturbation;
  for (std::size_t k = 0; k < theta_.size(); ++k) out[k] = bounded(k, theta_[k] + c * delta_[k]);
  return out;
}

void ModuleSpsa::update(double reward_plus, double reward_minus) {
  const double difference = (reward_plus - reward_minus) / (2.0 * gains_.perturbation);
  // Delta_k is +/-1, so dividing by it is multiplying by it.
  for (std::size_t k = 0; k < theta_.size(); ++k) theta_[k] = bounded(k, theta_[k] + gains_.gain * difference * delta_[k]);
}

}  // namespace vertebra::sim::baselines
