// Tabular Q-learning for one module: a table Q(s, a) over the module's own input states and its outputs,
// epsilon-greedy actions, and the one-step update
//   Q(s, a) <- Q(s, a) + alpha (r + gamma max_a' Q(s', a') - Q(s, a))
// with r the robot's shared reward for the period that followed the action. Each module learns alone from its
// own table, inputs and decisions: the distributed tabular learner of "Learning to crawl"-style work.
#pragma once

#include <cstdint>
#include <vector>

#include "sim_host/baselines/random.hpp"

namespace vertebra::sim::baselines {

struct QParams {
  double alpha = 0.1;    // learning rate
  double gamma = 0.9;    // discount per control period
  double epsilon = 0.05; // probability of a uniformly random action
  // Among equal values the greedy action is the first in the alphabet's order (false: one of them at random).
  // The first is what the SPI learner does with untried rules.
  bool first_of_ties = true;
};

class ModuleQ {
 public:
  ModuleQ(int states, int actions, QParams params, std::uint64_t seed);

  // The action in state `state` (epsilon-greedy); last_random() says whether it was the random one.
  int act(int state);
  // The update for (state, action) -> reward -> next_state.
  void learn(int state, int action, double reward, int next_state);

  bool last_random() const { return last_random_; }
  double value(int state, int action) const { return q_[index(state, action)]; }
  int states() const { return states_; }
  int actions() const { return actions_; }

 private:
  std::size_t index(int state, int action) const {
    return static_cast<std::size_t>(state) * static_cast<std::size_t>(actions_) + static_cast<std::size_t>(action);
  }
  int greedy(int state);
  int states_;
  int actions_;
  QParams params_;
  Random random_;
  std::vector<double> q_;
  bool last_random_ = false;
};

}  // namespace vertebra::sim::baselines
