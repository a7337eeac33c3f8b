// A (mu + lambda) evolution strategy with self-adaptive step sizes over genomes normalised to [0, 1]. Each
// offspring copies a parent chosen at random, multiplies its step size by exp(tau N(0, 1)) (tau = 1/sqrt(n)) and
// adds that step size times N(0, 1) to every gene; circular genes (phases) wrap, the others are clipped. The mu
// best of parents and offspring are the next parents: a parent keeps the fitness it was measured with (no
// re-evaluation), as a plus strategy does.
//
// Use: ask() for a genome to evaluate, tell() its fitness, in any order of generations; the first generation is
// lambda genomes drawn uniformly from [0, 1]^n.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sim_host/baselines/random.hpp"

namespace vertebra::sim::baselines {

struct EsShape {
  int mu = 3;
  int lambda = 6;
  double initial_step = 0.2;  // normalised units
};

struct Individual {
  std::vector<double> genome;
  double step = 0.2;
  double fitness = 0.0;
};

class PlusEs {
 public:
  PlusEs(std::vector<bool> circular, EsShape shape, std::uint64_t seed);

  // The next genome to evaluate (a member of the current generation).
  const Individual& ask();
  // The fitness of the genome ask() returned last. Once the whole generation is told, selection makes the
  // next one.
  void tell(double fitness);

  // The best individual measured so far (none before the first tell()).
  const std::optional<Individual>& best() const { return best_; }
  int generation() const { return generation_; }
  int evaluations() const { return evaluations_; }

 private:
  void next_generation();
  double bounded(std::size_t k, double value) const;
  std::vector<bool> circular_;
  EsShape shape_;
  Random random_;
  std::vector<Individual> parents_;
  std::vector<Individual> offspring_;  // the generation being evaluated
  std::size_t told_ = 0;
  int generation_ = 0;
  int evaluations_ = 0;
  std::optional<Individual> best_;
};

}  // namespace vertebra::sim::baselines
