// Simultaneous perturbation stochastic approximation (SPSA), one instance per module: the module perturbs its own
// parameters by +/- c in every coordinate at once (its own random signs), the robot runs the plus trial and then
// the minus trial, and every module updates from the same two measurements of the one global reward:
//   theta_i <- theta_i + a (J+ - J-) / (2 c Delta_i).
// Because each module's signs are independent of the others', this is SPSA over the whole robot's parameter
// vector, computed with nothing but the shared reward (the distributed form of "Distributed online learning of
// central pattern generators in modular robots"). Gains are constant: learning is online and never ends.
//
// Parameters are normalised to [0, 1]; a circular one (a phase) wraps around, the others are clipped.
#pragma once

#include <cstdint>
#include <vector>

#include "sim_host/baselines/random.hpp"

namespace vertebra::sim::baselines {

// Defaults tuned on seeds 1001-1005 (docs/comparison.md, "Hyper-parameters").
struct SpsaGains {
  double gain = 0.5;           // a, in normalised units per (m/s) of reward difference over 2c
  double perturbation = 0.1;   // c, normalised units
};

class ModuleSpsa {
 public:
  // `start` in [0, 1]; `circular[k]` marks a parameter that wraps.
  ModuleSpsa(std::vector<double> start, std::vector<bool> circular, SpsaGains gains, std::uint64_t seed);

  // Draws the signs of the next iteration.
  void perturb();
  // The parameters of the plus (or minus) trial of the current iteration: theta +/- c Delta, in [0, 1].
  std::vector<double> trial(bool plus) const;
  // The gradient step from the two trials' rewards (m/s).
  void update(double reward_plus, double reward_minus);

  const std::vector<double>& theta() const { return theta_; }

 private:
  double bounded(std::size_t k, double value) const;
  std::vector<double> theta_;
  std::vector<double> delta_;
  std::vector<bool> circular_;
  SpsaGains gains_;
  Random random_;
};

}  // namespace vertebra::sim::baselines
