// The gait flags of `vertebra gait` (one value each) and `vertebra sweep` (a comma-separated list each):
//   --gait serpenoid|metachronal (default: the robot's own gait) and one flag per gait parameter, named after it
//   with '-' for '_' (--phase-lag). Parameters of the other gait are errors.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim_host/gaits.hpp"
#include "sim_host/sweep.hpp"

namespace vertebra::sim::cli {

struct GaitFlags {
  std::string gait;
  CLI::Option* gait_option = nullptr;
  std::map<std::string, std::vector<double>> values;  // by parameter name
  std::map<std::string, CLI::Option*> options;
  std::vector<int> limp;  // --limp J (1-based joints, repeatable)
};

// lists = false: one value per flag (gait); true: comma-separated lists (sweep).
void add_gait_flags(CLI::App& command, GaitFlags& flags, bool lists);

// The gait to run for `robot`: defaults overridden by the flags. Throws CommandError on a mismatch.
Gait make_gait(const GaitFlags& flags, RobotKind robot);
SweepGrid make_grid(const GaitFlags& flags, RobotKind robot);

std::string describe(const Gait& gait);

// --limp's joints, 0-based, checked against the robot's `joints`. Throws CommandError naming a bad one.
std::vector<int> limp_joints(const GaitFlags& flags, int joints);

}  // namespace vertebra::sim::cli
