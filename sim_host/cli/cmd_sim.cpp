// vertebra sim: the simulator as the plant node on a SocketCAN interface, in lockstep with `vertebra node`
// processes; writes the files `vertebra learn` writes.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/fault_flags.hpp"
#include "sim_host/cli/learn_report.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/hil/sim_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"

namespace vertebra::sim::cli {
namespace {

inline constexpr int kExitInterrupted = 130;

struct SimCommand {
  RobotFlags robot;
  RunFlags run;
  MissionFlags mission;
  std::string iface;
  bool realtime = false;
  double timeout_ms = 1000.0;
  double startup_timeout_s = 10.0;
  bool no_trajectory = false;
  bool progress = false;
  bool save_images = false;
  std::string status_file;
  PlantFaultFlags faults;
};

int run_sim_command(const SimCommand& cmd) {
  hil::StopSignals stop;
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  hil::SimOptions options;
  options.iface = cmd.iface;
  options.seconds = cmd.run.seconds;
  options.seed = cmd.run.seed;
  options.out = cmd.run.out;
  options.trajectory = !cmd.no_trajectory;
  options.realtime = cmd.realtime;
  options.timeout_s = cmd.timeout_ms / 1000.0;
  options.startup_timeout_s = cmd.startup_timeout_s;
  options.progress = cmd.progress;
  options.save_images = cmd.save_images;
  options.mission = mission_from_flags(cmd.mission, loaded.robot.kind);
  options.command_line = command_line();
  prepare_out(cmd.run);
  options.status_file = cmd.status_file;
  {
    const lockstep::FaultOptions f = plant_fault_options(cmd.faults, profile->modules, loaded.robot.control.period);
    options.sticks = f.sticks;
    options.sensor_noise_sd = f.sensor_noise_sd;
  }
  const auto start = std::chrono::steady_clock::now();
  auto summary = hil::run_sim(loaded, *profile, options, stop);
  if (!summary) throw CommandError(summary.error().message);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_learning_summary(*summary, wall);
  std::printf("wrote %s/{log.csv,learning.csv,summary.json%s,rules/}\n", cmd.run.out.c_str(),
              cmd.no_trajectory ? "" : ",trajectory.bin");
  std::fflush(stdout);
  if (summary->value("interrupted", false)) {
    std::fprintf(stderr, "vertebra sim: interrupted; the files cover the cycles run\n");
    return kExitInterrupted;
  }
  if (const auto images = summary->find("images"); images != summary->end() && images->value("save_failures", 0) > 0) {
    std::fprintf(stderr, "vertebra sim: %d learner images NOT saved (summary.json: module_stats[].image.save_error)\n",
                 images->value("save_failures", 0));
    return kExitImagesNotSaved;
  }
  return 0;
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto state = std::make_shared<SimCommand>();
  CLI::App* cmd = app.add_subcommand("sim", "The simulator as the plant node on a SocketCAN interface, lockstep with "
                                            "`vertebra node` processes");
  cmd->add_option("--iface", state->iface, "SocketCAN interface, e.g. vcan0")->required()->type_name("IFACE");
  add_robot_flags(*cmd, state->robot);
  add_run_flags(*cmd, state->run, 20.0, "Simulated seconds of learning");
  add_mission_flags(*cmd, state->mission);
  cmd->add_flag("--realtime", state->realtime, "Pace the cycles at wall-clock speed (to watch the bus with candump)");
  cmd->add_option("--timeout-ms", state->timeout_ms,
                  "Wall time a cycle waits for the modules; a module silent that long is failed and left limp")
      ->check(cli_checks::finite_range(1.0, 600000.0))
      ->capture_default_str()
      ->type_name("MS");
  cmd->add_option("--startup-timeout", state->startup_timeout_s,
                  "Seconds to wait for every module node to answer before the first cycle")
      ->check(cli_checks::finite_range(0.1, 3600.0))
      ->capture_default_str()
      ->type_name("S");
  cmd->add_flag("--no-trajectory", state->no_trajectory, "Do not write trajectory.bin");
  cmd->add_flag("--progress", state->progress,
                "On stderr: percentage done, time left, the 10 s mean of net progress and the rule counts over all "
                "modules (a bar on a terminal, a line every 10 simulated seconds otherwise)");
  cmd->add_flag("--save-images", state->save_images,
                "After the run, ask every module to save its learner image (nodes started with --image)");
  cmd->add_option("--status-file", state->status_file,
                  "Keep the simulator's cycle and state in FILE, one line rewritten as they change (docs/hil.md)")
      ->type_name("FILE");
  add_plant_fault_flags(*cmd, state->faults);
  cmd->callback([state] {
    const int status = run_sim_command(*state);
    if (status != 0) throw ExitStatus{status};
  });
}

}  // namespace vertebra::sim::cli
