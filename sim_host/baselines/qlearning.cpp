#include "sim_host/baselines/qlearning.hpp"

#include <algorithm>

namespace vertebra::sim::baselines {

ModuleQ::ModuleQ(int states, int actions, QParams params, std::uint64_t seed)
    : states_(std::max(states, 1)), actions_(std::max(actions, 1)), params_(params), random_(seed),
      q_(static_cast<std::size_t>(states_) * static_cast<std::size_t>(actions_), 0.0) {}

int ModuleQ::greedy(int state) {
  int best = 0;
  int ties = 1;
  for (int a = 1; a < actions_; ++a) {
    const double v = q_[index(state, a)];
    const double b = q_[index(state, best)];
    if (v > b) {
      best = a;
      ties = 1;
    } else if (v == b && !params_.first_of_ties) {
      // Reservoir choice among the tied: each of them ends up chosen with probability 1 / ties.
      ++ties;
      if (random_.below(ties) == 0) best = a;
    }
  }
  return best;
}

int ModuleQ::act(int state) { return act(state, params_.epsilon); }

int ModuleQ::act(int state, double epsilon) {
  state = std::clamp(state, 0, states_ - 1);
  last_random_ = random_.uniform() < epsilon;
  return last_random_ ? random_.below(actions_) : greedy(state);
}

void ModuleQ::learn(int state, int action, double reward, int next_state, double bootstrap) {
  state = std::clamp(state, 0, states_ - 1);
  next_state = std::clamp(next_state, 0, states_ - 1);
  double next_best = q_[index(next_state, 0)];
  for (int a = 1; a < actions_; ++a) next_best = std::max(next_best, q_[index(next_state, a)]);
  double& q = q_[index(state, std::clamp(action, 0, actions_ - 1))];
  q += params_.alpha * (reward + bootstrap * next_best - q);
}

}  // namespace vertebra::sim::baselines
