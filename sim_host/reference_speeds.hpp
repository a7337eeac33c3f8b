// configs/reference_speeds.toml: the best scripted-gait speed per robot and friction model, from `vertebra sweep`
// (tools/sweep-reference regenerates the file). The learning runner reports it as reference_speed_mps.
//
//   [snake6.anisotropic]
//   gait = "serpenoid"
//   speed_mps = 0.35
//   net_speed_mps = 0.34
//   ...the best parameters...
#pragma once

#include <optional>
#include <string>

#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

struct ReferenceSpeed {
  double speed_mps = 0.0;                // the sweep's score: the mean reward after its warm-up
  std::optional<double> net_speed_mps;   // net progress over the last 60 s of a longer run (progress.hpp)
  std::string gait;
};

// The entry for config.name() and config.friction.model; an empty optional when the file has none. A missing or
// malformed file is an Error.
Result<std::optional<ReferenceSpeed>> load_reference_speed(const std::string& path, const RobotConfig& config);

// configs/reference_speeds.toml next to the robot's config file (configs/ of the source tree otherwise).
std::string default_reference_speeds_path(const RobotConfig& config);

}  // namespace vertebra::sim
