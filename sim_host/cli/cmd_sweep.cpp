// vertebra sweep: grid search over the robot's gait parameters; writes sweep.csv and best.json, and records a run
// of the best gait (log.csv, summary.json, trajectory.bin) in the same directory.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "sim_host/body_plan.hpp"
#include "sim_host/cli/app.hpp"
#include "sim_host/cli/gait_flags.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/gait_runner.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/run_dir.hpp"
#include "sim_host/run_progress.hpp"
#include "sim_host/recorder.hpp"
#include "sim_host/sweep.hpp"

namespace vertebra::sim::cli {
namespace {

struct SweepCommand {
  RobotFlags robot;
  RunFlags run;
  GaitFlags gait;
  double warmup = 2.0;
  bool continuous = false;
  bool quiet = false;
  bool progress = false;
};

void run_sweep_command(const SweepCommand& cmd) {
  const LoadedConfig loaded = load_robot(cmd.robot);
  const SweepGrid grid = make_grid(cmd.gait, loaded.robot.kind);
  if (cmd.warmup >= cmd.run.seconds) throw CommandError("--warmup must be shorter than --seconds");
  prepare_out(cmd.run);
  // Written in OUT/.incomplete-run/ and moved into OUT at the end: a failed run leaves none of its files.
  auto staged = StagedRun::begin(cmd.run.out);
  if (!staged) throw CommandError(staged.error().message);

  SweepOptions options;
  options.limp = limp_joints(cmd.gait, neuron_count(loaded.robot));
  options.seconds = cmd.run.seconds;
  options.warmup = cmd.warmup;
  options.seed = cmd.run.seed;
  options.continuous = cmd.continuous;
  double best = -1e9;
  std::size_t best_index = 0;
  std::optional<ProgressReport> progress;
  if (cmd.progress) progress.emplace(stderr);
  const auto wall_start = std::chrono::steady_clock::now();
  if (progress) {
    // Every point: how far the sweep is, this gait's 10 s net progress and score, the best score so far.
    options.progress = [&](std::size_t i, std::size_t n, const Gait&, const GaitRunResult& r) {
      if (r.measured_speed_mps > best) {
        best = r.measured_speed_mps;
        best_index = i;
      }
      ProgressSnapshot s;
      s.done = static_cast<double>(i + 1) / static_cast<double>(n);
      s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      s.position = "gait " + std::to_string(i + 1) + " of " + std::to_string(n);
      s.net_mps = r.running_net_mps;
      char note[96];
      std::snprintf(note, sizeof note, "score %.4f m/s, best %.4f m/s (gait %zu)", r.measured_speed_mps, best,
                    best_index + 1);
      s.note = note;
      progress->update(s, true);
    };
  } else if (!cmd.quiet) {
    options.progress = [&best](std::size_t i, std::size_t n, const Gait& gait, const GaitRunResult& r) {
      if (r.measured_speed_mps > best) {
        best = r.measured_speed_mps;
        std::printf("[%zu/%zu] best so far %.4f m/s: %s\n", i + 1, n, best, describe(gait).c_str());
        std::fflush(stdout);
      }
    };
  }
  const std::size_t count = grid.points().size();
  std::printf("sweep: %s, %s friction, %zu %s gaits of %.1f s (score after %.1f s)\n", loaded.robot.name().c_str(),
              std::string(to_string(loaded.robot.friction.model)).c_str(), count,
              std::string(to_string(grid.kind)).c_str(), options.seconds, options.warmup);
  auto result = run_sweep(loaded.robot, grid, options);
  if (progress) progress->finish();
  if (!result) throw CommandError(result.error().message);

  // Record the best gait's run, so the directory holds the files every run leaves.
  auto plant = Plant::create(loaded.robot, options.seed);
  if (!plant) throw CommandError(plant.error().message);
  if (auto written = write_sweep(staged->dir(), loaded.robot, *result, options, plant->body_length()); !written) {
    throw CommandError(written.error().message);
  }
  auto recorder = RunRecorder::open(staged->dir(), *plant);
  if (!recorder) throw CommandError(recorder.error().message);
  const Gait& gait = result->points[result->best].gait;
  GaitRunOptions run;
  run.seconds = options.seconds;
  run.warmup = options.warmup;
  run.continuous = options.continuous;
  run.recorder = recorder->get();
  run.limp = options.limp;
  const GaitRunResult replay = run_gait(*plant, gait, run);
  auto& extra = (*recorder)->summary();
  extra["gait"] = std::string(to_string(gait.kind));
  for (int j : options.limp) extra["limp_joints"].push_back(j + 1);
  const auto params = gait_parameters(gait.kind);
  for (std::size_t i = 0; i < params.size(); ++i) extra["gait_parameters"][std::string(params[i].name)] = gait.values[i];
  extra["warmup_s"] = options.warmup;
  extra["speed_after_warmup_mps"] = replay.measured_speed_mps;
  if (auto done = (*recorder)->finish(); !done) throw CommandError(done.error().message);
  if (auto committed = staged->commit(); !committed) throw CommandError(committed.error().message);

  const double speed = result->points[result->best].speed_mps;
  std::printf("best: %.4f m/s (%.3f body lengths/s): %s\n", speed, speed / plant->body_length(),
              describe(gait).c_str());
  std::printf("%zu gaits, %.0f s simulated in %.1f s (%.0fx real time)\n", result->points.size(),
              result->simulated_seconds, result->wall_seconds,
              result->wall_seconds > 0 ? result->simulated_seconds / result->wall_seconds : 0.0);
  std::printf("wrote %s/sweep.csv, best.json and the best gait's log.csv, summary.json, trajectory.bin\n",
              cmd.run.out.c_str());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto state = std::make_shared<SweepCommand>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Grid search over the robot's gait parameters: the best speed is the reference for learned gaits");
  add_robot_flags(*cmd, state->robot);
  add_gait_flags(*cmd, state->gait, true);
  add_run_flags(*cmd, state->run, 12.0, "Simulated seconds per grid point");
  cmd->add_option("--warmup", state->warmup, "Seconds at the start of each point left out of its score")
      ->check(cli_checks::finite_non_negative())
      ->capture_default_str();
  cmd->add_flag("--continuous", state->continuous,
                "Update the targets every physics step (default: once per control period, as a controller does)");
  cmd->add_flag("--quiet", state->quiet, "Print only the result");
  cmd->add_flag("--progress", state->progress,
                "On stderr after every point: percentage done, time left, its 10 s net progress and score, the best "
                "score so far (a bar on a terminal, a line each otherwise; replaces the best-so-far lines)");
  cmd->callback([state] { run_sweep_command(*state); });
}

}  // namespace vertebra::sim::cli
