// A planted-rule scenario that runs the same way on the host and on the target, so their results can be compared
// text for text (tests/target/CMakeLists.txt: target.learner.planted_rules_match_host).
//
// Six neurons, two inputs of 4 levels (neuron 6 lacks x2), 4 outputs. Every sample gets its own reward:
//   noise uniform in [-300, 300] raw units,
//   +800 when y = x1                                  (planted common rules: (x1=L) & (y=L), for every neuron),
//   +1500 when the neuron is 3 (index 2), x2 = 3, y = 0 (a planted rule specific to neuron 3).
// Per cycle the learner takes the 6 samples of one control cycle, then one learning slice. Freestanding (no heap,
// no I/O): output goes through a caller's `write` function, so the host reference prints with stdio and the
// target image with the board console.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/capacity.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/fnv1a.hpp"
#include "firmware/core/format.hpp"
#include "firmware/core/learner.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/text_sink.hpp"

namespace vertebra::scenario {

using PlantedCap = core::Capacity<6, 2, 4, 4, 256, 1024, 4, 4>;
using Write = void (*)(const char* text);

inline constexpr std::uint8_t kNeurons = 6;
inline constexpr std::uint8_t kLevels = 4;
inline constexpr std::uint8_t kOutputs = 4;
inline constexpr std::uint8_t kSpecificNeuron = 2;  // printed "i=3"
inline constexpr std::uint8_t kSpecificX2 = 3;
inline constexpr std::uint8_t kSpecificOutput = 0;
inline constexpr std::uint8_t kNeuronWithoutX2 = 5;
inline constexpr std::uint32_t kCycles = 1200;
inline constexpr std::uint64_t kSeed = 0x706C616E746564ull;  // "planted"

constexpr core::NetworkConfig<PlantedCap> planted_network() {
  core::NetworkConfig<PlantedCap> net;
  net.neurons = kNeurons;
  net.reward_scale = 1e-4f;
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    net.neuron[j].outputs = kOutputs;
    net.neuron[j].inputs[0] = core::Quantizer<PlantedCap::kLevels>::uniform(0.0f, 4.0f, kLevels);
    if (j != kNeuronWithoutX2) {
      net.neuron[j].inputs[1] = core::Quantizer<PlantedCap::kLevels>::uniform(0.0f, 4.0f, kLevels);
    }
  }
  return net;
}

constexpr core::LearnerParams planted_params(core::TestKind test) {
  core::LearnerParams params;
  params.test = test;
  params.window = 1024;
  params.d0 = 2;
  params.d_max = 4;
  params.slice_budget = 2048;
  params.exploration = 0.0f;  // decisions in check_outcome() must be the greedy ones
  return params;
}

// The planted reward of one sample (noise excluded).
constexpr std::int16_t planted_reward(const core::Sample<PlantedCap>& s) {
  std::int16_t r = 0;
  if (s.levels[0] == s.output) r = static_cast<std::int16_t>(r + 800);
  if (s.neuron == kSpecificNeuron && s.levels[1] == kSpecificX2 && s.output == kSpecificOutput) {
    r = static_cast<std::int16_t>(r + 1500);
  }
  return r;
}

class PlantedStream {
 public:
  explicit PlantedStream(std::uint64_t seed) : rng_(seed) {}

  core::Sample<PlantedCap> next(std::uint8_t neuron) {
    core::Sample<PlantedCap> s;
    s.neuron = neuron;
    s.levels[0] = static_cast<std::uint8_t>(rng_.below(kLevels));
    s.levels[1] = neuron == kNeuronWithoutX2 ? core::kAbsent : static_cast<std::uint8_t>(rng_.below(kLevels));
    s.output = static_cast<std::uint8_t>(rng_.below(kOutputs));
    const auto noise = static_cast<std::int32_t>(rng_.below(601u)) - 300;
    s.reward = static_cast<std::int16_t>(planted_reward(s) + noise);
    return s;
  }

 private:
  core::Rng rng_;
};

// The planted laws, as premises.
inline core::Premise<PlantedCap> common_premise(std::uint8_t level) {
  core::Premise<PlantedCap> p;
  p.levels[0] = level;
  p.output = level;
  return p;
}
inline core::Premise<PlantedCap> specific_premise() {
  core::Premise<PlantedCap> p;
  p.neuron = kSpecificNeuron;
  p.levels[1] = kSpecificX2;
  p.output = kSpecificOutput;
  return p;
}

template <class Cap>
bool has_law(const core::Learner<Cap>& learner, const core::Premise<Cap>& p) {
  const std::uint16_t i = learner.find(p);
  return i != core::kNoRule && learner.rule(i).law;
}

// What a run found, and when: the first cycle at which each planted law was in the table as a law.
struct PlantedOutcome {
  std::uint32_t first_common_cycle[kLevels] = {};  // 0 = never
  std::uint32_t first_specific_cycle = 0;
  std::uint32_t rejected_samples = 0;
};

// Runs the scenario; `learner` must be a static object (it is tens of KiB). Returns false if it could not be
// configured.
inline bool run_planted(core::Learner<PlantedCap>& learner, core::TestKind test, PlantedOutcome& outcome) {
  static constexpr core::NetworkConfig<PlantedCap> kNet = planted_network();
  if (!learner.configure(kNet, planted_params(test), core::kAllNeurons).ok()) return false;
  PlantedStream stream(kSeed);
  outcome = PlantedOutcome{};
  for (std::uint32_t cycle = 1; cycle <= kCycles; ++cycle) {
    for (std::uint8_t j = 0; j < kNeurons; ++j) {
      if (learner.add_sample(stream.next(j)) != core::SampleStatus::kOk) ++outcome.rejected_samples;
    }
    learner.learn_slice();
    for (std::uint8_t level = 0; level < kLevels; ++level) {
      if (outcome.first_common_cycle[level] == 0 && has_law(learner, common_premise(level))) {
        outcome.first_common_cycle[level] = cycle;
      }
    }
    if (outcome.first_specific_cycle == 0 && has_law(learner, specific_premise())) {
      outcome.first_specific_cycle = cycle;
    }
  }
  return true;
}

// Summarises a dump in one number.
using core::Fnv1a;

namespace detail {

// Decimal text into out[size] (core::TextSink: the firmware's own formatting, no printf on the target).
inline void put_unsigned(char* out, std::size_t size, std::uint64_t value) {
  core::TextSink sink(out, size);
  sink.put_unsigned(value);
}

inline void put_signed(char* out, std::size_t size, std::int64_t value) {
  core::TextSink sink(out, size);
  sink.put_signed(value);
}

}  // namespace detail

// The whole rule table in table order: the rule's text, its flags and its exact statistics, one rule a line,
// then the learner's counters. Returns the FNV-1a hash of everything written.
template <class Cap>
std::uint32_t dump_table(const core::Learner<Cap>& learner, Write write) {
  Fnv1a hash;
  auto emit = [&hash, write](const char* text) {
    hash.add(text);
    write(text);
  };
  char number[24];
  auto emit_unsigned = [&](std::uint64_t v) {
    detail::put_unsigned(number, sizeof number, v);
    emit(number);
  };
  auto emit_signed = [&](std::int64_t v) {
    detail::put_signed(number, sizeof number, v);
    emit(number);
  };
  char line[128];
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<Cap> rule = learner.rule(i);
    core::format_rule(rule.premise, rule.stats, learner.reward_scale(), line, sizeof line, {6, true});
    emit_unsigned(i);
    emit(": ");
    emit(line);
    emit(rule.law ? " law" : "");
    emit(rule.base ? " base" : "");
    emit(" sum=");
    emit_signed(rule.stats.sum);
    emit(" sum_sq=");
    emit_signed(rule.stats.sum_sq);
    emit(" high=");
    emit_unsigned(rule.stats.high);
    emit("\n");
  }
  const core::Counters& c = learner.counters();
  emit("counters: added=");
  emit_unsigned(c.samples_added);
  emit(" evicted=");
  emit_unsigned(c.samples_evicted);
  emit(" units=");
  emit_unsigned(c.units);
  emit(" generated=");
  emit_unsigned(c.candidates_generated);
  emit(" evaluated=");
  emit_unsigned(c.candidates_evaluated);
  emit(" accepted=");
  emit_unsigned(c.laws_accepted);
  emit(" dropped=");
  emit_unsigned(c.laws_dropped);
  emit(" cycles=");
  emit_unsigned(c.generator_cycles);
  emit("\n");
  return hash.value();
}

// The scenario's full report for one test kind, between markers the comparison test extracts:
//   === planted <test> begin ===  ...dump...  first-law cycles  === planted <test> end: fnv1a=<hash> ===
inline void report(core::Learner<PlantedCap>& learner, core::TestKind test, const PlantedOutcome& outcome,
                   Write write) {
  const char* name = test == core::TestKind::kFisher ? "fisher" : "welch";
  char number[24];
  write("=== planted ");
  write(name);
  write(" begin ===\n");
  const std::uint32_t hash = dump_table(learner, write);
  write("first law cycles: common");
  for (std::uint32_t cycle : outcome.first_common_cycle) {
    write(" ");
    detail::put_unsigned(number, sizeof number, cycle);
    write(number);
  }
  write(", specific ");
  detail::put_unsigned(number, sizeof number, outcome.first_specific_cycle);
  write(number);
  write("\n=== planted ");
  write(name);
  write(" end: fnv1a=");
  detail::put_unsigned(number, sizeof number, hash);
  write(number);
  write(" ===\n");
}

// The expectations both the host reference and the target suite check. Returns the number of failed ones and
// describes each through `write`. It asks the learner for decisions, which count in its counters: call it after
// report().
inline int check_outcome(core::Learner<PlantedCap>& learner, const PlantedOutcome& outcome, Write write) {
  int failures = 0;
  auto expect = [&failures, write](bool ok, const char* what) {
    if (!ok) {
      write("planted scenario: expectation failed: ");
      write(what);
      write("\n");
      ++failures;
    }
  };
  expect(outcome.rejected_samples == 0, "every sample accepted");
  for (std::uint8_t level = 0; level < kLevels; ++level) {
    expect(has_law(learner, common_premise(level)), "each planted common law (x1=L)&(y=L) is a law at the end");
    expect(outcome.first_common_cycle[level] != 0, "each planted common law was found");
    expect(outcome.first_specific_cycle == 0 || outcome.first_common_cycle[level] < outcome.first_specific_cycle,
           "the common laws are found before the specific one");
  }
  expect(has_law(learner, specific_premise()), "the planted specific law (i=3)&(x2=3)&(y=0) is a law at the end");
  // Decisions follow the planted rules: neuron 3 seeing x2=3 outputs 0 (its specific law predicts more than any
  // common one); every other neuron seeing x1=L outputs L.
  core::Rng rng(kSeed + 1u);
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    for (std::uint8_t level = 0; level < kLevels; ++level) {
      core::Levels<PlantedCap> levels = core::absent_levels<PlantedCap>();
      levels[0] = level;
      levels[1] = j == kNeuronWithoutX2 ? core::kAbsent : kSpecificX2;
      const core::Decision<PlantedCap> d = learner.decide(j, levels, rng);
      const std::uint8_t wanted = j == kSpecificNeuron ? kSpecificOutput : level;
      expect(d.valid && !d.random && d.output == wanted, "greedy decisions follow the planted rules");
      expect(j != kSpecificNeuron || d.specific, "neuron 3 with x2=3 decides by a rule specific to it");
    }
  }
  return failures;
}

}  // namespace vertebra::scenario
