// The seed's snake: N identical boxes ("vertebrae") in a straight line along -x from the head (segment 0, centre at
// the origin), resting on the ground, joined by N-1 universal joints. Joint i (0-based) sits in the gap between
// segments i and i+1; its first axis is segment i's z (the horizontal-plane angle h), its second axis is segment
// i+1's lateral axis (the vertical-plane angle v). Each box's low-friction direction is its long axis.
#pragma once

#include "sim_host/robot_model.hpp"

namespace vertebra::sim {

RobotModel build_snake(World& world, const RobotConfig& config);

}  // namespace vertebra::sim
