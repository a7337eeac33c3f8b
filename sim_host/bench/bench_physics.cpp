// Physics alone: real-time factor of snake6 and multiped6 walking their default reference gait (no recording),
// one thread. Arguments: robot (0 snake6, 1 multiped6), physics step in 0.1 ms, solver iterations. Counters:
// rtf (simulated s per CPU s of this thread: the figure for one core, unaffected by other processes sharing the
// machine), rtf_wall (simulated s per wall s) and speed_mps (the gait's speed after a 2 s warm-up, to show what a
// step change does to the gait).
//   build/sim-release/sim_host/bench_sim_physics --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <string>

#include "sim_host/gait_runner.hpp"
#include "sim_host/plant.hpp"

namespace {

using namespace vertebra::sim;

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void physics(benchmark::State& state) {
  const bool snake = state.range(0) == 0;
  const std::string path = std::string(VERTEBRA_SOURCE_DIR) + (snake ? "/configs/snake6.toml" : "/configs/multiped6.toml");
  auto loaded = load_robot_config(path);
  if (!loaded) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  RobotConfig config = loaded->robot;
  config.world.step = static_cast<double>(state.range(1)) * 1e-4;
  config.world.solver_iterations = static_cast<int>(state.range(2));
  // The control period must stay a whole number of steps: 0.1 s is one for every step measured here.
  config.control.period = 0.1;
  const Gait gait = Gait::defaults(gait_for(config.kind));
  double simulated = 0.0;
  double wall = 0.0;
  double cpu = 0.0;
  double speed = 0.0;
  for (auto _ : state) {
    auto plant = Plant::create(config, 1);
    GaitRunOptions options;
    options.seconds = 20.0;
    options.warmup = 2.0;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    const GaitRunResult result = run_gait(*plant, gait, options);
    cpu += thread_cpu_seconds() - cpu_start;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += result.seconds;
    speed = result.measured_speed_mps;
  }
  state.counters["rtf"] = simulated / cpu;
  state.counters["rtf_wall"] = simulated / wall;
  state.counters["speed_mps"] = speed;
}

void arguments(benchmark::internal::Benchmark* b) {
  for (int robot : {0, 1}) {
    for (int step : {20, 40, 50, 100}) {
      for (int iterations : {10, 20}) b->Args({robot, step, iterations});
    }
  }
}

}  // namespace

BENCHMARK(physics)->Apply(arguments)->Unit(benchmark::kMillisecond)->Iterations(2)->ArgNames({"robot", "step_e4", "iters"});

BENCHMARK_MAIN();
