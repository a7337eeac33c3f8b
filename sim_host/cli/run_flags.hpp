// Flags every run-like subcommand shares:
//   --robot FILE [--segments N] [--friction anisotropic|isotropic] [--step S] [--solver-iterations N]
//   [--period S] --seconds T --seed S --out DIR
// and, where the plant runs, the mission (goal.hpp): [--heading DEG | --goal X,Y] [--reward goal|heading].
// Flags given on the command line override the TOML file's values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim_host/goal.hpp"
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
  bool overwrite = false;
};

struct MissionFlags {
  double heading_deg = 0.0;
  std::string goal;
  std::string reward = "goal";
  double turn_credit_m = 0.0;  // used only when turn_credit_option was given
  CLI::Option* heading_option = nullptr;
  CLI::Option* goal_option = nullptr;
  CLI::Option* reward_option = nullptr;
  CLI::Option* turn_credit_option = nullptr;
};

// --heading, --goal (mutually exclusive), --reward, --turn-credit.
void add_mission_flags(CLI::App& command, MissionFlags& flags);
// The mission the flags describe for a robot of `kind` (whose turn credit, without --turn-credit, is
// default_turn_credit_m(kind)); throws CommandError naming the flag on a mistake.
Mission mission_from_flags(const MissionFlags& flags, RobotKind kind);
// Exactly the mission flags given, to pass on to a child process.
std::vector<std::string> mission_args(const MissionFlags& flags);
// A number as a child process's argument: every digit it needs to read back the same double.
std::string exact_arg(double v);

// --robot (required), --segments, --friction, --step, --solver-iterations, --period.
void add_robot_flags(CLI::App& command, RobotFlags& flags);
// --seconds (default `default_seconds`), --seed, --out (required), --overwrite.
void add_run_flags(CLI::App& command, RunFlags& flags, double default_seconds, const std::string& seconds_help);

// --out as a run directory (run_dir.hpp): created, and refused while it holds an earlier run's files unless
// --overwrite; throws CommandError.
void prepare_out(const RunFlags& flags);

// Loads --robot and applies the overrides; throws CommandError naming the file, key or flag on a mistake.
LoadedConfig load_robot(const RobotFlags& flags);

}  // namespace vertebra::sim::cli
