// The SPI search: brute force below d0, laws only from d0 to d_max; the planted-rule order (common before
// specific); the spurious-law rate on null data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "firmware/core/capacity.hpp"
#include "firmware/core/learner.hpp"
#include "helpers.hpp"
#include "tools/rulemine/planted.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;
using World = mine::PlantedWorld;

// One neuron, two binary inputs, two outputs. y=0 pays 1000 when x1 == x2 and 0 otherwise; y=1 pays 500.
// No rule of length 1 or 2 is a law (each covers half high, half low), but (x1=a)&(x2=a)&(y=0) is one.
void feed_xor(Learner<Cap>& learner, Rng& rng, int rounds) {
  for (int round = 0; round < rounds; ++round) {
    for (std::uint8_t x1 = 0; x1 < 2; ++x1) {
      for (std::uint8_t x2 = 0; x2 < 2; ++x2) {
        for (std::uint8_t y = 0; y < 2; ++y) {
          Sample<Cap> s;
          s.neuron = 0;
          s.levels[0] = x1;
          s.levels[1] = x2;
          s.output = y;
          const int base = y == 1 ? 500 : (x1 == x2 ? 1000 : 0);
          s.reward = static_cast<std::int16_t>(base + static_cast<int>(rng.below(101)) - 50);
          ASSERT_EQ(learner.add_sample(s), SampleStatus::kOk);
        }
      }
    }
  }
}

Premise<Cap> xor_rule(std::uint8_t a) {
  Premise<Cap> p;
  p.levels[0] = a;
  p.levels[1] = a;
  p.output = 0;
  return p;
}

void run_to_convergence(Learner<Cap>& learner, int max_slices = 20000) {
  for (int i = 0; i < max_slices && !learner.converged(); ++i) learner.learn_slice();
  ASSERT_TRUE(learner.converged());
}

TEST(Search, BelowD0EveryRefinementIsTriedAboveOnlyLaws) {
  const auto net = test::uniform_network<Cap>(1, 2, {2, 2});
  for (std::uint8_t d0 : {std::uint8_t{2}, std::uint8_t{3}}) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.d0 = d0;
    p.d_max = 3;
    ASSERT_TRUE(learner->configure(net, p, kAllNeurons).ok());
    Rng rng(7);
    feed_xor(*learner, rng, 128);
    run_to_convergence(*learner);
    std::size_t length2_base = 0;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      const RuleInfo<Cap> r = learner->rule(i);
      if (r.length == 2 && r.base) ++length2_base;
      EXPECT_LE(r.length, 3);
    }
    if (d0 == 2) {
      // Length-2 rules are not laws, so the length-3 laws are never reached.
      EXPECT_FALSE(test::has_law(*learner, xor_rule(0)));
      EXPECT_FALSE(test::has_law(*learner, xor_rule(1)));
      EXPECT_EQ(length2_base, 0u);
    } else {
      // d0 = 3: every length-2 rule is kept and refined, and both XOR laws are found.
      EXPECT_TRUE(test::has_law(*learner, xor_rule(0)));
      EXPECT_TRUE(test::has_law(*learner, xor_rule(1)));
      EXPECT_EQ(length2_base, 2u * (1u + 2u + 2u));  // 2 outputs * (P + 2 levels of x1 + 2 levels of x2)
    }
  }
}

TEST(Search, NothingLongerThanDmax) {
  for (std::uint8_t d_max : {std::uint8_t{1}, std::uint8_t{2}, std::uint8_t{3}}) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.d0 = 1;
    p.d_max = d_max;
    ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
    World world(21);
    std::size_t longest = 0;
    for (int cycle = 0; cycle < 2000; ++cycle) {
      for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
      learner->learn_slice();
      for (std::size_t i = 0; i < learner->rule_count(); ++i) {
        longest = std::max<std::size_t>(longest, learner->rule(i).length);
      }
    }
    EXPECT_LE(longest, d_max);
    if (d_max > 1) {
      EXPECT_EQ(longest, d_max);  // the planted rules of length 2 and 3 are reachable
    }
  }
}

// Online, as on a module: each cycle brings one sample per neuron, then one slice. Records the first cycle at
// which each planted rule is a law in the table of the head's learner (ModuleCapacity, default parameters).
struct Discovery {
  int first_common = -1;  // first of the five common rules
  int last_common = -1;   // all five common rules found
  int specific = -1;
};

Discovery discover(std::uint64_t seed, int max_cycles, TestKind test = TestKind::kWelch) {
  auto learner = std::make_unique<Learner<ModuleCapacity>>();
  LearnerParams params;
  params.test = test;
  EXPECT_TRUE(learner->configure(World::network<ModuleCapacity>(), params, World::kSpecificNeuron).ok());
  World world(seed);
  Discovery d;
  std::array<int, World::kX1Levels> common{};
  common.fill(-1);
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<ModuleCapacity>(j));
    learner->learn_slice();
    for (std::uint8_t a = 0; a < World::kX1Levels; ++a) {
      if (common[a] < 0 && test::has_law(*learner, World::common_rule<ModuleCapacity>(a))) common[a] = cycle;
    }
    if (d.specific < 0 && test::has_law(*learner, World::specific_rule<ModuleCapacity>())) d.specific = cycle;
    if (d.specific >= 0 && *std::min_element(common.begin(), common.end()) >= 0) break;
  }
  d.first_common = *std::min_element(common.begin(), common.end());
  d.last_common = *std::max_element(common.begin(), common.end());
  if (d.first_common < 0) d.first_common = *std::max_element(common.begin(), common.end());
  return d;
}

class PlantedOrder : public ::testing::TestWithParam<TestKind> {};

TEST_P(PlantedOrder, CommonRulesBeforeTheSpecificOne) {
  const TestKind test = GetParam();
  int before = 0;
  std::vector<int> last_common;
  std::vector<int> specific;
  constexpr int kSeeds = 8;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Discovery d = discover(seed, 3000, test);
    std::printf("%s seed %d: common rules first at cycle %d, all by %d; specific rule at %d\n",
                test == TestKind::kWelch ? "welch" : "fisher", static_cast<int>(seed), d.first_common,
                d.last_common, d.specific);
    ASSERT_GE(d.first_common, 0) << seed;
    ASSERT_GE(d.last_common, 0) << seed;
    ASSERT_GE(d.specific, 0) << seed;
    EXPECT_LT(d.first_common, d.specific) << seed;
    before += d.last_common < d.specific ? 1 : 0;
    last_common.push_back(d.last_common);
    specific.push_back(d.specific);
  }
  std::sort(last_common.begin(), last_common.end());
  std::sort(specific.begin(), specific.end());
  std::printf("all common rules before the specific one in %d of %d seeds; medians %d vs %d cycles\n", before,
              kSeeds, last_common[kSeeds / 2], specific[kSeeds / 2]);
  EXPECT_GE(before, kSeeds * 3 / 4);
  EXPECT_LT(last_common[kSeeds / 2], specific[kSeeds / 2]);
}

INSTANTIATE_TEST_SUITE_P(Search, PlantedOrder, ::testing::Values(TestKind::kWelch, TestKind::kFisher),
                         [](const ::testing::TestParamInfo<TestKind>& kind) {
                           return kind.param == TestKind::kWelch ? std::string("Welch") : std::string("Fisher");
                         });

// On null data (reward independent of every attribute) every law is spurious. With d_max = 2 every rule of
// length 1 and 2 is tested; the share that passes is the per-rule false-positive rate, which the one-sided
// tests at alpha = 0.05 keep near or below alpha (a length-2 rule must beat its sub-rule and is tested once).
double null_rate(TestKind kind, std::uint64_t seeds, double* any_law_share) {
  std::uint32_t laws = 0;
  std::uint32_t tested = 0;
  std::uint32_t runs_with_law = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.d0 = 2;
    p.d_max = 2;
    p.test = kind;
    if (kind == TestKind::kFisher) {
      p.fixed_threshold = true;  // the null reward is centred on 0
      p.threshold = 0;
    }
    EXPECT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
    World world(seed * 7919u, true);
    for (int i = 0; i < 1024; ++i) learner->add_sample(world.sample<Cap>(static_cast<std::uint8_t>(i % 4)));
    run_to_convergence(*learner);
    // Rules of length <= 2: 5 roots + 5 outputs * (4 P + 5 x1 levels + 4 x2 levels).
    tested += 5u + 5u * (4u + 5u + 4u);
    std::uint32_t here = 0;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) here += learner->rule(i).law ? 1u : 0u;
    laws += here;
    runs_with_law += here > 0 ? 1u : 0u;
  }
  *any_law_share = static_cast<double>(runs_with_law) / static_cast<double>(seeds);
  return static_cast<double>(laws) / static_cast<double>(tested);
}

TEST(Search, SpuriousLawRateOnNullDataStaysNearAlpha) {
  constexpr std::uint64_t kSeeds = 30;
  for (TestKind kind : {TestKind::kWelch, TestKind::kFisher}) {
    double any = 0.0;
    const double rate = null_rate(kind, kSeeds, &any);
    std::printf("%s: spurious laws per tested rule %.4f over %d seeds (runs with any law: %.2f)\n",
                kind == TestKind::kWelch ? "welch" : "fisher", rate, static_cast<int>(kSeeds), any);
    // 30 seeds x 70 rules: the rate's standard error at 0.05 is about 0.005; 0.06 is alpha plus two of them.
    EXPECT_LT(rate, 0.06);
    EXPECT_GT(rate, 0.0);  // the tests do fire at about their level: they are not vacuous
  }
}

}  // namespace
}  // namespace vertebra::core
