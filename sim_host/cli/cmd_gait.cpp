// vertebra gait: runs a scripted reference gait and records the run (log.csv, summary.json, trajectory.bin).
#include <cstdio>
#include <memory>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/gait_flags.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/gait_runner.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/run_dir.hpp"
#include "sim_host/recorder.hpp"

namespace vertebra::sim::cli {
namespace {

struct GaitCommand {
  RobotFlags robot;
  RunFlags run;
  GaitFlags gait;
  double warmup = 0.0;
  bool continuous = false;
  int levels = 0;
  double frame_rate = 30.0;
  bool no_trajectory = false;
  MissionFlags mission;
};

void run_gait_command(const GaitCommand& cmd) {
  const LoadedConfig loaded = load_robot(cmd.robot);
  const Gait gait = make_gait(cmd.gait, loaded.robot.kind);
  if (cmd.warmup >= cmd.run.seconds) throw CommandError("--warmup must be shorter than --seconds");
  const Mission mission = mission_from_flags(cmd.mission, loaded.robot.kind);
  prepare_out(cmd.run);
  // Written in OUT/.incomplete-run/ and moved into OUT at the end: a failed run leaves none of its files.
  auto staged = StagedRun::begin(cmd.run.out);
  if (!staged) throw CommandError(staged.error().message);

  auto plant = Plant::create(loaded.robot, cmd.run.seed);
  if (!plant) throw CommandError(plant.error().message);
  plant->set_mission(mission);
  RecorderOptions options;
  options.frame_rate = cmd.frame_rate;
  options.trajectory = !cmd.no_trajectory;
  auto recorder = RunRecorder::open(staged->dir(), *plant, options);
  if (!recorder) throw CommandError(recorder.error().message);
  recorder.value()->summary()["command_line"] = command_line();

  GaitRunOptions run;
  run.seconds = cmd.run.seconds;
  run.warmup = cmd.warmup;
  run.continuous = cmd.continuous;
  run.levels = cmd.levels;
  run.recorder = recorder->get();
  run.limp = limp_joints(cmd.gait, plant->joint_count());
  const GaitRunResult result = run_gait(*plant, gait, run);

  auto& extra = (*recorder)->summary();
  extra["gait"] = std::string(to_string(gait.kind));
  if (!run.limp.empty()) {
    for (int j : run.limp) extra["limp_joints"].push_back(j + 1);
  }
  const auto params = gait_parameters(gait.kind);
  for (std::size_t i = 0; i < params.size(); ++i) extra["gait_parameters"][std::string(params[i].name)] = gait.values[i];
  extra["continuous_targets"] = cmd.continuous;
  extra["levels"] = cmd.levels;
  extra["warmup_s"] = cmd.warmup;
  extra["speed_after_warmup_mps"] = result.measured_speed_mps;
  if (auto done = (*recorder)->finish(); !done) throw CommandError(done.error().message);
  if (auto committed = staged->commit(); !committed) throw CommandError(committed.error().message);

  std::printf("%s, %s friction, %s\n", loaded.robot.name().c_str(),
              std::string(to_string(loaded.robot.friction.model)).c_str(), describe(gait).c_str());
  std::printf("%.1f s simulated in %.2f s (%.0fx real time): distance %.3f m, speed %.4f m/s (%.3f body lengths/s)",
              result.seconds, result.wall_seconds, result.wall_seconds > 0 ? result.seconds / result.wall_seconds : 0.0,
              result.distance_m, result.speed_mps, result.speed_mps / plant->body_length());
  if (cmd.warmup > 0.0) std::printf(", %.4f m/s after %.1f s", result.measured_speed_mps, cmd.warmup);
  std::printf("\nwrote %s/log.csv, summary.json%s\n", cmd.run.out.c_str(), cmd.no_trajectory ? "" : ", trajectory.bin");
}

}  // namespace

void add_gait_command(CLI::App& app) {
  auto state = std::make_shared<GaitCommand>();
  CLI::App* cmd = app.add_subcommand("gait", "Run a scripted reference gait (serpenoid or metachronal) and record it");
  add_robot_flags(*cmd, state->robot);
  add_gait_flags(*cmd, state->gait, false);
  add_run_flags(*cmd, state->run, 20.0, "Simulated seconds");
  add_mission_flags(*cmd, state->mission);
  cmd->add_option("--warmup", state->warmup, "Seconds at the start left out of speed_after_warmup_mps")
      ->check(cli_checks::finite_non_negative())
      ->capture_default_str();
  cmd->add_flag("--continuous", state->continuous,
                "Update the targets every physics step (default: once per control period, as a controller does)");
  cmd->add_option("--levels", state->levels,
                  "Round every target to this many levels in [-amplitude, amplitude], as a quantized controller "
                  "output would be (0: off)")
      ->check(cli_checks::finite_range(0, 1000))
      ->check(CLI::Validator([](const std::string& text) { return text == "1" ? "one level cannot hold a wave" : ""; },
                             "0 OR 2..1000"))
      ->capture_default_str();
  cmd->add_option("--frame-rate", state->frame_rate, "Trajectory frames per simulated second")
      ->check(cli_checks::finite_range(0.1, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--no-trajectory", state->no_trajectory, "Do not write trajectory.bin");
  cmd->callback([state] { run_gait_command(*state); });
}

}  // namespace vertebra::sim::cli
