// The learner end to end on the target: the planted-rule scenario (whose report the host reference reproduces,
// see target.learner.planted_rules_match_host), determinism, the decision procedure and capacity exhaustion.
#include <cstdint>

#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/rng.hpp"
#include "tests/target/harness/target_test.hpp"
#include "tests/target/scenarios/planted_scenario.hpp"

namespace {

namespace core = vertebra::core;
namespace scenario = vertebra::scenario;

void write_console(const char* text) { vertebra::board::console::write(text); }
void write_nothing(const char*) {}

core::Learner<scenario::PlantedCap> planted;

using TinyCap = core::Capacity<4, 2, 4, 4, 10, 128, 3, 2>;
core::Learner<TinyCap> tiny;

core::NetworkConfig<TinyCap> tiny_network() {
  core::NetworkConfig<TinyCap> net;
  net.neurons = 4;
  net.reward_scale = 1.0f;
  for (std::uint8_t j = 0; j < 4; ++j) {
    net.neuron[j].outputs = 4;
    net.neuron[j].inputs[0] = core::Quantizer<4>::uniform(0.0f, 4.0f, 4);
    net.neuron[j].inputs[1] = core::Quantizer<4>::uniform(0.0f, 4.0f, 4);
  }
  return net;
}

// TinyCap's premises are at most 3 long, so the default d_max of 4 would be refused.
core::LearnerParams tiny_params() {
  core::LearnerParams params;
  params.window = 128;
  params.d0 = 2;
  params.d_max = 3;
  return params;
}

void run_planted_case(core::TestKind test) {
  scenario::PlantedOutcome outcome;
  VREQUIRE(scenario::run_planted(planted, test, outcome));
  scenario::report(planted, test, outcome, write_console);
  VCHECK_EQ(scenario::check_outcome(planted, outcome, write_console), 0);
}

}  // namespace

VTEST(Planted, WelchFindsThePlantedRules) { run_planted_case(core::TestKind::kWelch); }

VTEST(Planted, FisherFindsThePlantedRules) { run_planted_case(core::TestKind::kFisher); }

VTEST(Planted, SameSeedSameRules) {
  scenario::PlantedOutcome outcome;
  VREQUIRE(scenario::run_planted(planted, core::TestKind::kWelch, outcome));
  const std::uint32_t first = scenario::dump_table(planted, write_nothing);
  VREQUIRE(scenario::run_planted(planted, core::TestKind::kWelch, outcome));
  VCHECK_EQ(scenario::dump_table(planted, write_nothing), first);
}

VTEST(Decision, RandomWhenNoRuleApplies) {
  core::LearnerParams params = tiny_params();
  params.exploration = 0.0f;
  VREQUIRE(tiny.configure(tiny_network(), params, core::kAllNeurons).ok());
  core::Rng rng(5u);
  bool seen[4] = {};
  core::Levels<TinyCap> levels = {1, 2};
  for (int i = 0; i < 200; ++i) {
    const core::Decision<TinyCap> d = tiny.decide(static_cast<std::uint8_t>(i % 4), levels, rng);
    VREQUIRE(d.valid);
    VCHECK(d.random);
    VCHECK(!d.explored);
    VCHECK_EQ(d.rule, core::kNoRule);
    VREQUIRE(d.output < 4u);
    seen[d.output] = true;
  }
  VCHECK(seen[0] && seen[1] && seen[2] && seen[3]);  // uniform over the alphabet
  VCHECK_EQ(tiny.counters().decisions_no_rule, 200u);
  VCHECK(!tiny.decide(4, levels, rng).valid);  // no such neuron
  static core::Learner<TinyCap> unconfigured;
  VCHECK(!unconfigured.decide(0, levels, rng).valid);
}

VTEST(Decision, ExplorationRate) {
  core::LearnerParams params = tiny_params();
  params.exploration = 1.0f;
  VREQUIRE(tiny.configure(tiny_network(), params, core::kAllNeurons).ok());
  core::Rng rng(6u);
  const core::Levels<TinyCap> levels = {0, 0};
  for (int i = 0; i < 50; ++i) VCHECK(tiny.decide(0, levels, rng).explored);
  params.exploration = 0.25f;
  VREQUIRE(tiny.configure(tiny_network(), params, core::kAllNeurons).ok());
  std::uint32_t explored = 0;
  for (int i = 0; i < 4000; ++i) explored += tiny.decide(1, levels, rng).explored ? 1u : 0u;
  VCHECK_GT(explored, 900u);   // 1000 expected; +/-100 is over 5 standard deviations
  VCHECK_LT(explored, 1100u);
}

VTEST(Decision, TakesTheLawWithTheHighestEstimate) {
  core::LearnerParams params = tiny_params();
  params.exploration = 0.0f;
  VREQUIRE(tiny.configure(tiny_network(), params, core::kAllNeurons).ok());
  // Output 2 is good everywhere (+300), output 3 is best when x1 = 1 (+900); noise is deterministic.
  core::Rng rng(8u);
  for (int i = 0; i < 1500; ++i) {
    core::Sample<TinyCap> s;
    s.neuron = static_cast<std::uint8_t>(rng.below(4));
    s.levels = {static_cast<std::uint8_t>(rng.below(4)), static_cast<std::uint8_t>(rng.below(4))};
    s.output = static_cast<std::uint8_t>(rng.below(4));
    const int bonus = s.output == 2 ? 300 : (s.output == 3 && s.levels[0] == 1 ? 900 : 0);
    s.reward = static_cast<std::int16_t>(bonus + static_cast<int>(rng.below(201)) - 100);
    VREQUIRE(tiny.add_sample(s) == core::SampleStatus::kOk);
    tiny.learn_slice();
  }
  core::Rng decide_rng(9u);
  const core::Decision<TinyCap> on_x1_1 = tiny.decide(0, {1, 0}, decide_rng);
  VCHECK(!on_x1_1.random);
  VCHECK_EQ(on_x1_1.output, 3u);
  const core::Decision<TinyCap> elsewhere = tiny.decide(2, {3, 0}, decide_rng);
  VCHECK(!elsewhere.random);
  VCHECK_EQ(elsewhere.output, 2u);
  VCHECK(!elsewhere.specific);
}

VTEST(Capacity, FullTableIsHandledAndCounted) {
  core::LearnerParams params = tiny_params();
  params.min_support = 3;
  params.alpha = 0.2f;
  VREQUIRE(tiny.configure(tiny_network(), params, core::kAllNeurons).ok());
  // Many genuine laws: reward grows with y = x1 and with y = x2, differently per neuron.
  core::Rng rng(10u);
  for (int i = 0; i < 4000; ++i) {
    core::Sample<TinyCap> s;
    s.neuron = static_cast<std::uint8_t>(rng.below(4));
    s.levels = {static_cast<std::uint8_t>(rng.below(4)), static_cast<std::uint8_t>(rng.below(4))};
    s.output = static_cast<std::uint8_t>(rng.below(4));
    int r = static_cast<int>(rng.below(101)) - 50;
    if (s.output == s.levels[0]) r += 200 * (s.neuron + 1);
    if (s.output == s.levels[1]) r += 150;
    s.reward = static_cast<std::int16_t>(r);
    VREQUIRE(tiny.add_sample(s) == core::SampleStatus::kOk);
    tiny.learn_slice();
    VREQUIRE(tiny.rule_count() <= 10u);
  }
  VCHECK_EQ(tiny.rule_count(), 10u);
  const core::Counters& c = tiny.counters();
  VCHECK_GT(c.table_full_evictions + c.table_full_rejections, 0u);
  // The statistics of what is stored are still exact.
  for (std::size_t i = 0; i < tiny.rule_count(); ++i) {
    const core::RuleInfo<TinyCap> rule = tiny.rule(i);
    core::Stats brute;
    for (std::size_t k = 0; k < tiny.window_size(); ++k) {
      const core::Sample<TinyCap> s = tiny.window_sample(k);
      if (rule.premise.covers(s)) brute.add(s.reward, tiny.window_high(k));
    }
    VCHECK(brute == rule.stats);
  }
}

VTEST(Capacity, ConfigurationErrors) {
  core::LearnerParams params = tiny_params();
  params.d0 = 3;  // all rules of length <= 2 would have to be stored: far more than 10
  VCHECK(tiny.configure(tiny_network(), params, core::kAllNeurons).error == core::ConfigError::kTableTooSmall);
  VCHECK(!tiny.configured());
  params = tiny_params();
  params.window = 129;
  VCHECK(tiny.configure(tiny_network(), params, core::kAllNeurons).error == core::ConfigError::kBadWindow);
  params = tiny_params();
  VCHECK(tiny.configure(tiny_network(), params, 4).error == core::ConfigError::kBadNeuron);
  core::NetworkConfig<TinyCap> net = tiny_network();
  net.neuron[2].outputs = 5;
  const core::ConfigStatus status = tiny.configure(net, params, core::kAllNeurons);
  VCHECK(status.error == core::ConfigError::kTooManyOutputs);
  VCHECK_EQ(status.neuron, 2u);
  VCHECK(tiny.add_sample(core::Sample<TinyCap>{}) == core::SampleStatus::kNotConfigured);
  VCHECK_EQ(tiny.learn_slice(), 0u);
}
