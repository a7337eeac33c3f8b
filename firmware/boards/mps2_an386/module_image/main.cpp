// The module image: module 1 (neuron index 0) of a synthetic 6-module robot. Its learner keeps the rules that can
// apply to its own neuron, learns them from every module's samples, and decides its own output each cycle; the
// five other modules are scripted. Reports on UART 0, as a module would; ends through semihosting with status 0
// when the run completed cleanly (no rejected sample, stack within its reserve, at least one law learned).
#include <cstdint>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/synthetic/control_loop.hpp"
#include "firmware/boards/mps2_an386/synthetic/synthetic_robot.hpp"
#include "firmware/core/config_error.hpp"
#include "firmware/core/format.hpp"
#include "firmware/core/learner.hpp"

namespace {

namespace board = vertebra::board;
namespace console = vertebra::board::console;
namespace core = vertebra::core;
namespace synthetic = vertebra::board::synthetic;

constexpr std::uint8_t kOwnNeuron = 0;
constexpr std::uint32_t kCycles = 2000;
constexpr std::uint32_t kReportEvery = 500;
constexpr std::uint64_t kSeed = 20240601u;

core::Learner<synthetic::Cap> learner;

void report_laws() {
  char line[96];
  std::uint32_t shown = 0;
  for (std::size_t i = 0; i < learner.rule_count() && shown < 8u; ++i) {
    const core::RuleInfo<synthetic::Cap> rule = learner.rule(i);
    if (!rule.law || rule.length < 2u) {
      continue;
    }
    core::format_rule(rule.premise, rule.stats, learner.reward_scale(), line, sizeof line);
    console::write("  ");
    console::write(line);
    console::write("\n");
    ++shown;
  }
}

std::uint32_t count_laws() {
  std::uint32_t laws = 0;
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    laws += learner.rule(i).law ? 1u : 0u;
  }
  return laws;
}

}  // namespace

int main() {
  console::select(console::Sink::kUart0);
  const core::ConfigStatus status = learner.configure(synthetic::kRobotConfig, synthetic::learner_params(), kOwnNeuron);
  if (!status.ok()) {
    console::write("module image: configuration refused: ");
    console::write(core::describe(status.error));
    console::write("\n");
    return 1;
  }
  synthetic::SyntheticRobot robot(kSeed);
  synthetic::ControlLoop loop(learner, robot, kSeed + 1u, kOwnNeuron, synthetic::Deciders::kOwnNeuron);

  std::uint32_t decisions_before = 0;
  std::uint32_t on_wave_before = 0;
  for (std::uint32_t cycle = 1; cycle <= kCycles; ++cycle) {
    loop.run_cycle(nullptr);
    if (cycle % kReportEvery == 0u) {
      const std::uint32_t decisions = loop.decisions() - decisions_before;
      const std::uint32_t on_wave = loop.decisions_on_wave() - on_wave_before;
      decisions_before = loop.decisions();
      on_wave_before = loop.decisions_on_wave();
      console::write("cycle ");
      console::write_unsigned(cycle);
      console::write(": rules ");
      console::write_unsigned(learner.rule_count());
      console::write(", laws ");
      console::write_unsigned(count_laws());
      console::write(", own decisions on the wave ");
      console::write_unsigned(on_wave);
      console::write("/");
      console::write_unsigned(decisions);
      console::write("\n");
    }
  }
  console::write("laws (up to 8, premise length >= 2):\n");
  report_laws();
  const std::uint32_t laws = count_laws();
  const std::size_t stack_used = board::stack_high_water_bytes();
  console::write("samples rejected ");
  console::write_unsigned(loop.rejected_samples());
  console::write(", stack used ");
  console::write_unsigned(stack_used);
  console::write(" of ");
  console::write_unsigned(board::stack_reserve_bytes());
  console::write(" bytes\n");
  const bool clean = loop.rejected_samples() == 0u && stack_used < board::stack_reserve_bytes() && laws > 0u;
  console::write(clean ? "module image: ok\n" : "module image: FAILED\n");
  return clean ? 0 : 1;
}
