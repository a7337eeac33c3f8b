// Instructions per control cycle of the learner on the Cortex-M4: a 6-neuron robot, a full
// 1,024-sample window, each cycle = add 6 samples, one learning slice, 6 decisions. Run under
// `qemu-system-arm ... -icount shift=0`, where the emulated clock advances 1 ns per instruction, so the board's
// 25 MHz tick counter counts 40 instructions per tick (the figures below are exact to +/-40 per reading).
// tools/target-cycle-count builds and runs it.
//
// Command line (QEMU -append), words in any order:
//   cycles=N        cycles measured after the window first fills (default 3000)
//   learner=module  the learner of one module (neuron 1's rules only), as on the MCU (default)
//   learner=robot   one learner keeping every neuron's rules (the host's in-process form)
//   test=welch|fisher   the law test (default: the core's default)
//   expect-icount   exit 1 unless the calibration loop shows -icount shift=0 is in effect
//   profile=N       sample the program counter every ~440 instructions during measured cycle N (SysTick) and
//                   print the samples ("pc 0x..."); tools/target-cycle-count --profile maps them to functions.
//                   The run is deterministic, so the worst cycle of one run is the same cycle in the next.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "firmware/boards/mps2_an386/board.hpp"
#include "firmware/boards/mps2_an386/console.hpp"
#include "firmware/boards/mps2_an386/semihosting.hpp"
#include "firmware/boards/mps2_an386/synthetic/control_loop.hpp"
#include "firmware/boards/mps2_an386/synthetic/synthetic_robot.hpp"
#include "firmware/boards/mps2_an386/tick_counter.hpp"
#include "firmware/core/config_error.hpp"
#include "firmware/core/learner.hpp"

namespace {

namespace board = vertebra::board;
namespace console = vertebra::board::console;
namespace core = vertebra::core;
namespace synthetic = vertebra::board::synthetic;
using board::TickCounter;

constexpr std::uint32_t kBudget = 150'000;
constexpr std::uint64_t kSeed = 7u;

core::Learner<synthetic::Cap> learner;

// SysTick program-counter sampling (profile=N).
constexpr std::uint32_t kMaxProfileSamples = 1024;
std::uint32_t profile_samples[kMaxProfileSamples];
std::uint32_t profile_count = 0;
std::uint32_t profile_dropped = 0;

volatile std::uint32_t& systick(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u + offset);
}

void start_profiling() {
  // Reload 10 at the 25 MHz processor clock: an interrupt every 11 ticks = 440 instructions under -icount.
  systick(0x4u) = 10u;
  systick(0x8u) = 0u;
  systick(0x0u) = 0x7u;  // enable, interrupt, processor clock
}

void stop_profiling() { systick(0x0u) = 0u; }

}  // namespace

extern "C" void vertebra_profile_sample(const std::uint32_t* frame) {
  if (profile_count < kMaxProfileSamples) {
    profile_samples[profile_count++] = frame[6];  // stacked PC
  } else {
    ++profile_dropped;
  }
}

// Overrides the board's weak SysTick handler. Thread code runs on the main stack, so the frame is at MSP.
extern "C" __attribute__((naked)) void SysTick_Handler() noexcept {
  __asm__ volatile(
      "mrs r0, msp\n"
      "b vertebra_profile_sample\n");
}

namespace {

struct Options {
  std::uint32_t cycles = 3000;
  bool robot_learner = false;
  bool fisher = false;
  bool welch = false;
  bool expect_icount = false;
  std::uint32_t profile_cycle = 0;  // 0 = no profiling
};

Options parse_options() {
  Options options;
  static char line[256];
  if (!board::semihosting::command_line(line, sizeof line)) {
    return options;
  }
  char* word = std::strchr(line, ' ');  // skip the image path
  while (word != nullptr) {
    ++word;
    if (std::strncmp(word, "cycles=", 7) == 0) {
      options.cycles = static_cast<std::uint32_t>(std::strtoul(word + 7, nullptr, 10));
    } else if (std::strncmp(word, "learner=robot", 13) == 0) {
      options.robot_learner = true;
    } else if (std::strncmp(word, "test=fisher", 11) == 0) {
      options.fisher = true;
    } else if (std::strncmp(word, "test=welch", 10) == 0) {
      options.welch = true;
    } else if (std::strncmp(word, "profile=", 8) == 0) {
      options.profile_cycle = static_cast<std::uint32_t>(std::strtoul(word + 8, nullptr, 10));
    } else if (std::strncmp(word, "expect-icount", 13) == 0) {
      options.expect_icount = true;
    }
    word = std::strchr(word, ' ');
  }
  return options;
}

// A loop of exactly 2 * iterations + 1 instructions (mov, then subs/bne pairs), to check the tick-to-instruction
// factor: under -icount shift=0 it must read iterations * 2 / 40 ticks.
std::uint32_t calibration_ticks(std::uint32_t iterations) {
  const std::uint32_t start = TickCounter::now();
  __asm__ volatile(
      "mov r0, %0\n"
      "1:\n"
      "subs r0, r0, #1\n"
      "bne 1b\n"
      :
      : "r"(iterations)
      : "r0", "cc");
  return TickCounter::now() - start;
}

struct Figure {
  std::uint64_t sum = 0;
  std::uint32_t worst = 0;
  std::uint32_t worst_cycle = 0;

  void add(std::uint32_t ticks, std::uint32_t cycle) {
    sum += ticks;
    if (ticks > worst) {
      worst = ticks;
      worst_cycle = cycle;
    }
  }
};

void write_figure(const char* what, const Figure& figure, std::uint32_t cycles) {
  constexpr std::uint32_t k = TickCounter::kInstructionsPerTickAtIcount0;
  console::write(what);
  console::write(": mean ");
  console::write_unsigned(figure.sum * k / (cycles == 0u ? 1u : cycles));
  console::write(", worst ");
  console::write_unsigned(static_cast<std::uint64_t>(figure.worst) * k);
  console::write(" (cycle ");
  console::write_unsigned(figure.worst_cycle);
  console::write(")\n");
}

}  // namespace

int main() {
  const Options options = parse_options();

  constexpr std::uint32_t kCalibrationIterations = 200'000;
  const std::uint32_t ticks = calibration_ticks(kCalibrationIterations);
  const std::uint64_t counted = static_cast<std::uint64_t>(ticks) * TickCounter::kInstructionsPerTickAtIcount0;
  const std::uint64_t expected = 2u * kCalibrationIterations;
  const bool icount = counted + 200u >= expected && counted <= expected + 200u;
  console::write("calibration: a loop of ");
  console::write_unsigned(expected);
  console::write(" instructions counted as ");
  console::write_unsigned(counted);
  console::write(icount ? " (-icount shift=0 in effect: ticks x 40 = instructions)\n"
                        : " (NOT under -icount shift=0: the figures below are not instruction counts)\n");
  if (options.expect_icount && !icount) {
    return 1;
  }

  core::LearnerParams params = synthetic::learner_params();
  if (options.fisher) {
    params.test = core::TestKind::kFisher;
  } else if (options.welch) {
    params.test = core::TestKind::kWelch;
  }
  const std::uint8_t own = options.robot_learner ? core::kAllNeurons : std::uint8_t{0};
  const core::ConfigStatus status = learner.configure(synthetic::kRobotConfig, params, own);
  if (!status.ok()) {
    console::write("cycle count: configuration refused: ");
    console::write(core::describe(status.error));
    console::write("\n");
    return 1;
  }
  synthetic::SyntheticRobot robot(kSeed);
  synthetic::ControlLoop loop(learner, robot, kSeed + 1u, own, synthetic::Deciders::kAllNeurons);

  // Fill the window first: the figures are for a full window.
  std::uint32_t warmup = 0;
  while (learner.window_size() < learner.window_capacity()) {
    loop.run_cycle(nullptr);
    ++warmup;
  }
  Figure total;
  Figure add;
  Figure learn;
  Figure decide;
  Figure units;
  std::uint32_t worst_ticks_per_100_units = 0;
  for (std::uint32_t cycle = 1; cycle <= options.cycles; ++cycle) {
    synthetic::CycleTicks t;
    if (cycle == options.profile_cycle) {
      start_profiling();
    }
    loop.run_cycle(&t);
    if (cycle == options.profile_cycle) {
      stop_profiling();
    }
    total.add(t.total, cycle);
    add.add(t.add, cycle);
    learn.add(t.learn, cycle);
    decide.add(t.decide, cycle);
    units.add(t.learn_units, cycle);
    if (t.learn_units != 0u) {
      const std::uint32_t per_100 = t.learn * 100u / t.learn_units;
      worst_ticks_per_100_units = per_100 > worst_ticks_per_100_units ? per_100 : worst_ticks_per_100_units;
    }
  }

  console::write("cycle count: learner=");
  console::write(options.robot_learner ? "robot" : "module");
  console::write(" test=");
  console::write(params.test == core::TestKind::kFisher ? "fisher" : "welch");
  console::write(" neurons=6 window=");
  console::write_unsigned(learner.window_size());
  console::write("/");
  console::write_unsigned(learner.window_capacity());
  console::write(" slice_budget=");
  console::write_unsigned(params.slice_budget);
  console::write(" warmup=");
  console::write_unsigned(warmup);
  console::write(" cycles=");
  console::write_unsigned(options.cycles);
  console::write(" rules=");
  console::write_unsigned(learner.rule_count());
  console::write("\n");
  write_figure("instructions per cycle", total, options.cycles);
  write_figure("  add 6 samples", add, options.cycles);
  write_figure("  learning slice", learn, options.cycles);
  write_figure("  6 decisions, quantizing, plant", decide, options.cycles);
  console::write("  learning slice work units: mean ");
  console::write_unsigned(units.sum / (options.cycles == 0u ? 1u : options.cycles));
  console::write(", worst ");
  console::write_unsigned(units.worst);
  console::write(" (cycle ");
  console::write_unsigned(units.worst_cycle);
  console::write("); instructions per unit: mean ");
  console::write_unsigned(units.sum == 0u ? 0u : learn.sum * TickCounter::kInstructionsPerTickAtIcount0 / units.sum);
  console::write(", worst slice ");
  console::write_unsigned(worst_ticks_per_100_units * TickCounter::kInstructionsPerTickAtIcount0 / 100u);
  console::write("\n");
  const std::uint64_t worst = static_cast<std::uint64_t>(total.worst) * TickCounter::kInstructionsPerTickAtIcount0;
  console::write("budget ");
  console::write_unsigned(kBudget);
  console::write(worst <= kBudget ? ": worst case within budget\n" : ": worst case OVER budget\n");
  console::write("stack used ");
  console::write_unsigned(board::stack_high_water_bytes());
  console::write(" of ");
  console::write_unsigned(board::stack_reserve_bytes());
  console::write(" bytes; samples rejected ");
  console::write_unsigned(loop.rejected_samples());
  console::write("\n");
  if (options.profile_cycle != 0u) {
    console::write("profile of cycle ");
    console::write_unsigned(options.profile_cycle);
    console::write(": ");
    console::write_unsigned(profile_count);
    console::write(" samples (");
    console::write_unsigned(profile_dropped);
    console::write(" dropped)\n");
    for (std::uint32_t i = 0; i < profile_count; ++i) {
      console::write("pc ");
      console::write_hex(profile_samples[i]);
      console::write("\n");
    }
  }
  return loop.rejected_samples() == 0u ? 0 : 1;
}
