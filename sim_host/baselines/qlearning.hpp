// Tabular Q-learning for one module: a table Q(s, a) over the module's own input states and its outputs,
// epsilon-greedy actions, and the n-step update
//   Q(s, a) <- Q(s, a) + alpha (G + gamma^n max_a' Q(s', a') - Q(s, a)),  G = sum_{i<n} gamma^i r_i
// with r_i the robot's shared reward for the i-th period after the action and s' the state n periods later
// (n = 1: the one-step update). Each module learns alone from its own table, inputs and decisions: distributed
// tabular Q-learning with local sensing, as in "Learning to crawl" (Gagliardi and Seminara).
#pragma once

#include <cstdint>
#include <vector>

#include "sim_host/baselines/random.hpp"

namespace vertebra::sim::baselines {

struct QParams {
  double alpha = 0.1;    // learning rate
  double gamma = 0.9;    // discount per control period
  double epsilon = 0.02; // probability of a uniformly random action
  // Among equal values the greedy action is the first in the alphabet's order (false: one of them at random).
  // The first is what the SPI learner does with untried rules.
  bool first_of_ties = true;
  // n of the n-step return: the periods of reward an action is credited with before the table's estimate
  // takes over. A decision's effect on the body's speed lasts about one oscillation (the SPI learner's reward
  // horizon is 6 periods), and single periods' progress swings with the gait's phase.
  int steps = 1;
  // Seconds over which the exploration falls linearly from 1 (every action random) to epsilon; 0: epsilon
  // from the start.
  double explore_s = 0.0;
};

class ModuleQ {
 public:
  ModuleQ(int states, int actions, QParams params, std::uint64_t seed);

  // The action in state `state`, random with probability `epsilon` (the params' by default), greedy otherwise;
  // last_random() says whether it was the random one.
  int act(int state);
  int act(int state, double epsilon);
  const QParams& params() const { return params_; }
  // The update for (state, action) -> `reward` (G, the discounted rewards of the n periods after it) ->
  // next_state (n periods later), whose estimate counts `bootstrap` (gamma^n) times.
  void learn(int state, int action, double reward, int next_state, double bootstrap);
  double gamma() const { return params_.gamma; }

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
