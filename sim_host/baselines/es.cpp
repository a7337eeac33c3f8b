#include "sim_host/baselines/es.hpp"

#include <algorithm>
#include <cmath>

namespace vertebra::sim::baselines {

PlusEs::PlusEs(std::vector<bool> circular, EsShape shape, std::uint64_t seed)
    : circular_(std::move(circular)), shape_(shape), random_(seed) {
  shape_.mu = std::max(shape_.mu, 1);
  shape_.lambda = std::max(shape_.lambda, 1);
  for (int i = 0; i < shape_.lambda; ++i) {
    Individual x;
    x.genome.resize(circular_.size());
    for (double& g : x.genome) g = random_.uniform();
    x.step = shape_.initial_step;
    offspring_.push_back(std::move(x));
  }
}

double PlusEs::bounded(std::size_t k, double value) const {
  if (circular_[k]) return value - std::floor(value);
  return std::clamp(value, 0.0, 1.0);
}

const Individual& PlusEs::ask() { return offspring_[told_ % offspring_.size()]; }

void PlusEs::tell(double fitness) {
  Individual& x = offspring_[told_ % offspring_.size()];
  x.fitness = fitness;
  ++evaluations_;
  if (!best_ || fitness > best_->fitness) best_ = x;
  if (++told_ >= offspring_.size()) next_generation();
}


void PlusEs::next_generation() {
  std::vector<Individual> pool = std::move(parents_);
  for (Individual& x : offspring_) pool.push_back(std::move(x));
  // Stable, so that among equal fitnesses the older individual (a parent) stays.
  std::stable_sort(pool.begin(), pool.end(), [](const Individual& a, const Individual& b) { return a.fitness > b.fitness; });
  pool.resize(std::min(pool.size(), static_cast<std::size_t>(shape_.mu)));
  parents_ = std::move(pool);
  const double tau = 1.0 / std::sqrt(static_cast<double>(std::max<std::size_t>(1, circular_.size())));
  offspring_.clear();
  for (int i = 0; i < shape_.lambda; ++i) {
    Individual child = parents_[static_cast<std::size_t>(random_.below(static_cast<int>(parents_.size())))];
    // Step sizes stay between a hundredth of a gene's range and half of it.
    child.step = std::clamp(child.step * std::exp(tau * random_.normal()), 0.01, 0.5);
    for (std::size_t k = 0; k < child.genome.size(); ++k) {
      child.genome[k] = bounded(k, child.genome[k] + child.step * random_.normal());
    }
    child.fitness = 0.0;
    offspring_.push_back(std::move(child));
  }
  told_ = 0;
  ++generation_;
}

}  // namespace vertebra::sim::baselines
