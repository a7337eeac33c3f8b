// vertebra credit: the credit probe (sim_host/lockstep/credit_probe.hpp). Runs the scripted travelling wave of a
// cycle alphabet with some of the modules' decisions random, and prints how far one decision moves the reward it
// is credited with, and the samples a law test would need to see it.
#include <cmath>
#include <cstdio>
#include <memory>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/lockstep/credit_probe.hpp"
#include "sim_host/lockstep/profile_config.hpp"

namespace vertebra::sim::cli {
namespace {

struct CreditCommand {
  RobotFlags robot;
  lockstep::CreditOptions options;
  MissionFlags mission;
  bool json = false;
};

void print_group(const char* name, const lockstep::CreditGroup& g) {
  std::printf("  %-9s  wave %.4f m/s (n %llu)  other %.4f m/s (n %llu)  sd %.4f  d = %+.3f  ", name, g.wave_mean,
              static_cast<unsigned long long>(g.wave_n), g.other_mean, static_cast<unsigned long long>(g.other_n),
              g.sd, g.d);
  if (std::isfinite(g.samples_needed)) {
    std::printf("samples per side to detect: %.0f\n", g.samples_needed);
  } else if (std::isinf(g.samples_needed)) {
    std::printf("samples per side to detect: never (d <= 0)\n");
  } else {
    std::printf("samples per side to detect: n/a (every decision on one side)\n");
  }
}

void run_credit_command(const CreditCommand& cmd) {
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  lockstep::CreditOptions options = cmd.options;
  options.mission = mission_from_flags(cmd.mission, loaded.robot.kind);
  auto result = lockstep::run_credit_probe(loaded, *profile, options);
  if (!result) throw CommandError(result.error().message);
  if (cmd.json) {
    std::printf("%s\n", lockstep::to_json(*result).dump(2).c_str());
    return;
  }
  std::printf("%s, %d phases: head follows the wave with p = %.2f, followers with p = %.2f; %d periods, seed %llu\n",
              loaded.robot.name().c_str(), profile->outputs, cmd.options.head, cmd.options.follow, result->periods,
              static_cast<unsigned long long>(cmd.options.seed));
  std::printf("speed %.4f m/s; reward credited over %d periods, alpha %.3g\n", result->speed_mps, result->horizon,
              result->alpha);
  print_group("head", result->head);
  print_group("followers", result->followers);
}

}  // namespace

void add_credit_command(CLI::App& app) {
  auto state = std::make_shared<CreditCommand>();
  CLI::App* cmd = app.add_subcommand(
      "credit", "How far one module's decision moves its credited reward under a scripted wave (cycle alphabet)");
  add_robot_flags(*cmd, state->robot);
  add_mission_flags(*cmd, state->mission);
  cmd->add_option("--head", state->options.head, "Probability the head follows the wave (else random)")
      ->check(cli_checks::finite_range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--follow", state->options.follow, "Probability a follower repeats its feeder's last phase")
      ->check(cli_checks::finite_range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--horizon", state->options.horizon, "Periods a decision is credited with (0: the profile's)")
      ->check(cli_checks::finite_range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--seconds", state->options.seconds, "Simulated seconds measured, after the warm-up")
      ->check(cli_checks::finite_range(0.001, 1e6))
      ->capture_default_str();
  cmd->add_option("--warmup", state->options.warmup, "Simulated seconds left out at the start")
      ->check(cli_checks::finite_range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--seed", state->options.seed, "Seed of the plant and of the random decisions")->check(cli_checks::unsigned_integer())
      ->capture_default_str();
  cmd->add_flag("--json", state->json, "Print the figures as one JSON object");
  cmd->callback([state] { run_credit_command(*state); });
}

}  // namespace vertebra::sim::cli
