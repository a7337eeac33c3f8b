// One control cycle of a 6-neuron robot with a full 1,024-sample window: add the 6 samples of the previous
// cycle, run one learning slice, take 6 decisions. The robot is a seeded synthetic snake-like world: x1 (5
// levels) is the previous output of the neuron's predecessor (the head's own), x2 (8 levels) a head-only input,
// 5 outputs; the reward pays outputs that continue a wave (y = x1 + 1 mod 5) and one head-specific pattern, plus
// noise. Warm-up (untimed) fills the window and lets the table grow to its working size.
//
// Module: the learner of neuron 1, as on a module MCU, deciding 6 times for its own neuron.
// Robot:  one learner for all neurons (every rule kept), deciding once for each neuron.
// Full:   the robot learner with d0 = 3 and alpha = 0.5, so that the 160-rule table is full (the 100 rules of
//         length <= 2 are brute-force base rules, and half the refinements pass as laws): the dearest add_sample.
// Counters: slice work units, add_sample work units, rules in the table, bytes of the learner.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <memory>

#include "firmware/core/capacity.hpp"
#include "firmware/core/learner.hpp"

namespace {

using namespace vertebra::core;
using Cap = ModuleCapacity;

constexpr std::uint8_t kNeurons = 6;
constexpr std::uint8_t kX1 = 5;
constexpr std::uint8_t kX2 = 8;
constexpr std::uint8_t kOutputs = 5;

NetworkConfig<Cap> robot() {
  NetworkConfig<Cap> net;
  net.neurons = kNeurons;
  for (std::uint8_t j = 0; j < kNeurons; ++j) {
    net.neuron[j].outputs = kOutputs;
    net.neuron[j].inputs[0] = Quantizer<Cap::kLevels>::uniform(0.0f, kX1, kX1);
    if (j == 0) net.neuron[j].inputs[1] = Quantizer<Cap::kLevels>::uniform(-1.0f, 1.0f, kX2);
  }
  return net;
}

class World {
 public:
  explicit World(std::uint64_t seed) : rng_(seed) { previous_.fill(0); }

  // The samples of one cycle: outputs from the learner's decisions (the caller's), rewards from the world.
  std::array<Sample<Cap>, kNeurons> cycle(const std::array<std::uint8_t, kNeurons>& outputs) {
    std::array<Sample<Cap>, kNeurons> samples;
    int wave = 0;
    for (std::uint8_t j = 0; j < kNeurons; ++j) {
      Sample<Cap>& s = samples[j];
      s.neuron = j;
      s.levels[0] = previous_[j == 0 ? 0 : j - 1];
      if (j == 0) s.levels[1] = static_cast<std::uint8_t>(rng_.below(kX2));
      s.output = outputs[j];
      wave += s.output == (s.levels[0] + 1) % kOutputs ? 1 : 0;
    }
    int reward = 200 * wave + static_cast<int>(rng_.below(801)) - 400;
    if (samples[0].levels[1] == 3 && samples[0].output == 1) reward += 300;
    for (auto& s : samples) s.reward = static_cast<std::int16_t>(reward);
    for (std::uint8_t j = 0; j < kNeurons; ++j) previous_[j] = outputs[j];
    return samples;
  }

  Levels<Cap> levels_of(std::uint8_t j) {
    Levels<Cap> levels = absent_levels<Cap>();
    levels[0] = previous_[j == 0 ? 0 : j - 1];
    if (j == 0) levels[1] = static_cast<std::uint8_t>(rng_.below(kX2));
    return levels;
  }

  Rng& rng() { return rng_; }

 private:
  Rng rng_;
  std::array<std::uint8_t, kNeurons> previous_{};
};

void run_cycles(benchmark::State& state, std::uint8_t own, bool full = false) {
  auto learner = std::make_unique<Learner<Cap>>();
  LearnerParams params;
  params.test = state.range(0) == 0 ? TestKind::kWelch : TestKind::kFisher;
  if (full) {
    params.d0 = 3;
    params.alpha = 0.5f;
  }
  if (!learner->configure(robot(), params, own).ok()) {
    state.SkipWithError("configure failed");
    return;
  }
  World world(42);
  Rng decisions(7);
  std::array<std::uint8_t, kNeurons> outputs{};
  auto one_cycle = [&]() {
    for (const Sample<Cap>& s : world.cycle(outputs)) learner->add_sample(s);
    learner->learn_slice();
    for (std::uint8_t j = 0; j < kNeurons; ++j) {
      const std::uint8_t neuron = own == kAllNeurons ? j : own;
      const Decision<Cap> d = learner->decide(neuron, world.levels_of(neuron), decisions);
      if (own == kAllNeurons || j == 0) outputs[neuron] = d.output;
      if (own != kAllNeurons && neuron != j) outputs[j] = static_cast<std::uint8_t>(world.rng().below(kOutputs));
    }
  };
  for (int i = 0; i < 3000; ++i) one_cycle();  // warm-up: full window, working-size table
  const Counters before = learner->counters();
  for (auto _ : state) {
    one_cycle();
    benchmark::ClobberMemory();
  }
  const Counters& after = learner->counters();
  const auto cycles = static_cast<double>(state.iterations());
  state.counters["slice_units"] = static_cast<double>(after.units - before.units) / cycles;
  state.counters["sample_units"] = static_cast<double>(after.sample_units - before.sample_units) / cycles;
  state.counters["rules"] = static_cast<double>(learner->rule_count());
  state.counters["learner_bytes"] = static_cast<double>(sizeof(Learner<Cap>));
}

void BM_ModuleCycle(benchmark::State& state) { run_cycles(state, 0); }
void BM_RobotCycle(benchmark::State& state) { run_cycles(state, kAllNeurons); }
void BM_FullTableCycle(benchmark::State& state) { run_cycles(state, kAllNeurons, true); }

BENCHMARK(BM_ModuleCycle)->Arg(0)->Arg(1)->ArgName("fisher")->Unit(benchmark::kNanosecond);
BENCHMARK(BM_RobotCycle)->Arg(0)->Arg(1)->ArgName("fisher")->Unit(benchmark::kNanosecond);
BENCHMARK(BM_FullTableCycle)->Arg(0)->Arg(1)->ArgName("fisher")->Unit(benchmark::kNanosecond);

}  // namespace
