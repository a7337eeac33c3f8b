// Learner bookkeeping: configuration checks, sample validation, exact incremental statistics under inserts,
// evictions and interleaved backfill scans, bounded slices, convergence and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "firmware/core/fnv1a.hpp"
#include "firmware/core/learner.hpp"
#include "helpers.hpp"
#include "tools/rulemine/planted.hpp"

namespace vertebra::core {
namespace {

using Cap = test::TestCap;
using World = mine::PlantedWorld;

TEST(LearnerConfig, RejectsBadParameters) {
  auto learner = std::make_unique<Learner<Cap>>();
  const auto net = World::network<Cap>();
  auto expect = [&](LearnerParams p, ConfigError e, std::uint8_t own = kAllNeurons) {
    EXPECT_EQ(learner->configure(net, p, own).error, e);
    EXPECT_EQ(learner->configured(), e == ConfigError::kOk);
  };
  expect({}, ConfigError::kOk);
  LearnerParams p;
  p.alpha = 0.0f;
  expect(p, ConfigError::kBadAlpha);
  p = {};
  p.alpha = 0.6f;
  expect(p, ConfigError::kBadAlpha);
  p = {};
  p.min_support = 1;
  expect(p, ConfigError::kBadMinSupport);
  p = {};
  p.window = 10;
  p.min_support = 11;
  expect(p, ConfigError::kBadMinSupport);
  p = {};
  p.d0 = 0;
  expect(p, ConfigError::kBadDepth);
  p = {};
  p.d0 = 3;
  p.d_max = 2;
  expect(p, ConfigError::kBadDepth);
  p = {};
  p.d_max = 5;  // Premise capacity is 4: a too-long premise is impossible by construction
  expect(p, ConfigError::kBadDepth);
  p = {};
  p.exploration = 1.5f;
  expect(p, ConfigError::kBadExploration);
  p = {};
  p.slice_budget = 0;
  expect(p, ConfigError::kBadSliceBudget);
  p = {};
  p.window = 1;
  expect(p, ConfigError::kBadWindow);
  p = {};
  p.window = 1025;
  expect(p, ConfigError::kBadWindow);
  p = {};
  p.test = static_cast<TestKind>(7);
  expect(p, ConfigError::kBadTest);
  p = {};
  p.decision = static_cast<DecisionRule>(9);
  expect(p, ConfigError::kBadDecision);
  p = {};
  p.optimism = -0.5f;
  expect(p, ConfigError::kBadOptimism);
  p = {};
  p.optimism = LearnerParams::kMaxOptimism * 2.0f;
  expect(p, ConfigError::kBadOptimism);
  p = {};
  p.first_root = Cap::kOutputs;
  expect(p, ConfigError::kBadFirstRoot);
  p = {};
  p.d_max = 3;
  p.min_decision_inputs = 3;  // a premise of length 3 holds Y and at most 2 inputs
  expect(p, ConfigError::kBadDepth);
  expect({}, ConfigError::kBadNeuron, 4);
  expect({}, ConfigError::kOk, 3);
}

TEST(LearnerConfig, RejectsBadNetworks) {
  auto learner = std::make_unique<Learner<Cap>>();
  auto net = World::network<Cap>();
  net.neurons = 0;
  EXPECT_EQ(learner->configure(net, {}, kAllNeurons).error, ConfigError::kNoNeurons);
  net = World::network<Cap>();
  net.neurons = 9;
  EXPECT_EQ(learner->configure(net, {}, kAllNeurons).error, ConfigError::kTooManyNeurons);
  net = World::network<Cap>();
  net.neuron[2].outputs = 0;
  const ConfigStatus none = learner->configure(net, {}, kAllNeurons);
  EXPECT_EQ(none.error, ConfigError::kNoOutputs);
  EXPECT_EQ(none.neuron, 2);
  net = World::network<Cap>();
  net.neuron[1].outputs = 9;
  EXPECT_EQ(learner->configure(net, {}, kAllNeurons).error, ConfigError::kTooManyOutputs);
  net = World::network<Cap>();
  net.neuron[3].inputs[2] = Quantizer<Cap::kLevels>::uniform(1.0f, 0.0f, 3);
  const ConfigStatus range = learner->configure(net, {}, kAllNeurons);
  EXPECT_EQ(range.error, ConfigError::kBadRange);
  EXPECT_EQ(range.neuron, 3);
  EXPECT_EQ(range.input, 2);
  net = World::network<Cap>();
  net.reward_scale = 0.0f;
  EXPECT_EQ(learner->configure(net, {}, kAllNeurons).error, ConfigError::kBadRewardScale);
}

TEST(LearnerConfig, RefusesATableTooSmallForTheBruteForceRules) {
  using Tiny = Capacity<4, 2, 4, 4, 16, 64, 3, 2>;
  auto learner = std::make_unique<Learner<Tiny>>();
  const auto net = test::uniform_network<Tiny>(2, 4, {4, 4});
  LearnerParams p;
  p.window = 64;
  p.d0 = 2;
  p.d_max = 3;
  EXPECT_TRUE(learner->configure(net, p, kAllNeurons).ok());
  p.d0 = 3;  // all length-2 rules are base: 4 outputs * (2 neurons + 8 levels) + 4 roots > 16
  EXPECT_EQ(learner->configure(net, p, kAllNeurons).error, ConfigError::kTableTooSmall);
}

TEST(Learner, StartsWithTheRootsOnly) {
  auto learner = std::make_unique<Learner<Cap>>();
  ASSERT_TRUE(learner->configure(World::network<Cap>(), {}, 0).ok());
  ASSERT_EQ(learner->rule_count(), World::kOutputs);
  for (std::size_t i = 0; i < learner->rule_count(); ++i) {
    EXPECT_EQ(learner->rule(i).length, 1);
    EXPECT_TRUE(learner->rule(i).base);
    EXPECT_FALSE(learner->rule(i).law);
  }
}

TEST(Learner, RejectsMalformedSamples) {
  auto learner = std::make_unique<Learner<Cap>>();
  Sample<Cap> s;
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kNotConfigured);
  ASSERT_TRUE(learner->configure(World::network<Cap>(), {}, kAllNeurons).ok());
  s.levels[0] = 1;
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kOk);
  s.neuron = 4;
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kBadNeuron);
  s.neuron = 0;
  s.output = 5;
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kBadOutput);
  s.output = 0;
  s.levels[0] = 5;
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kBadLevel);
  s.levels[0] = kAbsent;  // a present input may be unknown (absent): matches no X
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kOk);
  s.neuron = 3;
  s.levels[1] = 0;  // neuron 4 (1-based) has no x2
  EXPECT_EQ(learner->add_sample(s), SampleStatus::kBadLevel);
  EXPECT_EQ(learner->counters().samples_rejected, 4u);
  EXPECT_EQ(learner->counters().samples_added, 2u);
  EXPECT_EQ(learner->window_size(), 2u);
}

// Incremental statistics (table rules and the candidates of a scan in progress) equal a recomputation,
// through many evictions, with scans spanning many inserts (tiny slices) so the window turns over mid-scan.
TEST(Learner, IncrementalStatisticsStayExact) {
  for (std::uint32_t budget : {3u, 40u, 700u}) {
    auto learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.window = 96;
    p.slice_budget = budget;
    p.d0 = 3;
    p.d_max = 4;
    p.test = budget == 40u ? TestKind::kFisher : TestKind::kWelch;
    ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
    World world(budget);
    for (int cycle = 0; cycle < 1500; ++cycle) {
      for (std::uint8_t j = 0; j < World::kNeurons; ++j) ASSERT_EQ(learner->add_sample(world.sample<Cap>(j)), SampleStatus::kOk);
      learner->learn_slice();
      if (cycle % 97 == 0 || cycle > 1490) {
        std::size_t bad = 0;
        ASSERT_TRUE(test::table_is_exact(*learner, &bad))
            << "budget " << budget << " cycle " << cycle << " rule " << bad;
        Stats all;
        for (std::size_t i = 0; i < learner->window_size(); ++i) {
          all.add(learner->window_sample(i).reward, learner->window_high(i));
        }
        ASSERT_EQ(all, learner->window_stats());
      }
    }
    EXPECT_GT(learner->counters().samples_evicted, 5000u);
    EXPECT_GT(learner->counters().candidates_evaluated, 50u);
    EXPECT_GT(learner->rule_count(), World::kOutputs);
  }
}

TEST(Learner, SlicesAreBounded) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.slice_budget = 500;
  p.sample_work_in_budget = false;
  p.d0 = 2;
  ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
  World world(3);
  std::uint32_t worst = 0;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
    const std::uint32_t units = learner->learn_slice();
    worst = units > worst ? units : worst;
    ASSERT_LT(units, p.slice_budget + learner->max_step_units());
  }
  EXPECT_GE(worst, p.slice_budget);
  EXPECT_EQ(learner->counters().slices, 3000u);
}

TEST(Learner, SampleWorkComesOutOfTheSliceBudget) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.slice_budget = 4000;
  p.d0 = 3;  // many base rules: the samples' share is large
  ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
  World world(4);
  std::uint32_t floors = 0;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    const std::uint32_t before = learner->counters().sample_units;
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
    const std::uint32_t samples = learner->counters().sample_units - before;
    const std::uint32_t slice = learner->learn_slice();
    const std::uint32_t allowed = samples + p.slice_budget / 4 >= p.slice_budget ? p.slice_budget / 4
                                                                                : p.slice_budget - samples;
    ASSERT_GE(slice, allowed) << cycle;
    ASSERT_LT(slice, allowed + learner->max_step_units()) << cycle;
    floors += allowed == p.slice_budget / 4 ? 1u : 0u;
  }
  EXPECT_GT(learner->rule_count(), 60u);
  EXPECT_EQ(floors, 0u);  // 4 samples on ~100 rules stay below three quarters of the budget
}

TEST(Learner, ConvergesOnAStaticWindow) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams p;
  p.window = 1024;
  ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
  World world(5);
  for (int i = 0; i < 1024; ++i) learner->add_sample(world.sample<Cap>(static_cast<std::uint8_t>(i % 4)));
  int slices = 0;
  while (!learner->converged() && slices < 5000) {
    learner->learn_slice();
    ++slices;
  }
  EXPECT_TRUE(learner->converged());
  EXPECT_GT(learner->counters().generator_cycles, 1u);
  // Once converged, more slices change nothing.
  const std::size_t rules = learner->rule_count();
  for (int i = 0; i < 200; ++i) learner->learn_slice();
  EXPECT_TRUE(learner->converged());
  EXPECT_EQ(learner->rule_count(), rules);
}

TEST(Learner, SameSeedSameRulesAndDecisions) {
  auto run = [](std::uint64_t seed, std::unique_ptr<Learner<Cap>>& learner, std::uint32_t* trace) {
    learner = std::make_unique<Learner<Cap>>();
    LearnerParams p;
    p.exploration = 0.1f;
    ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
    World world(seed);
    Rng rng(seed ^ 0x5eed);
    Fnv1a hash;
    for (int cycle = 0; cycle < 800; ++cycle) {
      for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
      learner->learn_slice();
      Levels<Cap> levels = absent_levels<Cap>();
      levels[0] = static_cast<std::uint8_t>(cycle % 5);
      const auto d = learner->decide(static_cast<std::uint8_t>(cycle % 4), levels, rng);
      hash.add_le(d.output, 1);
      hash.add_le(d.rule, 2);
      hash.add_le(d.random ? 1u : 0u, 1);
    }
    *trace = hash.value();
  };
  std::unique_ptr<Learner<Cap>> a;
  std::unique_ptr<Learner<Cap>> b;
  std::unique_ptr<Learner<Cap>> c;
  std::uint32_t ta = 0;
  std::uint32_t tb = 0;
  std::uint32_t tc = 0;
  run(11, a, &ta);
  run(11, b, &tb);
  run(12, c, &tc);
  EXPECT_EQ(ta, tb);
  ASSERT_EQ(a->rule_count(), b->rule_count());
  for (std::size_t i = 0; i < a->rule_count(); ++i) {
    EXPECT_EQ(a->rule(i).premise, b->rule(i).premise);
    EXPECT_EQ(a->rule(i).stats, b->rule(i).stats);
    EXPECT_EQ(a->rule(i).law, b->rule(i).law);
  }
  // A different seed gives a different history (the check can fail).
  EXPECT_NE(ta, tc);
}

TEST(Learner, SetParamsKeepsTheWindowAndRules) {
  auto learner = std::make_unique<Learner<Cap>>();
  EXPECT_EQ(learner->set_params({}).error, ConfigError::kNotConfigured);
  LearnerParams p;
  p.window = 1024;
  p.slice_budget = 12000;
  ASSERT_TRUE(learner->configure(World::network<Cap>(), p, kAllNeurons).ok());
  World world(8);
  for (int cycle = 0; cycle < 1000; ++cycle) {
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
    learner->learn_slice();
  }
  std::size_t longest = 0;
  for (std::size_t i = 0; i < learner->rule_count(); ++i) longest = std::max<std::size_t>(longest, learner->rule(i).length);
  ASSERT_GE(longest, 3u);
  const std::size_t window = learner->window_size();

  LearnerParams bad = p;
  bad.window = 512;
  EXPECT_EQ(learner->set_params(bad).error, ConfigError::kBadWindow);
  bad = p;
  bad.alpha = 0.9f;
  EXPECT_EQ(learner->set_params(bad).error, ConfigError::kBadAlpha);
  EXPECT_EQ(learner->params().alpha, p.alpha);  // a refused write changes nothing

  LearnerParams shallow = p;
  shallow.d_max = 2;
  shallow.exploration = 0.5f;
  ASSERT_TRUE(learner->set_params(shallow).ok());
  EXPECT_EQ(learner->params().d_max, 2);
  EXPECT_EQ(learner->window_size(), window);
  for (std::size_t i = 0; i < learner->rule_count(); ++i) EXPECT_LE(learner->rule(i).length, 2);
  for (int cycle = 0; cycle < 300; ++cycle) {
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
    learner->learn_slice();
  }
  for (std::size_t i = 0; i < learner->rule_count(); ++i) EXPECT_LE(learner->rule(i).length, 2);
  EXPECT_TRUE(test::table_is_exact(*learner));
  EXPECT_TRUE(test::has_law(*learner, World::common_rule<Cap>(2)));
}

TEST(Learner, ModuleKeepsOnlyRulesThatCanApplyToItsNeuron) {
  for (std::uint8_t own : {std::uint8_t{0}, std::uint8_t{3}}) {
    auto learner = std::make_unique<Learner<Cap>>();
    ASSERT_TRUE(learner->configure(World::network<Cap>(), {}, own).ok());
    World world(own + 100u);
    for (int cycle = 0; cycle < 1500; ++cycle) {
      for (std::uint8_t j = 0; j < World::kNeurons; ++j) learner->add_sample(world.sample<Cap>(j));
      learner->learn_slice();
    }
    bool saw_specific = false;
    for (std::size_t i = 0; i < learner->rule_count(); ++i) {
      const Premise<Cap> p = learner->rule(i).premise;
      EXPECT_TRUE(p.neuron == kNone || p.neuron == own);
      saw_specific = saw_specific || p.neuron == own;
      if (!World::has_x2(own)) {
        EXPECT_EQ(p.levels[1], kNone);  // this neuron has no x2
      }
    }
    if (own == 0) {
      EXPECT_TRUE(saw_specific);
    }
    EXPECT_TRUE(test::table_is_exact(*learner));
  }
}

// restore_rule(): a learned table rebuilt rule by rule, then its window replayed, is the same table with the
// same statistics; and every refusal has its own status.
TEST(Learner, RestoredRulesAndReplayedSamplesRebuildTheTable) {
  constexpr std::uint8_t own = 0;
  auto learned = std::make_unique<Learner<Cap>>();
  ASSERT_TRUE(learned->configure(World::network<Cap>(), {}, own).ok());
  World world(17);
  for (int cycle = 0; cycle < 800; ++cycle) {
    for (std::uint8_t j = 0; j < World::kNeurons; ++j) learned->add_sample(world.sample<Cap>(j));
    learned->learn_slice();
  }
  ASSERT_GT(learned->rule_count(), learned->outputs(own)) << "the scenario found no rule beyond the roots";

  auto restored = std::make_unique<Learner<Cap>>();
  ASSERT_TRUE(restored->configure(World::network<Cap>(), {}, own).ok());
  for (std::size_t i = 0; i < learned->rule_count(); ++i) {
    const RuleInfo<Cap> r = learned->rule(i);
    ASSERT_EQ(restored->restore_rule(r.premise, r.law), RestoreStatus::kOk) << "rule " << i;
  }
  for (std::size_t i = 0; i < learned->window_size(); ++i) {
    ASSERT_EQ(restored->restore_sample(learned->window_sample(i), learned->window_high(i)), SampleStatus::kOk);
  }
  ASSERT_EQ(restored->rule_count(), learned->rule_count());
  for (std::size_t i = 0; i < learned->rule_count(); ++i) {
    const RuleInfo<Cap> a = learned->rule(i);
    const std::uint16_t at = restored->find(a.premise);
    ASSERT_NE(at, kNoRule) << "rule " << i;
    const RuleInfo<Cap> b = restored->rule(at);
    EXPECT_EQ(a.law, b.law) << "rule " << i;
    EXPECT_EQ(a.base, b.base) << "rule " << i;
    EXPECT_EQ(a.stats, b.stats) << "rule " << i;
  }
  EXPECT_TRUE(test::table_is_exact(*restored));

  // Refusals.
  Premise<Cap> law;
  for (std::size_t i = 0; i < learned->rule_count(); ++i) {
    if (learned->rule(i).law && learned->rule(i).length > 1) law = learned->rule(i).premise;
  }
  ASSERT_GT(law.length(), 1u);
  EXPECT_EQ(restored->restore_rule(law, true), RestoreStatus::kWindowNotEmpty);
  auto fresh = std::make_unique<Learner<Cap>>();
  EXPECT_EQ(fresh->restore_rule(law, true), RestoreStatus::kNotConfigured);
  ASSERT_TRUE(fresh->configure(World::network<Cap>(), {}, own).ok());
  EXPECT_EQ(fresh->restore_rule(law, false), RestoreStatus::kNotALaw);
  ASSERT_EQ(fresh->restore_rule(law, true), RestoreStatus::kOk);
  EXPECT_EQ(fresh->restore_rule(law, true), RestoreStatus::kDuplicate);
  Premise<Cap> root;
  root.output = 1;
  EXPECT_EQ(fresh->restore_rule(root, true), RestoreStatus::kOk);  // a root: sets its law flag
  EXPECT_TRUE(fresh->rule(fresh->find(root)).law);
  Premise<Cap> other_neuron = law;
  other_neuron.neuron = 3;  // a module learner for neuron 0 keeps no rule specific to neuron 3
  EXPECT_EQ(fresh->restore_rule(other_neuron, true), RestoreStatus::kNotApplicable);
  other_neuron.neuron = 200;
  EXPECT_EQ(fresh->restore_rule(other_neuron, true), RestoreStatus::kNotApplicable);
  Premise<Cap> bad_output = law;
  bad_output.output = 7;  // the planted world's neurons have fewer outputs
  EXPECT_EQ(fresh->restore_rule(bad_output, true), RestoreStatus::kNotApplicable);
  Premise<Cap> too_long;
  too_long.neuron = own;
  too_long.levels = {0, 0, kNone, kNone};  // (i=1)&(x1=0)&(x2=0)&(y=0): length 4
  LearnerParams shallow;
  shallow.d_max = 3;
  auto short_learner = std::make_unique<Learner<Cap>>();
  ASSERT_TRUE(short_learner->configure(World::network<Cap>(), shallow, own).ok());
  EXPECT_EQ(short_learner->restore_rule(too_long, true), RestoreStatus::kTooLong);
}

}  // namespace
}  // namespace vertebra::core
