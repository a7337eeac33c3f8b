#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "firmware/core/neuron.hpp"
#include "firmware/core/rng.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint32_t x = a.next();
    ASSERT_EQ(x, b.next());
    differ += x != c.next() ? 1 : 0;
  }
  EXPECT_GT(differ, 990);
}

TEST(Rng, BelowIsInRangeAndRoughlyUniform) {
  Rng rng(5);
  std::array<int, 7> counts{};
  for (int i = 0; i < 70000; ++i) {
    const std::uint32_t v = rng.below(7);
    ASSERT_LT(v, 7u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // sd ~93
  EXPECT_EQ(rng.below(0), 0u);
  EXPECT_EQ(rng.below(1), 0u);
}

TEST(Rng, ProbabilityThreshold) {
  EXPECT_EQ(Rng::probability_threshold(0.0f), 0u);
  EXPECT_EQ(Rng::probability_threshold(-1.0f), 0u);
  EXPECT_EQ(Rng::probability_threshold(std::numeric_limits<float>::quiet_NaN()), 0u);
  EXPECT_EQ(Rng::probability_threshold(1.0f), 0xFFFFFFFFu);
  EXPECT_EQ(Rng::probability_threshold(0.5f), 0x80000000u);
  Rng rng(8);
  int hits = 0;
  const std::uint32_t t = Rng::probability_threshold(0.25f);
  for (int i = 0; i < 40000; ++i) hits += rng.chance(t) ? 1 : 0;
  EXPECT_NEAR(hits, 10000, 300);
}

TEST(Neuron, QuantizesDecidesAndMakesItsSample) {
  NetworkConfig<Cap> net = test::uniform_network<Cap>(2, 3, {4});
  const float thresholds[] = {-1.0f, 1.0f};
  net.neuron[1].inputs[1] = Quantizer<Cap::kLevels>::thresholds(thresholds, 2);
  auto learner = std::make_unique<Learner<Cap>>();
  ASSERT_TRUE(learner->configure(net, {}, 1).ok());
  Neuron<Cap> neuron;
  ASSERT_EQ(neuron.configure(net, 2).error, ConfigError::kBadNeuron);
  ASSERT_TRUE(neuron.configure(net, 1).ok());
  EXPECT_EQ(neuron.outputs(), 3);
  Rng rng(1);
  const NeuronStep<Cap> step = neuron.step(*learner, {2.5f, 0.0f, 9.0f, 9.0f}, rng);
  EXPECT_EQ(step.t, 0u);
  EXPECT_EQ(step.levels[0], 2);
  EXPECT_EQ(step.levels[1], 1);
  EXPECT_EQ(step.levels[2], kAbsent);  // the neuron has no x3: its value is ignored
  EXPECT_TRUE(step.decision.valid);
  EXPECT_LT(step.decision.output, 3);
  EXPECT_TRUE(step.decision.random);  // nothing learnt yet
  const Sample<Cap> s = neuron.sample(step, -42);
  EXPECT_EQ(s.neuron, 1);
  EXPECT_EQ(s.output, step.decision.output);
  EXPECT_EQ(s.reward, -42);
  EXPECT_EQ(s.levels, step.levels);
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kOk);
  EXPECT_EQ(neuron.step(*learner, {0.0f, std::nanf(""), 0.0f, 0.0f}, rng).t, 1u);
  EXPECT_EQ(neuron.nan_inputs(), 1u);
  EXPECT_EQ(neuron.time(), 2u);
}

}  // namespace
}  // namespace vertebra::core
