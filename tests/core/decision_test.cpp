// The decision procedure: the applicable law with the highest estimate (kBestLaw); the highest optimistic bound
// over laws and base rules (kOptimistic); the minimum inputs a deciding rule reads; a uniform random output when
// no rule applies; the exploration rate.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "firmware/core/learner.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;

// One neuron, x1 in {0, 1}, three outputs. With x1 = 0: y=0 pays 300, y=1 pays 200, y=2 pays 0; with x1 = 1
// every output pays 0 except y=2, which pays 400.
std::unique_ptr<Learner<Cap>> trained(float exploration) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.exploration = exploration;
  EXPECT_TRUE(learner->configure(test::uniform_network<Cap>(1, 3, {2}), p, 0).ok());
  Rng noise(4);
  for (int round = 0; round < 60; ++round) {
    for (std::uint8_t x1 = 0; x1 < 2; ++x1) {
      for (std::uint8_t y = 0; y < 3; ++y) {
        Sample<Cap> s;
        s.levels[0] = x1;
        s.output = y;
        const int pay = x1 == 0 ? (y == 0 ? 300 : (y == 1 ? 200 : 0)) : (y == 2 ? 400 : 0);
        s.reward = static_cast<std::int16_t>(pay + static_cast<int>(noise.below(21)) - 10);
        learner->add_sample(s);
      }
    }
  }
  for (int i = 0; i < 5000 && !learner->converged(); ++i) learner->learn_slice();
  EXPECT_TRUE(learner->converged());
  return learner;
}

Levels<Cap> with_x1(std::uint8_t x1) {
  Levels<Cap> levels = absent_levels<Cap>();
  levels[0] = x1;
  return levels;
}

TEST(Decision, TakesTheApplicableLawWithTheHighestEstimate) {
  auto learner = trained(0.0f);
  Rng rng(1);
  const Decision<Cap> d0 = learner->decide(0, with_x1(0), rng);
  ASSERT_TRUE(d0.valid);
  EXPECT_FALSE(d0.random);
  EXPECT_EQ(d0.output, 0);
  ASSERT_NE(d0.rule, kNoRule);
  EXPECT_EQ(d0.premise.levels[0], 0);  // (x1=0)&(y=0), estimate ~300
  EXPECT_NEAR(static_cast<double>(d0.stats.sum) / d0.stats.n, 300.0, 5.0);
  const Decision<Cap> d1 = learner->decide(0, with_x1(1), rng);
  EXPECT_FALSE(d1.random);
  EXPECT_EQ(d1.output, 2);  // (x1=1)&(y=2), ~400, beats the roots (y=0) ~150 and (y=2) ~200
  EXPECT_EQ(d1.premise.levels[0], 1);
  // The choice is the maximum over the applicable laws, recomputed here from the table.
  for (std::uint8_t x1 = 0; x1 < 2; ++x1) {
    double best = -1e9;
    std::uint8_t best_output = 0xFF;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      const RuleInfo<Cap> r = learner->rule(i);
      if (!r.law) continue;
      if (r.premise.levels[0] != kNone && r.premise.levels[0] != x1) continue;
      const double estimate = static_cast<double>(r.stats.sum) / r.stats.n;
      if (estimate > best) {
        best = estimate;
        best_output = r.premise.output;
      }
    }
    EXPECT_EQ(learner->decide(0, with_x1(x1), rng).output, best_output);
  }
  EXPECT_EQ(learner->counters().decisions_common, learner->counters().decisions);
}

TEST(Decision, RandomAndUniformWhenNoLawApplies) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.exploration = 0.0f;
  ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(1, 4, {2}), p, 0).ok());
  Rng rng(2);
  std::array<int, 4> counts{};
  constexpr int kDraws = 40000;
  for (int i = 0; i < kDraws; ++i) {
    const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
    ASSERT_TRUE(d.random);
    ASSERT_FALSE(d.explored);
    ASSERT_EQ(d.rule, kNoRule);
    ++counts[d.output];
  }
  for (int c : counts) EXPECT_NEAR(c, kDraws / 4, 400);  // sd ~87
  EXPECT_EQ(learner->counters().decisions_no_rule, static_cast<std::uint32_t>(kDraws));
}

TEST(Decision, ExplorationRate) {
  auto learner = trained(0.2f);
  Rng rng(3);
  int explored = 0;
  std::array<int, 3> explored_outputs{};
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
    if (d.explored) {
      ASSERT_TRUE(d.random);
      ++explored;
      ++explored_outputs[d.output];
    } else {
      ASSERT_EQ(d.output, 0);
    }
  }
  EXPECT_NEAR(explored, kDraws / 5, 250);  // sd ~57
  for (int c : explored_outputs) EXPECT_NEAR(c, explored / 3, 150);
  EXPECT_EQ(learner->counters().decisions_explored, static_cast<std::uint32_t>(explored));
}

// Two neurons, x1 alternating 0/1; neuron 1 (0-based 0) alone is paid 500 for y=1 (noise 0..10), then the
// search runs to convergence.
void train_neuron_one_paid_for_y1(Learner<Cap>& learner, std::uint64_t seed) {
  Rng noise(seed);
  for (int round = 0; round < 100; ++round) {
    for (std::uint8_t j = 0; j < 2; ++j) {
      for (std::uint8_t y = 0; y < 2; ++y) {
        Sample<Cap> s;
        s.neuron = j;
        s.levels[0] = static_cast<std::uint8_t>(round % 2);
        s.output = y;
        s.reward = static_cast<std::int16_t>((j == 0 && y == 1 ? 500 : 0) + static_cast<int>(noise.below(11)));
        learner.add_sample(s);
      }
    }
  }
  for (int i = 0; i < 5000 && !learner.converged(); ++i) learner.learn_slice();
}

TEST(Decision, SpecificRulesAreReportedAsSuch) {
  // Two neurons; neuron 1 (0-based 0) alone is paid for y=1.
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.exploration = 0.0f;
  ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(2, 2, {2}), p, 0).ok());
  train_neuron_one_paid_for_y1(*learner, 5);
  Rng rng(6);
  const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
  EXPECT_EQ(d.output, 1);
  EXPECT_TRUE(d.specific);
  EXPECT_EQ(d.premise.neuron, 0);
  EXPECT_EQ(learner->counters().decisions_specific, 1u);
}

// One neuron, x1 in {0, 1}, three outputs, optimistic decisions over every "(x1=a) & (y=c)" (d0 = 3). With x1 = 0,
// y=0 was tried 60 times and pays 300 +- 10; y=1 was tried `tries_of_1` times and pays 250 +- 100; y=2 never.
std::unique_ptr<Learner<Cap>> optimistic(float optimism, int tries_of_1) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.decision = DecisionRule::kOptimistic;
  p.optimism = optimism;
  p.d0 = 3;
  p.exploration = 0.0f;
  p.min_decision_length = 2;
  p.min_decision_inputs = 1;
  EXPECT_TRUE(learner->configure(test::uniform_network<Cap>(1, 3, {2}), p, 0).ok());
  Rng noise(8);
  for (int i = 0; i < 60; ++i) {
    Sample<Cap> s;
    s.levels[0] = 0;
    s.output = 0;
    s.reward = static_cast<std::int16_t>(300 + static_cast<int>(noise.below(21)) - 10);
    learner->add_sample(s);
    if (i < tries_of_1) {
      s.output = 1;
      s.reward = static_cast<std::int16_t>(i % 2 == 0 ? 150 : 350);
      learner->add_sample(s);
    }
  }
  for (int i = 0; i < 5000 && !learner->converged(); ++i) learner->learn_slice();
  EXPECT_TRUE(learner->converged());
  return learner;
}

// The bound decide() ranks by, recomputed in double from a rule's sums.
double bound_of(const RuleInfo<Cap>& r, double c) {
  const double n = r.stats.n;
  const double mean = static_cast<double>(r.stats.sum) / n;
  const double var = (static_cast<double>(r.stats.sum_sq) - n * mean * mean) / (n - 1.0);
  return mean + c * std::sqrt(var) / std::sqrt(n);
}

TEST(Decision, OptimisticTriesAnOutputWithFewerThanTwoSamplesFirst) {
  auto learner = optimistic(1.0f, 4);
  Rng rng(9);
  const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
  ASSERT_TRUE(d.valid);
  EXPECT_FALSE(d.random);
  EXPECT_EQ(d.output, 2);  // "(x1=0) & (y=2)": a base rule, not a law, with no sample yet
  EXPECT_FALSE(d.law);
  EXPECT_EQ(d.stats.n, 0);
  EXPECT_EQ(d.premise.levels[0], 0);
  EXPECT_EQ(learner->counters().decisions_base, 1u);
  // Unseen x1 = 1: every "(x1=1) & (y=c)" is untried; the earliest in the table decides, never a root.
  const Decision<Cap> d1 = learner->decide(0, with_x1(1), rng);
  EXPECT_FALSE(d1.random);
  EXPECT_EQ(d1.premise.levels[0], 1);
}

// A fresh learner deciding by its roots alone (d0 = 2): the untried root earliest in the table decides, and the
// table starts with "(y=first_root)", the other roots after it in output order.
TEST(Decision, AFreshLearnerTriesTheFirstRootFirst) {
  for (const std::uint8_t first : {0, 1, 2}) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.decision = DecisionRule::kOptimistic;
    p.exploration = 0.0f;
    p.first_root = first;
    ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(1, 3, {2}), p, 0).ok());
    ASSERT_EQ(learner->rule_count(), 3u);
    const std::uint8_t order[3][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}};
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(learner->rule(i).premise.output, order[first][i]) << +first;
    Rng rng(5);
    const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
    ASSERT_TRUE(d.valid);
    EXPECT_FALSE(d.random);
    EXPECT_EQ(d.output, first);
    EXPECT_EQ(d.stats.n, 0);
  }
  // A first root no neuron's alphabet has is refused by the capacity check, or, within it, starts at 0.
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.first_root = 5;
  ASSERT_LT(p.first_root, Cap::kOutputs);
  ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(1, 3, {2}), p, 0).ok());
  EXPECT_EQ(learner->rule(0).premise.output, 0);
}

TEST(Decision, OptimisticRanksByEstimatePlusBonus) {
  // y=1 has 20 samples of mean 250 and sd ~100: its bound passes y=0's (300, sd 6, 60 samples) once
  // c * 100 / sqrt(20) > 50 + c * 6 / sqrt(60), i.e. c > ~2.3. y=2 stays untried, so x1 = 0 is asked after
  // giving y=2 two samples of 0.
  for (const float c : {0.0f, 1.0f, 4.0f, 8.0f}) {
    auto learner = optimistic(c, 20);
    for (int i = 0; i < 2; ++i) {
      Sample<Cap> s;
      s.levels[0] = 0;
      s.output = 2;
      s.reward = static_cast<std::int16_t>(i);
      learner->add_sample(s);
    }
    for (int i = 0; i < 5000 && !learner->converged(); ++i) learner->learn_slice();
    Rng rng(10);
    const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
    ASSERT_FALSE(d.random) << c;
    double best = -1e9;
    std::uint8_t best_output = 0xFF;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      const RuleInfo<Cap> r = learner->rule(i);
      if (r.length < 2 || r.premise.levels[0] != 0 || r.stats.n < 2) continue;
      const double b = bound_of(r, c);
      if (b > best) {
        best = b;
        best_output = r.premise.output;
      }
    }
    EXPECT_EQ(d.output, best_output) << c;
    EXPECT_EQ(d.output, c < 2.0f ? 0 : 1) << c;
  }
}

// A learner for the re-trial tests: x1 in {0, 1}, three outputs, a 40-sample window, optimistic decisions by
// "(x1=v) & (y=c)" rules, marks cleared every `retrial` samples (0: no marks).
std::unique_ptr<Learner<Cap>> retrial_learner(std::uint32_t retrial) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.decision = DecisionRule::kOptimistic;
  p.d0 = 3;
  p.exploration = 0.0f;
  p.min_decision_length = 2;
  p.min_decision_inputs = 1;
  p.window = 40;
  p.retrial_samples = retrial;
  EXPECT_TRUE(learner->configure(test::uniform_network<Cap>(1, 3, {2}), p, 0).ok());
  return learner;
}

void add_samples(Learner<Cap>& learner, std::uint8_t x1, std::uint8_t y, int count, int reward) {
  for (int i = 0; i < count; ++i) {
    Sample<Cap> s;
    s.levels[0] = x1;
    s.output = y;
    s.reward = static_cast<std::int16_t>(reward + i % 3);
    learner.add_sample(s);
  }
  for (int i = 0; i < 5000 && !learner.converged(); ++i) learner.learn_slice();
}

// y=1 and y=2 are tried in context x1 = 0, then 40 samples of y=0 push their samples out of the window.
std::unique_ptr<Learner<Cap>> tried_then_forgotten(std::uint32_t retrial) {
  auto learner = retrial_learner(retrial);
  add_samples(*learner, 0, 1, 2, 0);
  add_samples(*learner, 0, 2, 2, 0);
  add_samples(*learner, 0, 0, 40, 300);
  return learner;
}

TEST(Decision, WithoutMarksARuleWhoseSamplesLeftTheWindowIsTriedAgain) {
  auto learner = tried_then_forgotten(0);
  Rng rng(11);
  const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
  ASSERT_TRUE(d.valid);
  EXPECT_FALSE(d.random);
  // Their samples gone, y=1 and y=2 are untried again and come first.
  EXPECT_NE(d.output, 0);
  EXPECT_EQ(d.stats.n, 0);
}

TEST(Decision, ARuleTriedBeforeIsNotTriedAgainUntilTheMarksAreCleared) {
  auto learner = tried_then_forgotten(100);
  Rng rng(11);
  const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
  ASSERT_TRUE(d.valid);
  EXPECT_FALSE(d.random);
  // Marked, they wait: the rule with samples decides.
  EXPECT_EQ(d.output, 0);
  EXPECT_EQ(d.stats.n, 40);
  // 44 samples so far: at the 100th the marks are cleared, and the untried outputs come first again.
  add_samples(*learner, 0, 0, 55, 300);
  EXPECT_EQ(learner->decide(0, with_x1(0), rng).output, 0);
  add_samples(*learner, 0, 0, 1, 300);
  const Decision<Cap> again = learner->decide(0, with_x1(0), rng);
  EXPECT_NE(again.output, 0);
  EXPECT_EQ(again.stats.n, 0);
}

TEST(Decision, AMarkedRuleStillDecidesWhereNothingElseApplies) {
  // Every output is tried in context x1 = 0, then 40 samples of x1 = 1 leave x1 = 0 with no sample at all.
  auto learner = retrial_learner(1000);
  for (std::uint8_t y = 0; y < 3; ++y) add_samples(*learner, 0, y, 2, 100 * y);
  add_samples(*learner, 1, 0, 40, 300);
  Rng rng(12);
  const Decision<Cap> d = learner->decide(0, with_x1(0), rng);
  ASSERT_TRUE(d.valid);
  EXPECT_FALSE(d.random);
  EXPECT_EQ(d.stats.n, 0);
  EXPECT_EQ(d.premise.levels[0], 0);
}

TEST(Decision, RulesWithoutAnInputDoNotDecideWhenInputsAreRequired) {
  // Neuron 0 alone is paid for y=1 whatever x1 is: "(i=0) & (y=1)" is a law. With min_decision_inputs = 1
  // it may not decide: a deciding rule reads x1.
  for (const std::uint8_t inputs : {std::uint8_t{0}, std::uint8_t{1}}) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.exploration = 0.0f;
    p.min_decision_length = 2;
    p.min_decision_inputs = inputs;
    ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(2, 2, {2}), p, 0).ok());
    train_neuron_one_paid_for_y1(*learner, 11);
    bool p_only_law = false;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      const RuleInfo<Cap> r = learner->rule(i);
      if (r.law && r.length == 2 && r.premise.neuron == 0 && r.premise.levels[0] == kNone) p_only_law = true;
    }
    ASSERT_TRUE(p_only_law) << "the scenario needs the law (i=0) & (y=1)";
    Rng rng(12);
    int without_input = 0;
    for (int i = 0; i < 100; ++i) {
      const Decision<Cap> d = learner->decide(0, with_x1(static_cast<std::uint8_t>(i % 2)), rng);
      if (!d.random && d.premise.levels[0] == kNone) ++without_input;
    }
    if (inputs == 0) {
      EXPECT_EQ(without_input, 100);  // (i=0) & (y=1), the best law, decides every time
    } else {
      EXPECT_EQ(without_input, 0);
    }
  }
}

TEST(Decision, InvalidRequests) {
  Learner<Cap> unconfigured;
  Rng rng(7);
  EXPECT_FALSE(unconfigured.decide(0, with_x1(0), rng).valid);
  auto learner = trained(0.0f);
  EXPECT_FALSE(learner->decide(1, with_x1(0), rng).valid);  // only one neuron
}

}  // namespace
}  // namespace vertebra::core
