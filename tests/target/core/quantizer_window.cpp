// Target-side checks of the quantizer and the experience window, including eviction and the exactness of the
// learner's incremental statistics against a recomputation over its window.
#include <cstdint>
#include <limits>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/quantizer.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/window.hpp"
#include "tests/target/harness/target_test.hpp"

namespace {

namespace core = vertebra::core;
using Q = core::Quantizer<8>;
using SmallCap = core::Capacity<4, 2, 4, 4, 64, 64, 4, 4>;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

core::NetworkConfig<SmallCap> small_network() {
  core::NetworkConfig<SmallCap> net;
  net.neurons = 4;
  net.reward_scale = 1.0f;
  for (std::uint8_t j = 0; j < 4; ++j) {
    net.neuron[j].outputs = 3;
    net.neuron[j].inputs[0] = core::Quantizer<4>::uniform(0.0f, 4.0f, 4);
    if (j != 3) net.neuron[j].inputs[1] = core::Quantizer<4>::uniform(0.0f, 2.0f, 2);  // neuron 4 lacks x2
  }
  return net;
}

core::Learner<SmallCap> learner;

// Statistics of the window samples a premise covers, recomputed from scratch.
core::Stats brute_stats(const core::Premise<SmallCap>& p) {
  core::Stats s;
  for (std::size_t i = 0; i < learner.window_size(); ++i) {
    const core::Sample<SmallCap> sample = learner.window_sample(i);
    if (p.covers(sample)) s.add(sample.reward, learner.window_high(i));
  }
  return s;
}

core::Sample<SmallCap> random_sample(core::Rng& rng) {
  core::Sample<SmallCap> s;
  s.neuron = static_cast<std::uint8_t>(rng.below(4));
  s.levels[0] = static_cast<std::uint8_t>(rng.below(4));
  s.levels[1] = s.neuron == 3 ? core::kAbsent : static_cast<std::uint8_t>(rng.below(2));
  s.output = static_cast<std::uint8_t>(rng.below(3));
  s.reward = static_cast<std::int16_t>(static_cast<std::int32_t>(rng.below(2001)) - 1000 +
                                       (s.output == s.levels[0] ? 700 : 0));
  return s;
}

}  // namespace

VTEST(Quantizer, UniformBinEdges) {
  const Q q = Q::uniform(0.0f, 4.0f, 4);
  VCHECK_EQ(q.validate(), core::ConfigError::kOk);
  VCHECK_EQ(q.levels(), 4u);
  VCHECK_EQ(q.quantize(-1.0f), 0u);    // below the range: first bin
  VCHECK_EQ(q.quantize(0.0f), 0u);
  VCHECK_EQ(q.quantize(0.999f), 0u);
  VCHECK_EQ(q.quantize(1.0f), 1u);     // bins are closed below
  VCHECK_EQ(q.quantize(3.999f), 3u);
  VCHECK_EQ(q.quantize(4.0f), 3u);     // hi itself is in the last bin
  VCHECK_EQ(q.quantize(1e30f), 3u);
  VCHECK_EQ(q.quantize(kNaN), core::kAbsent);
  const Q signed_range = Q::uniform(-1.25f, 1.25f, 5);
  VCHECK_EQ(signed_range.quantize(-0.76f), 0u);
  VCHECK_EQ(signed_range.quantize(-0.74f), 1u);
  VCHECK_EQ(signed_range.quantize(0.0f), 2u);
  VCHECK_EQ(signed_range.quantize(1.2f), 4u);
}

VTEST(Quantizer, ThresholdsAndAbsent) {
  const float thresholds[] = {0.5f, 1.5f};
  const Q q = Q::thresholds(thresholds, 2);
  VCHECK_EQ(q.validate(), core::ConfigError::kOk);
  VCHECK_EQ(q.levels(), 3u);
  VCHECK_EQ(q.quantize(0.4999f), 0u);
  VCHECK_EQ(q.quantize(0.5f), 1u);
  VCHECK_EQ(q.quantize(1.4999f), 1u);
  VCHECK_EQ(q.quantize(1.5f), 2u);
  VCHECK_EQ(q.quantize(kNaN), core::kAbsent);
  const Q absent = Q::absent();
  VCHECK(!absent.present());
  VCHECK_EQ(absent.levels(), 0u);
  VCHECK_EQ(absent.quantize(1.0f), core::kAbsent);
}

VTEST(Quantizer, InvalidConfigurationsAreReported) {
  VCHECK_EQ(Q::uniform(1.0f, 1.0f, 3).validate(), core::ConfigError::kBadRange);
  VCHECK_EQ(Q::uniform(0.0f, kNaN, 3).validate(), core::ConfigError::kBadRange);
  VCHECK_EQ(Q::uniform(0.0f, 1.0f, 0).validate(), core::ConfigError::kNoLevels);
  VCHECK_EQ(Q::uniform(0.0f, 1.0f, 9).validate(), core::ConfigError::kTooManyLevels);
  const float unsorted[] = {1.0f, 0.5f};
  VCHECK_EQ(Q::thresholds(unsorted, 2).validate(), core::ConfigError::kThresholdsNotSorted);
  const float many[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  VCHECK_EQ(Q::thresholds(many, 8).validate(), core::ConfigError::kTooManyLevels);
  // An invalid quantizer never produces a level.
  VCHECK_EQ(Q::uniform(1.0f, 1.0f, 3).quantize(1.0f), core::kAbsent);
}

VTEST(Window, RingEvictsOldestFirst) {
  static core::Window<SmallCap> window;
  window.reset(3);
  VCHECK_EQ(window.capacity(), 3u);
  VCHECK(window.empty());
  for (std::int16_t r = 1; r <= 5; ++r) {
    if (window.full()) window.pop();
    core::Window<SmallCap>::Slot slot;
    slot.reward = r;
    slot.output = static_cast<std::uint8_t>(r % 3);
    VCHECK(window.push(slot, r % 2 == 0));
  }
  VCHECK(window.full());
  VCHECK_EQ(window.oldest_seq(), 2u);
  VCHECK_EQ(window.end_seq(), 5u);
  VCHECK(!window.holds(1u));
  VCHECK(window.holds(4u));
  VCHECK(!window.holds(5u));
  VCHECK_EQ(window.at(2u).reward, 3);
  VCHECK_EQ(window.at(4u).reward, 5);
  VCHECK(window.high(3u));   // reward 4
  VCHECK(!window.high(4u));  // reward 5
  core::Window<SmallCap>::Slot extra;
  VCHECK(!window.push(extra, false));  // full: the caller must evict first
  window.reset(1);
  VCHECK_EQ(window.capacity(), 2u);  // clamped to the minimum
}

VTEST(Window, LearnerStatisticsStayExactThroughEvictions) {
  core::LearnerParams params;
  params.window = 64;
  params.exploration = 0.0f;
  VREQUIRE(learner.configure(small_network(), params, core::kAllNeurons).ok());
  core::Rng rng(11u);
  static core::Sample<SmallCap> history[300];
  for (std::uint32_t i = 0; i < 300u; ++i) {
    history[i] = random_sample(rng);
    VREQUIRE(learner.add_sample(history[i]) == core::SampleStatus::kOk);
    if (i % 3u == 0u) learner.learn_slice();
  }
  VCHECK_EQ(learner.window_size(), 64u);
  VCHECK_EQ(learner.counters().samples_added, 300u);
  VCHECK_EQ(learner.counters().samples_evicted, 236u);
  for (std::size_t i = 0; i < 64u; ++i) {
    VCHECK(learner.window_sample(i) == history[236u + i]);
  }
  core::Stats global;
  for (std::size_t i = 0; i < 64u; ++i) global.add(history[236u + i].reward, learner.window_high(i));
  VCHECK(learner.window_stats() == global);
  VCHECK_GT(learner.rule_count(), 3u);  // the search stored more than the roots
  std::uint32_t exact = 0;
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<SmallCap> rule = learner.rule(i);
    const core::Stats brute = brute_stats(rule.premise);
    if (brute == rule.stats) {
      ++exact;
    } else {
      VCHECK_EQ(rule.stats.n, brute.n);
      VCHECK_EQ(rule.stats.sum, brute.sum);
      VCHECK_EQ(rule.stats.sum_sq, brute.sum_sq);
    }
  }
  VCHECK_EQ(exact, learner.rule_count());
}

VTEST(Window, BadSamplesAreRejectedAndCounted) {
  VREQUIRE(learner.configure(small_network(), core::LearnerParams{}, core::kAllNeurons).ok());
  core::Sample<SmallCap> s;
  s.neuron = 0;
  s.levels[0] = 1;
  s.levels[1] = 0;
  VCHECK(learner.add_sample(s) == core::SampleStatus::kOk);
  core::Sample<SmallCap> bad = s;
  bad.neuron = 4;
  VCHECK(learner.add_sample(bad) == core::SampleStatus::kBadNeuron);
  bad = s;
  bad.output = 3;
  VCHECK(learner.add_sample(bad) == core::SampleStatus::kBadOutput);
  bad = s;
  bad.levels[0] = 4;
  VCHECK(learner.add_sample(bad) == core::SampleStatus::kBadLevel);
  bad = s;
  bad.neuron = 3;  // neuron 4 has no x2
  VCHECK(learner.add_sample(bad) == core::SampleStatus::kBadLevel);
  bad.levels[1] = core::kAbsent;
  VCHECK(learner.add_sample(bad) == core::SampleStatus::kOk);
  VCHECK_EQ(learner.counters().samples_rejected, 4u);
  VCHECK_EQ(learner.window_size(), 2u);
}
