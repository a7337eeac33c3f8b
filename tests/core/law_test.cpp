// The law test: R must beat S \ R for EVERY immediate sub-rule S, with min support on both sides; the
// length-1 rules are compared with the rest of the window; Welch and Fisher are selectable.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/core/law_test.hpp"
#include "firmware/core/learner.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;

struct Cell {
  std::uint8_t neuron;
  std::uint8_t x1;
  std::uint8_t y;
  int reward;  // mean; samples alternate reward - 1, reward, reward + 1
  int count;
};

// Two neurons, x1 in {0, 1}, y in {0, 1}; d0 = 3, d_max = 3 so every length-3 rule is tested.
std::unique_ptr<Learner<Cap>> learn(std::initializer_list<Cell> cells, LearnerParams p = {}) {
  auto learner = std::make_unique<Learner<Cap>>();
  p.d0 = 3;
  p.d_max = 3;
  EXPECT_TRUE(learner->configure(test::uniform_network<Cap>(2, 2, {2}), p, kAllNeurons).ok());
  for (const Cell& c : cells) {
    for (int i = 0; i < c.count; ++i) {
      Sample<Cap> s;
      s.neuron = c.neuron;
      s.levels[0] = c.x1;
      s.output = c.y;
      s.reward = static_cast<std::int16_t>(c.reward + i % 3 - 1);
      EXPECT_EQ(learner->add_sample(s), SampleStatus::kOk);
    }
  }
  for (int i = 0; i < 5000 && !learner->converged(); ++i) learner->learn_slice();
  EXPECT_TRUE(learner->converged());
  return learner;
}

// R = (i=1) & (x1=1) & (y=0). Its sub-rules: (x1=1)&(y=0) (rest: neuron 2's x1=1, y=0 samples) and
// (i=1)&(y=0) (rest: neuron 1's x1=0, y=0 samples).
Premise<Cap> rule_r() {
  Premise<Cap> p;
  p.neuron = 0;
  p.levels[0] = 1;
  p.output = 0;
  return p;
}

TEST(LawTest, BeatingEverySubRuleMakesALaw) {
  const auto learner = learn({{0, 1, 0, 100, 10}, {1, 1, 0, 0, 10}, {0, 0, 0, 0, 10}, {1, 0, 0, 0, 10},
                              {0, 1, 1, 0, 10}, {1, 1, 1, 0, 10}, {0, 0, 1, 0, 10}, {1, 0, 1, 0, 10}});
  EXPECT_TRUE(test::has_law(*learner, rule_r()));
  EXPECT_LT(learner->p_value(learner->find(rule_r())), 1e-6);
}

TEST(LawTest, BeatingOnlySomeSubRulesIsNotALaw) {
  // Neuron 2 is as good with x1=1, y=0: R beats (i=1)&(y=0) \ R but not (x1=1)&(y=0) \ R.
  const auto learner = learn({{0, 1, 0, 100, 10}, {1, 1, 0, 100, 10}, {0, 0, 0, 0, 10}, {1, 0, 0, 0, 10},
                              {0, 1, 1, 0, 10}, {1, 1, 1, 0, 10}, {0, 0, 1, 0, 10}, {1, 0, 1, 0, 10}});
  EXPECT_FALSE(test::has_law(*learner, rule_r()));
  Premise<Cap> common = rule_r();
  common.neuron = kNone;
  EXPECT_TRUE(test::has_law(*learner, common));  // the common (x1=1)&(y=0) is the law here
  // And the other way round: x1 does not matter for neuron 1, so R does not beat (i=1)&(y=0) \ R.
  const auto other = learn({{0, 1, 0, 100, 10}, {1, 1, 0, 0, 10}, {0, 0, 0, 100, 10}, {1, 0, 0, 0, 10},
                            {0, 1, 1, 0, 10}, {1, 1, 1, 0, 10}, {0, 0, 1, 0, 10}, {1, 0, 1, 0, 10}});
  EXPECT_FALSE(test::has_law(*other, rule_r()));
  Premise<Cap> specific = rule_r();
  specific.levels[0] = kNone;
  EXPECT_TRUE(test::has_law(*other, specific));  // (i=1)&(y=0)
}

TEST(LawTest, MinSupportOnTheRuleAndOnTheRest) {
  LearnerParams p;
  p.min_support = 5;
  const auto four = learn({{0, 1, 0, 100, 4}, {1, 1, 0, 0, 10}, {0, 0, 0, 0, 10}, {1, 1, 1, 0, 10}}, p);
  EXPECT_FALSE(test::has_law(*four, rule_r()));  // R has 4 samples
  const auto five = learn({{0, 1, 0, 100, 5}, {1, 1, 0, 0, 10}, {0, 0, 0, 0, 10}, {1, 1, 1, 0, 10}}, p);
  EXPECT_TRUE(test::has_law(*five, rule_r()));
  // The rest of (i=1)&(y=0) has only 4 samples: not a law either.
  const auto thin_rest = learn({{0, 1, 0, 100, 10}, {1, 1, 0, 0, 10}, {0, 0, 0, 0, 4}, {1, 1, 1, 0, 10}}, p);
  EXPECT_FALSE(test::has_law(*thin_rest, rule_r()));
}

TEST(LawTest, LengthOneRulesAreComparedWithTheRestOfTheWindow) {
  const auto learner = learn({{0, 0, 0, 50, 10}, {1, 1, 0, 50, 10}, {0, 0, 1, 0, 10}, {1, 1, 1, 0, 10}});
  Premise<Cap> y0;
  y0.output = 0;
  Premise<Cap> y1;
  y1.output = 1;
  EXPECT_TRUE(test::has_law(*learner, y0));
  EXPECT_FALSE(test::has_law(*learner, y1));
}

TEST(LawTest, TheTestKindIsSelectable) {
  // R's rewards are only a little higher than the rest's and all below the fixed threshold 20: Welch sees the
  // (noise-free) difference, Fisher on the binarised reward sees none.
  LearnerParams p;
  p.fixed_threshold = true;
  p.threshold = 20;
  p.test = TestKind::kWelch;
  const std::initializer_list<Cell> cells = {{0, 1, 0, 12, 12}, {1, 1, 0, 9, 12}, {0, 0, 0, 9, 12},
                                             {1, 0, 0, 9, 12},  {0, 1, 1, 9, 12}, {1, 0, 1, 9, 12}};
  EXPECT_TRUE(test::has_law(*learn(cells, p), rule_r()));
  p.test = TestKind::kFisher;
  EXPECT_FALSE(test::has_law(*learn(cells, p), rule_r()));
  // With the threshold between the two levels Fisher sees it as well.
  p.threshold = 11;
  EXPECT_TRUE(test::has_law(*learn(cells, p), rule_r()));
}

// The learner's fast decisions (critical values; early-stopped Fisher sums in float) agree with the exact
// p-values except within a hair of alpha.
TEST(LawTest, FastDecisionAgreesWithExactPValues) {
  Rng rng(99);
  for (TestKind kind : {TestKind::kWelch, TestKind::kFisher}) {
    LawTest test;
    ASSERT_TRUE(test.configure(kind, 0.05f, 5).ok());
    int agree = 0;
    int checked = 0;
    for (int trial = 0; trial < 3000; ++trial) {
      Stats r;
      Stats rest;
      const int nr = 5 + static_cast<int>(rng.below(60));
      const int nrest = 5 + static_cast<int>(rng.below(200));
      const int shift = static_cast<int>(rng.below(400));
      for (int i = 0; i < nr; ++i) {
        const auto v = static_cast<std::int16_t>(static_cast<int>(rng.below(1000)) + shift);
        r.add(v, v > 600);
      }
      for (int i = 0; i < nrest; ++i) {
        const auto v = static_cast<std::int16_t>(rng.below(1000));
        rest.add(v, v > 600);
      }
      std::uint32_t units = 0;
      const bool fast = test.beats(r, rest, units);
      const double p = test.p_value(r, rest);
      if (std::fabs(p - 0.05) < 0.002) continue;  // too close to call at float precision / interpolation
      ++checked;
      agree += fast == (p <= 0.05) ? 1 : 0;
      EXPECT_EQ(fast, p <= 0.05) << "p=" << p << " nr=" << nr << " nrest=" << nrest;
    }
    EXPECT_EQ(agree, checked);
    EXPECT_GT(checked, 2500);
  }
}

}  // namespace
}  // namespace vertebra::core
