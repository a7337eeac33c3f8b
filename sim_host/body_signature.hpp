// The numbers that make a body the body it is: what a reference gait's speed was measured on.
//
// configs/reference_speeds.toml keys its entries by robot and size ("snake12.anisotropic"), but a speed holds
// only for the body it was measured on: a snake with longer segments, weaker servos or other friction
// coefficients is as fast or as slow as its own physics makes it. So each entry also records this signature,
// and a run whose body differs in any of these numbers gets no fraction of that reference (the report names
// the first number that differs). The module count is in the key, not here.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

// (name, value) in a fixed order: the world's physics, the friction model's coefficients, the kind's geometry
// and masses, the joint limits, the servo and the control period. Names are TOML bare keys.
using BodySignature = std::vector<std::pair<std::string, double>>;

BodySignature body_signature(const RobotConfig& config);

// "" when `measured` (a reference entry's signature) describes the body `config` builds; otherwise the first
// difference, e.g. "segment_length 0.12 (the reference was measured with 0.1)", or the keys missing.
std::string body_difference(const BodySignature& measured, const RobotConfig& config);

}  // namespace vertebra::sim
