// Flags every run-like subcommand shares:
//   --robot FILE [--segments N] [--friction anisotropic|isotropic] [--step S] [--solver-iterations N]
//   [--period S] --seconds T --seed S --out DIR
// Flags given on the command line override the TOML file's values.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "sim_host/robot_config.hpp"

namespace vertebra::sim::cli {

struct RobotFlags {
  std::string robot;
  int segments = 0;
  std::string friction;
  double step = 0.0;
  int solver_iterations = 0;
  double period = 0.0;
  CLI::Option* segments_option = nullptr;
  CLI::Option* friction_option = nullptr;
  CLI::Option* step_option = nullptr;
  CLI::Option* iterations_option = nullptr;
  CLI::Option* period_option = nullptr;
};

struct RunFlags {
  double seconds = 20.0;
  std::uint64_t seed = 1;
  std::string out;
};

// --robot (required), --segments, --friction, --step, --solver-iterations, --period.
void add_robot_flags(CLI::App& command, RobotFlags& flags);
// --seconds (default `default_seconds`), --seed, --out (required).
void add_run_flags(CLI::App& command, RunFlags& flags, double default_seconds, const std::string& seconds_help);

// Loads --robot and applies the overrides; throws CommandError naming the file, key or flag on a mistake.
LoadedConfig load_robot(const RobotFlags& flags);

}  // namespace vertebra::sim::cli
