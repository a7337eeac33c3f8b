// vertebra baseline: a baseline controller (SPSA over a CPG, an evolution strategy, per-module Q-learning) in the
// learner's plant, with its mission, control period, seed and budget (sim_host/baselines/runner.hpp,
// docs/comparison.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim_host/baselines/runner.hpp"
#include "sim_host/baselines/settings.hpp"
#include "sim_host/cli/app.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/run_dir.hpp"

namespace vertebra::sim::cli {
namespace {

struct BaselineCommand {
  RobotFlags robot;
  RunFlags run;
  MissionFlags mission;
  std::string method;
  std::vector<std::string> settings;
  bool progress = false;
};

void run_baseline_command(const BaselineCommand& cmd) {
  auto method = baselines::parse_method(cmd.method);
  if (!method) throw CommandError("--method: " + method.error().message);
  baselines::BaselineSettings settings;
  settings.method = *method;
  for (const std::string& s : cmd.settings) {
    if (auto applied = baselines::apply_setting(settings, s); !applied) throw CommandError(applied.error().message);
  }
  const LoadedConfig loaded = load_robot(cmd.robot);
  // The profile gives Q-learning the neurons' inputs and outputs, and every method the module count.
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  baselines::BaselineOptions options;
  options.seconds = cmd.run.seconds;
  options.seed = cmd.run.seed;
  options.out = cmd.run.out;
  options.mission = mission_from_flags(cmd.mission, loaded.robot.kind);
  options.command_line = command_line();
  options.progress = cmd.progress;
  options.before_writing = [&cmd]() -> Result<void> { return prepare_run_dir(cmd.run.out, cmd.run.overwrite); };
  auto summary = baselines::run_baseline(loaded, *profile, settings, options);
  if (!summary) throw CommandError(summary.error().message);
  const nlohmann::json& s = *summary;
  const auto fraction = s.value("fraction_of_reference", nlohmann::json(nullptr));
  const auto half = s.value("time_to_half_reference_s", nlohmann::json(nullptr));
  std::printf("%s on %s, seed %llu, %.0f s: net progress %.3f m/s", cmd.method.c_str(), s.value("robot", "").c_str(),
              static_cast<unsigned long long>(cmd.run.seed), s.value("seconds", 0.0), s.value("net_speed_mps", 0.0));
  if (fraction.is_number()) std::printf(" = %.0f%% of the reference", 100.0 * fraction.get<double>());
  std::printf(", straightness %.2f, half the reference %s, %d resets\n", s.value("straightness", 0.0),
              half.is_number() ? (std::to_string(static_cast<long>(half.get<double>())) + " s").c_str() : "never",
              s.value("resets", 0));
  std::printf("wrote %s/{log.csv,learning.csv,summary.json}\n", cmd.run.out.c_str());
}

}  // namespace

void add_baseline_command(CLI::App& app) {
  auto state = std::make_shared<BaselineCommand>();
  CLI::App* cmd = app.add_subcommand(
      "baseline", "A baseline controller on the learner's body: SPSA over a CPG, an evolution strategy, Q-learning");
  add_robot_flags(*cmd, state->robot);
  add_run_flags(*cmd, state->run, 600.0, "Simulated seconds of the budget (an episodic method's resets included)");
  add_mission_flags(*cmd, state->mission);
  cmd->add_option("--method", state->method,
                  "spsa (SPSA over coupled oscillators, online), es ((mu+lambda) evolution strategy over the scripted "
                  "gait's parameters, episodic), q (tabular Q-learning per module over the neurons' inputs and outputs)")
      ->required()
      ->type_name("spsa|es|q");
  cmd->add_option("--set", state->settings,
                  "A hyper-parameter of the method, NAME=VALUE (repeatable). Names and defaults:\n" +
                      baselines::settings_help())
      ->type_name("NAME=VALUE");
  cmd->add_flag("--progress", state->progress, "Print a line every 60 simulated seconds");
  cmd->callback([state] { run_baseline_command(*state); });
}

}  // namespace vertebra::sim::cli
