// vertebra learn: the robot learns to move. The simulator and one module node per joint (snake) or module
// (multiped) run in one process over the in-process CAN bus, deterministic from --seed.
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/learning/learn_runner.hpp"
#include "sim_host/learning/profile_config.hpp"

namespace vertebra::sim::cli {
namespace {

struct LearnCommand {
  RobotFlags robot;
  RunFlags run;
  bool no_trajectory = false;
  bool progress = false;
  std::vector<std::string> kills;
};

learning::ModuleKill parse_kill(const std::string& text) {
  // MODULE@SECONDS
  const auto at = text.find('@');
  learning::ModuleKill k;
  try {
    if (at == std::string::npos) throw std::invalid_argument("no @");
    std::size_t used = 0;
    k.module = std::stoi(text.substr(0, at), &used);
    if (used != at) throw std::invalid_argument("module");
    const std::string t = text.substr(at + 1);
    k.time_s = std::stod(t, &used);
    if (used != t.size() || k.time_s < 0.0 || k.module < 1) throw std::invalid_argument("time");
  } catch (const std::exception&) {
    throw CommandError("--kill: '" + text + "' is not MODULE@SECONDS (e.g. 3@120)");
  }
  return k;
}

void print_summary(const nlohmann::json& s, double wall) {
  const double seconds = s.value("seconds", 0.0);
  std::printf("%s learned for %.0f s simulated (%.1f s wall, %.0fx real time)\n",
              s.value("robot", std::string("robot")).c_str(), seconds, wall, wall > 0 ? seconds / wall : 0.0);
  std::printf("  final speed (last %.0f s): %.4f m/s = %.3f body lengths/s\n", s.value("final_speed_window_s", 0.0),
              s.value("final_speed_mps", 0.0), s.value("final_speed_body_lengths_per_s", 0.0));
  if (s.contains("reference_speed_mps") && s["reference_speed_mps"].is_number()) {
    std::printf("  best scripted gait (sweep): %.4f m/s -> learned gait at %.0f%% of it\n",
                s["reference_speed_mps"].get<double>(), 100.0 * s.value("fraction_of_reference", 0.0));
  }
  if (s["time_to_80pct_s"].is_number()) {
    std::printf("  time to 80%% of final speed: %.1f s\n", s["time_to_80pct_s"].get<double>());
  }
  std::printf("  laws: %.1f common per module, %d specific in all; random outputs in the last 60 s: %.1f%%\n",
              s.value("common_rules", 0.0), s.value("specific_rules", 0), 100.0 * s.value("random_share_last_60s", 0.0));
}

void run_learn_command(const LearnCommand& cmd) {
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = learning::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  learning::LearnOptions options;
  options.seconds = cmd.run.seconds;
  options.seed = cmd.run.seed;
  options.out = cmd.run.out;
  options.trajectory = !cmd.no_trajectory;
  options.progress = cmd.progress;
  for (const std::string& k : cmd.kills) options.kills.push_back(parse_kill(k));
  const auto start = std::chrono::steady_clock::now();
  auto summary = learning::run_learn(loaded, *profile, options);
  if (!summary) throw CommandError(summary.error().message);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_summary(*summary, wall);
  std::printf("wrote %s/{log.csv,learning.csv,summary.json%s,rules/}\n", cmd.run.out.c_str(),
              cmd.no_trajectory ? "" : ",trajectory.bin");
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto state = std::make_shared<LearnCommand>();
  CLI::App* cmd = app.add_subcommand("learn", "The robot learns to move: simulator and module nodes in one process");
  add_robot_flags(*cmd, state->robot);
  add_run_flags(*cmd, state->run, 300.0, "Simulated seconds of learning");
  cmd->add_flag("--no-trajectory", state->no_trajectory, "Do not write trajectory.bin");
  cmd->add_flag("--progress", state->progress, "Print a progress line every 10 simulated seconds");
  cmd->add_option("--kill", state->kills, "Stop a module's node at a simulated time, MODULE@SECONDS (repeatable)");
  cmd->callback([state] { run_learn_command(*state); });
}

}  // namespace vertebra::sim::cli
