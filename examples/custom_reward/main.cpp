// example_custom_reward: snake6 learns with a reward of its own (stay_on_line.hpp) instead of the built-in
// progress towards the goal. The run is `vertebra learn`'s (lockstep::run_learn): the same robot file, the same
// module profile, the same files in --out; only Mission::custom_reward differs.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "examples/custom_reward/stay_on_line.hpp"
#include "sim_host/cli/numbers.hpp"
#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/robot_config.hpp"
#include "sim_host/run_dir.hpp"

namespace {

struct Flags {
  std::string robot = VERTEBRA_SOURCE_DIR "/configs/snake6.toml";
  double seconds = 120.0;
  std::uint64_t seed = 1;
  std::string out;
  bool overwrite = false;
  double weight = 1.0;
  std::string command_line;  // recorded in summary.json
};


int learn(const Flags& flags) {
  auto loaded = vertebra::sim::load_robot_config(flags.robot);
  if (!loaded) {
    std::fprintf(stderr, "example_custom_reward: %s\n", loaded.error().message.c_str());
    return 1;
  }
  // The module profile exactly as `vertebra learn` builds it: the robot's kind and size, and the file's
  // [neurons] and [learner] tables.
  auto profile = vertebra::sim::lockstep::load_profile(*loaded);
  if (!profile) {
    std::fprintf(stderr, "example_custom_reward: %s\n", profile.error().message.c_str());
    return 1;
  }

  vertebra::sim::lockstep::LearnOptions options;
  options.seconds = flags.seconds;
  options.seed = flags.seed;
  options.out = flags.out;
  options.command_line = flags.command_line;
  options.before_writing = [&flags]() { return vertebra::sim::prepare_run_dir(flags.out, flags.overwrite); };

  // The reward, wrapped to remember the last offset from the line for the report below (summary.json does
  // not know the line); the modules are paid what it returns.
  double last_offset_m = 0.0;
  const vertebra::sim::CustomReward reward = vertebra::examples::stay_on_line(flags.weight);
  options.mission.custom_reward = [&last_offset_m, reward](const vertebra::sim::RewardInput& input) {
    last_offset_m = vertebra::examples::line_offset_m(input, input.step.com);
    return reward(input);
  };
  options.mission.custom_reward_name = "stay_on_line";

  auto summary = vertebra::sim::lockstep::run_learn(*loaded, *profile, options);
  if (!summary) {
    std::fprintf(stderr, "example_custom_reward: %s\n", summary.error().message.c_str());
    return 1;
  }
  const nlohmann::json& s = *summary;
  std::printf("%s learned for %.0f s simulated with the reward \"%s\" (%s), weight %.3g\n",
              s.value("robot", std::string("robot")).c_str(), s.value("seconds", 0.0),
              s.value("reward", std::string()).c_str(), s.value("custom_reward_name", std::string()).c_str(),
              flags.weight);
  // With a custom reward, summary.json's speed_mps is the reward's mean over the run.
  std::printf("  mean reward: %.4f m/s\n", s.value("speed_mps", 0.0));
  std::printf("  net progress (last %.0f s): %.4f m/s, straightness %.2f\n", s.value("net_window_s", 0.0),
              s.value("net_speed_mps", 0.0), s.value("straightness", 0.0));
  std::printf("  off the start line at the end: %.3f m\n", last_offset_m);
  std::printf("  laws: %.1f common per module, %d specific in all\n", s.value("common_rules", 0.0),
              s.value("specific_rules", 0));
  std::printf("wrote %s/{log.csv,learning.csv,decisions.csv,summary.json,trajectory.bin,rules/}\n", flags.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"snake6 learns with a reward of its own: progress towards the goal, less a charge for drifting "
               "off the start line (examples/custom_reward/README.md)",
               "example_custom_reward"};
  Flags flags;
  for (int i = 0; i < argc; ++i) flags.command_line += (i > 0 ? " " : "") + std::string(argv[i]);
  app.add_option("--robot", flags.robot, "Robot file (TOML)")->capture_default_str()->type_name("FILE");
  app.add_option("--seconds", flags.seconds, "Simulated seconds of learning")
      ->check(vertebra::cli_checks::finite_range(1e-3, 1e6))
      ->capture_default_str()
      ->type_name("T");
  app.add_option("--seed", flags.seed, "Seed of the run, 0 .. 2^64-1")
      ->check(vertebra::cli_checks::unsigned_integer())
      ->capture_default_str()
      ->type_name("S");
  app.add_option("--out", flags.out, "Output directory (created if missing)")->required()->type_name("DIR");
  app.add_flag("--overwrite", flags.overwrite, "Replace the files of an earlier run in --out");
  app.add_option("--weight", flags.weight, "Metres of progress one metre off the start line costs")
      ->check(vertebra::cli_checks::finite_range(0.0, 100.0))
      ->capture_default_str()
      ->type_name("W");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return learn(flags);
  } catch (const std::exception& e) {
    // Nothing below is expected to throw; if it does (out of memory, a file system error), say so.
    std::fprintf(stderr, "example_custom_reward: %s\n", e.what());
    return 1;
  }
}
