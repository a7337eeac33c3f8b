// Capacity exhaustion: a full rule table keeps its base rules, replaces its weakest law by a better one,
// refuses a weaker one, and counts both.
#include <gtest/gtest.h>

#include <memory>

#include "firmware/core/learner.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

// Room for the two roots and one law.
using Tight = Capacity<2, 2, 4, 4, 3, 256, 4, 4>;

TEST(Capacity, FullTableKeepsTheBetterLawAndCountsBothOutcomes) {
  // One neuron, x1 in {0,1,2}, two outputs. y=0 pays 200 / 400 / -300 for x1 = 0 / 1 / 2, y=1 pays 0.
  // Laws: (y=0) (a root), A = (x1=0)&(y=0) at ~200 and B = (x1=1)&(y=0) at ~400; only one of A, B fits.
  auto learner = std::make_unique<Learner<Tight>>();
  LearnerParams p;
  p.window = 256;
  ASSERT_TRUE(learner->configure(test::uniform_network<Tight>(1, 2, {3}), p, 0).ok());
  Rng noise(1);
  for (int round = 0; round < 40; ++round) {
    for (std::uint8_t x1 = 0; x1 < 3; ++x1) {
      for (std::uint8_t y = 0; y < 2; ++y) {
        Sample<Tight> s;
        s.levels[0] = x1;
        s.output = y;
        const int pay = y == 1 ? 0 : (x1 == 0 ? 200 : (x1 == 1 ? 400 : -300));
        s.reward = static_cast<std::int16_t>(pay + static_cast<int>(noise.below(41)) - 20);
        learner->add_sample(s);
      }
    }
  }
  for (int i = 0; i < 2000 && !learner->converged(); ++i) {
    learner->learn_slice();
    ASSERT_LE(learner->rule_count(), Tight::kRules);
  }
  ASSERT_TRUE(learner->converged());
  ASSERT_EQ(learner->rule_count(), 3u);
  Premise<Tight> root0;
  root0.output = 0;
  Premise<Tight> root1;
  root1.output = 1;
  Premise<Tight> b;
  b.levels[0] = 1;
  b.output = 0;
  Premise<Tight> a = b;
  a.levels[0] = 0;
  EXPECT_NE(learner->find(root0), kNoRule);
  EXPECT_NE(learner->find(root1), kNoRule);
  EXPECT_TRUE(test::has_law(*learner, b));
  EXPECT_EQ(learner->find(a), kNoRule);
  EXPECT_GE(learner->counters().table_full_evictions, 1u);   // B replaced A
  EXPECT_GE(learner->counters().table_full_rejections, 1u);  // A, tried again, lost to B
}

TEST(Capacity, BaseRulesSurviveAFullTable) {
  // d0 = 3: the 2 roots and the 10 rules of length 2 are base rules; one slot is left for the two XOR laws
  // of length 3 (see search_test.cpp), so one of them is refused, and no base rule is ever evicted.
  using Cap = Capacity<2, 2, 4, 4, 13, 256, 4, 4>;
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.window = 256;
  p.d0 = 3;
  p.d_max = 3;
  ASSERT_TRUE(learner->configure(test::uniform_network<Cap>(1, 2, {2, 2}), p, 0).ok());
  Rng noise(2);
  for (int round = 0; round < 32; ++round) {
    for (std::uint8_t x1 = 0; x1 < 2; ++x1) {
      for (std::uint8_t x2 = 0; x2 < 2; ++x2) {
        for (std::uint8_t y = 0; y < 2; ++y) {
          Sample<Cap> s;
          s.levels[0] = x1;
          s.levels[1] = x2;
          s.output = y;
          const int pay = y == 1 ? 500 : (x1 == x2 ? 1000 : 0);
          s.reward = static_cast<std::int16_t>(pay + static_cast<int>(noise.below(101)) - 50);
          learner->add_sample(s);
        }
      }
    }
  }
  for (int i = 0; i < 5000 && !learner->converged(); ++i) learner->learn_slice();
  ASSERT_TRUE(learner->converged());
  ASSERT_EQ(learner->rule_count(), 13u);
  std::size_t base = 0;
  std::size_t length3 = 0;
  for (std::size_t i = 0; i < learner->rule_count(); ++i) {
    base += learner->rule(i).base ? 1u : 0u;
    length3 += learner->rule(i).length == 3 && learner->rule(i).law ? 1u : 0u;
  }
  EXPECT_EQ(base, 12u);
  EXPECT_EQ(length3, 1u);
  EXPECT_GE(learner->counters().table_full_rejections, 1u);
}

}  // namespace
}  // namespace vertebra::core
