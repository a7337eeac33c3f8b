// The learning side of a robot file: the [neurons] table (the output alphabet and input quantization of the
// seed's neural circuit for this robot) and the [learner] table (the rule engine's parameters and the node's
// cycle timeout), read with the same TableReader and error style as the robot itself. Every key is optional;
// the defaults are app::snake_profile / app::multiped_profile and core::LearnerParams, documented in
// docs/learning.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::lockstep {

// robot_config.hpp bounds every robot by the module node's capacity: the node's and its own must agree.
static_assert(kMaxModules == static_cast<int>(app::Cap::kNeurons));

// The module profile for `loaded.robot` (its kind and module count, after command-line overrides), with the
// file's [neurons] and [learner] tables applied. An Error lists every mistake with file, line and key.
Result<app::RobotProfile> load_profile(const LoadedConfig& loaded);

// The values a run actually used, for summary.json: the [learner] keys and the [neurons] wiring (alphabet,
// outputs, phases, every input's source, scope and levels) with the reward horizon.
nlohmann::json profile_summary(const app::RobotProfile& profile);

// Modules (neurons) the robot has: a snake's joints, a multiped's modules.
int module_count(const RobotConfig& robot);

// The plant for a run of `profile`'s nodes: an Error when the robot's joints and the profile's modules differ.
Result<Plant> create_plant(const RobotConfig& robot, const app::RobotProfile& profile, std::uint64_t seed);

}  // namespace vertebra::sim::lockstep
