#include "ground_scenario.hpp"

#include "firmware/core/config.hpp"
#include "firmware/core/format.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/rng.hpp"
#include "hal/crc32.hpp"

namespace ground_example {
namespace {

using vertebra::core::Learner;
using vertebra::core::Rng;

constexpr float kRewardScale = 1e-4f;  // raw reward units: 1e-4 m/s, as on the bus

// The speed (raw units) a step makes on a ground, before noise.
std::int16_t mean_reward(Ground ground, std::uint8_t step) {
  static constexpr std::int16_t kTable[kGrounds][3] = {{100, 200, 500},  // grippy: step 2 is best
                                                       {400, 0, 100}};   // slippery: step 0 is best
  return kTable[ground][step];
}

vertebra::core::NetworkConfig<Cap> network() {
  vertebra::core::NetworkConfig<Cap> net;
  net.neurons = 1;
  net.reward_scale = kRewardScale;
  net.neuron[0].outputs = 3;
  // The ground sensor reads 0.0 (grippy) or 1.0 (slippery): two uniform bins over [0, 2).
  net.neuron[0].inputs[0] = vertebra::core::Quantizer<Cap::kLevels>::uniform(0.0f, 2.0f, 2);
  return net;
}

// The deciding rule in the form the module node serves it (firmware/app/module_node.hpp: rule_bytes()); false
// when a field is out of the record's range.
bool record_of(const vertebra::core::Decision<Cap>& d, vertebra::protocol::RuleBytes& bytes) {
  vertebra::protocol::RuleRecord rec;
  rec.neuron = d.premise.specific() ? static_cast<std::uint8_t>(d.premise.neuron + 1) : vertebra::protocol::kRuleCommon;
  rec.output = d.premise.output;
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    rec.inputs[k] = d.premise.levels[k] == vertebra::core::kNone ? vertebra::protocol::kAbsentLevel : d.premise.levels[k];
  }
  rec.estimate = static_cast<std::int16_t>(d.stats.n == 0 ? 0 : d.stats.sum / static_cast<std::int32_t>(d.stats.n));
  rec.support = d.stats.n;
  rec.law = d.law;
  return vertebra::protocol::encode_rule_record(rec, bytes).ok();
}

Learner<Cap> g_learner;  // 20 KiB or so: static, as on a module

}  // namespace

Outcome train_and_ask(std::uint32_t cycles, std::uint64_t seed) {
  Outcome out;
  const vertebra::core::NetworkConfig<Cap> net = network();
  vertebra::core::LearnerParams params;
  params.d_max = 3;          // the capacity's longest premise
  params.exploration = 1.0f; // training: every step at random
  if (!g_learner.configure(net, params, 0).ok()) return out;
  // The neuron's one input, quantized as a module's node does it (its network row's quantizer).
  const auto levels_of = [&net](Ground g) {
    vertebra::core::Levels<Cap> levels = vertebra::core::absent_levels<Cap>();
    levels[0] = net.neuron[0].inputs[0].quantize(static_cast<float>(g));
    return levels;
  };

  Rng rng(seed);
  for (std::uint32_t t = 0; t < cycles; ++t) {
    const auto ground = static_cast<Ground>(rng.below(kGrounds));
    const vertebra::core::Levels<Cap> levels = levels_of(ground);
    const vertebra::core::Decision<Cap> decision = g_learner.decide(0, levels, rng);
    // Noise of +-0.03 m/s on every reward.
    const auto noise = static_cast<std::int16_t>(static_cast<int>(rng.below(601)) - 300);
    vertebra::core::Sample<Cap> sample;
    sample.neuron = 0;
    sample.output = decision.output;
    sample.reward = static_cast<std::int16_t>(mean_reward(ground, decision.output) + noise);
    sample.levels = levels;
    g_learner.add_sample(sample);
    g_learner.learn_slice();
  }

  params.exploration = 0.0f;  // asking: the best law only
  if (!g_learner.set_params(params).ok()) return out;
  out.configured = true;
  out.rules = g_learner.rule_count();
  for (std::uint8_t g = 0; g < kGrounds; ++g) {
    Answer& a = out.on[g];
    a.decision = g_learner.decide(0, levels_of(static_cast<Ground>(g)), rng);
    a.recorded = record_of(a.decision, a.record);
    a.record_crc = vertebra::hal::crc32(a.record.data(), a.record.size());
  }
  return out;
}

std::size_t describe(const Answer& answer, char* buffer, std::size_t size) {
  return vertebra::core::format_rule(answer.decision.premise, answer.decision.stats, kRewardScale, buffer, size);
}

}  // namespace ground_example
