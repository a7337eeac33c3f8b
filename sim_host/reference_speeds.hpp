// configs/reference_speeds.toml: the best scripted-gait speed per robot, size and friction model, from `vertebra
// sweep` (tools/sweep-reference regenerates the file). The learning runner reports it as reference_speed_mps.
//
//   [snake6.anisotropic]
//   gait = "serpenoid"
//   speed_mps = 0.53
//   net_speed_mps = 0.56
//   ...the best parameters...
//   body = { gravity = -9.81, ..., segment_length = 0.1, ... }   (body_signature.hpp)
//
// A run is compared with the entry of its robot and size only if its body is the one the entry was measured on:
// otherwise it has no reference, and why_none says which number differs.
#pragma once

#include <optional>
#include <string>

#include "sim_host/body_signature.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

struct ReferenceSpeed {
  double speed_mps = 0.0;                // the sweep's score: the mean reward after its warm-up
  std::optional<double> net_speed_mps;   // net progress over the last 60 s of a longer run (progress.hpp)
  std::string gait;
  BodySignature body;                    // what it was measured on
};

struct ReferenceLookup {
  std::optional<ReferenceSpeed> reference;  // empty when the file has no entry for this body
  std::string why_none;                     // then: why, for the report
};

// The entry for config.name() and config.friction.model, if it was measured on config's body. A missing or
// malformed file or entry is an Error (naming the file, line and key).
Result<ReferenceLookup> load_reference_speed(const std::string& path, const RobotConfig& config);

// configs/reference_speeds.toml next to the robot's config file (configs/ of the source tree otherwise).
std::string default_reference_speeds_path(const RobotConfig& config);

}  // namespace vertebra::sim
