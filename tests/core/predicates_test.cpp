// Predicate semantics (P, X, Y, absent inputs) and the one-pass update of a rule and its sub-rules.
#include <gtest/gtest.h>

#include "firmware/core/premise.hpp"
#include "firmware/core/rule.hpp"
#include "helpers.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;

Sample<Cap> sample(std::uint8_t neuron, std::uint8_t x1, std::uint8_t x2, std::uint8_t y, std::int16_t r = 0) {
  Sample<Cap> s;
  s.neuron = neuron;
  s.levels[0] = x1;
  s.levels[1] = x2;
  s.output = y;
  s.reward = r;
  return s;
}

TEST(Predicates, LengthCountsEveryPredicateIncludingY) {
  Premise<Cap> p;
  p.output = 2;
  EXPECT_EQ(p.length(), 1u);
  p.levels[0] = 1;
  EXPECT_EQ(p.length(), 2u);
  p.neuron = 0;
  EXPECT_EQ(p.length(), 3u);
  EXPECT_TRUE(p.specific());
}

TEST(Predicates, CommonRuleCoversEveryNeuron) {
  Premise<Cap> p;
  p.levels[0] = 1;
  p.output = 2;
  EXPECT_TRUE(p.covers(sample(0, 1, kAbsent, 2)));
  EXPECT_TRUE(p.covers(sample(3, 1, 0, 2)));
  EXPECT_FALSE(p.covers(sample(3, 0, 0, 2)));  // X false
  EXPECT_FALSE(p.covers(sample(3, 1, 0, 1)));  // Y false
}

TEST(Predicates, PRestrictsToOneNeuron) {
  Premise<Cap> p;
  p.neuron = 2;
  p.output = 0;
  EXPECT_TRUE(p.covers(sample(2, 4, kAbsent, 0)));
  EXPECT_FALSE(p.covers(sample(1, 4, kAbsent, 0)));
}

TEST(Predicates, AnAbsentInputNeverSatisfiesAnX) {
  // x2 exists only for some neurons: (x2=l) is false for a sample whose x2 is absent, for every l.
  for (std::uint8_t l = 0; l < 8; ++l) {
    Premise<Cap> p;
    p.levels[1] = l;
    p.output = 0;
    EXPECT_FALSE(p.covers(sample(1, 0, kAbsent, 0))) << int{l};
    EXPECT_TRUE(p.covers(sample(0, 0, l, 0)));
  }
}

TEST(Predicates, OneUpdateFeedsTheRuleAndExactlyTheRightSubRules) {
  // R = (i=1) & (x1=3) & (y=2); sub-rules in order: without P, without x1.
  Premise<Cap> p;
  p.neuron = 0;
  p.levels[0] = 3;
  p.output = 2;
  RuleEntry<Cap> e = RuleEntry<Cap>::from_premise(p);
  ASSERT_EQ(e.removable(), 2);
  auto apply = [&e](const Sample<Cap>& s) { e.apply<+1>(Window<Cap>::to_slot(s), false); };
  apply(sample(0, 3, kAbsent, 2, 10));  // all match: R, both subs
  apply(sample(1, 3, kAbsent, 2, 20));  // P fails: only the sub without P
  apply(sample(0, 1, kAbsent, 2, 40));  // x1 fails: only the sub without x1
  apply(sample(1, 1, kAbsent, 2, 80));  // two fail: nothing
  apply(sample(0, 3, kAbsent, 1, 160)); // Y fails: nothing (Y is in every sub-rule)
  EXPECT_EQ(e.own.n, 1);
  EXPECT_EQ(e.own.sum, 10);
  EXPECT_EQ(e.sub[0].n, 2);
  EXPECT_EQ(e.sub[0].sum, 30);
  EXPECT_EQ(e.sub[1].n, 2);
  EXPECT_EQ(e.sub[1].sum, 50);
  e.apply<-1>(Window<Cap>::to_slot(sample(1, 3, kAbsent, 2, 20)), false);
  EXPECT_EQ(e.sub[0].n, 1);
  EXPECT_EQ(e.sub[0].sum, 10);
}

TEST(Predicates, PremiseRoundTripsThroughTheStoredForm) {
  Premise<Cap> p;
  p.neuron = 5;
  p.levels[2] = 7;
  p.output = 3;
  EXPECT_EQ(RuleEntry<Cap>::from_premise(p).premise(), p);
  EXPECT_EQ(RuleEntry<Cap>::from_premise(p).length(), 3);
}

}  // namespace
}  // namespace vertebra::core
