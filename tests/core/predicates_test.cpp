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

// The one predicate truth every rule test uses: no predicate always holds, a level only on itself, and an absent
// input (kAbsent) satisfies no level.
TEST(Predicates, HoldsIsThePredicateTruth) {
  EXPECT_TRUE(holds(kNone, 3));
  EXPECT_TRUE(holds(kNone, kAbsent));
  EXPECT_TRUE(holds(3, 3));
  EXPECT_FALSE(holds(3, 4));
  EXPECT_FALSE(holds(3, kAbsent));
}

// A base rule is shorter than d0, or a root (even with d0 = 1); only a rule of 2 or more predicates is ever too deep.
TEST(Predicates, BaseRulesAndDepth) {
  EXPECT_TRUE(is_base_rule(1, 1));
  EXPECT_FALSE(is_base_rule(2, 1));
  EXPECT_TRUE(is_base_rule(1, 2));
  EXPECT_FALSE(is_base_rule(2, 2));
  EXPECT_TRUE(is_base_rule(2, 3));
  EXPECT_FALSE(exceeds_depth(1, 1));
  EXPECT_TRUE(exceeds_depth(2, 1));
  EXPECT_FALSE(exceeds_depth(4, 4));
  EXPECT_TRUE(exceeds_depth(5, 4));
}

// RuleEntry::applies_to (the decision) agrees with Premise::covers (the brute-force reference) on every sample.
TEST(Predicates, AppliesToAgreesWithCovers) {
  Premise<Cap> p;
  p.neuron = 1;
  p.levels[0] = 2;
  p.output = 1;
  const RuleEntry<Cap> e = RuleEntry<Cap>::from_premise(p);
  for (std::uint8_t j = 0; j < 3; ++j) {
    for (std::uint8_t x1 : {std::uint8_t{0}, std::uint8_t{2}, kAbsent}) {
      for (std::uint8_t y = 0; y < 3; ++y) {
        const Sample<Cap> s = sample(j, x1, 0, y);
        EXPECT_EQ(e.applies_to(j, s.levels, 3) && y == e.output, p.covers(s)) << int{j} << " " << int{x1} << " " << int{y};
      }
    }
  }
  EXPECT_FALSE(e.applies_to(1, sample(1, 2, 0, 1).levels, 1));  // Y outside the neuron's alphabet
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
