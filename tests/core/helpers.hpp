// Shared fixtures for the core tests: a test capacity, small networks, and brute-force recomputations that
// the learner's incremental statistics are checked against.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/stats.hpp"

namespace vertebra::core::test {

using TestCap = Capacity<8, 4, 8, 8, 512, 1024, 4, 8>;
using SmallCap = Capacity<4, 2, 4, 4, 64, 64, 4, 4>;

// n neurons, each with `outputs` outputs and inputs[k] levels (0 = absent), uniform over [0, levels).
template <class Cap>
NetworkConfig<Cap> uniform_network(std::uint8_t neurons, std::uint8_t outputs,
                                   std::initializer_list<std::uint8_t> levels) {
  NetworkConfig<Cap> net;
  net.neurons = neurons;
  net.reward_scale = 1.0f;
  for (std::uint8_t j = 0; j < neurons; ++j) {
    net.neuron[j].outputs = outputs;
    std::size_t k = 0;
    for (std::uint8_t l : levels) {
      if (l > 0) net.neuron[j].inputs[k] = Quantizer<Cap::kLevels>::uniform(0.0f, static_cast<float>(l), l);
      ++k;
    }
  }
  return net;
}

// Statistics of the window samples a premise covers, recomputed from scratch.
template <class Cap>
Stats brute_stats(const Learner<Cap>& learner, const Premise<Cap>& p) {
  Stats s;
  for (std::size_t i = 0; i < learner.window_size(); ++i) {
    const Sample<Cap> sample = learner.window_sample(i);
    if (p.covers(sample)) s.add(sample.reward, learner.window_high(i));
  }
  return s;
}

// The immediate sub-rules of a premise in the learner's order (P first, then x1, x2, ...).
template <class Cap>
std::size_t sub_premises(const Premise<Cap>& p, Premise<Cap>* out) {
  std::size_t count = 0;
  if (p.neuron != kNone) {
    out[count] = p;
    out[count].neuron = kNone;
    ++count;
  }
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    if (p.levels[k] == kNone) continue;
    out[count] = p;
    out[count].levels[k] = kNone;
    ++count;
  }
  return count;
}

// Every stored rule's own and sub-rule statistics equal a recomputation over the window.
template <class Cap>
bool table_is_exact(const Learner<Cap>& learner, std::size_t* bad_index = nullptr) {
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const auto& e = learner.entry(i);
    const Premise<Cap> p = e.premise();
    bool ok = brute_stats(learner, p) == e.own;
    Premise<Cap> subs[Cap::kAttributes];
    const std::size_t count = sub_premises(p, subs);
    for (std::size_t s = 0; s < count && ok; ++s) ok = brute_stats(learner, subs[s]) == e.sub[s];
    if (!ok) {
      if (bad_index != nullptr) *bad_index = i;
      return false;
    }
  }
  return true;
}

template <class Cap>
bool has_law(const Learner<Cap>& learner, const Premise<Cap>& p) {
  const std::uint16_t i = learner.find(p);
  return i != kNoRule && learner.rule(i).law;
}

}  // namespace vertebra::core::test
