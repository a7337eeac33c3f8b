// An example of a reward of one's own (sim_host/goal.hpp, Mission::custom_reward): progress towards the goal,
// less a charge for drifting away from the start line.
//
// The start line runs from where the centre of mass stood at t = 0 along the goal's direction (for a goal
// point, towards the point). Each control period pays
//
//     goal_speed_mps - weight x (|offset at the period's end| - |offset at its start|) / period
//
// where offset is the centre of mass's horizontal distance from that line. Why the offset's growth and not the
// offset itself: a decision can change how far the body moves sideways in its period, but not where earlier
// periods left it, and the modules have no input that says which side of the line they are on, so a charge on
// the offset itself would mostly pay or fine each decision for its predecessors' moves. Summed over a run the
// growth terms add up to the final offset, so the run as a whole earns its progress along the goal minus
// `weight` times how far off the line it ends: with weight 1, a metre off the line costs what a metre of
// progress earns. The snake's centre of mass sways a little with its wave; swaying out and back again costs
// nothing in sum.
#pragma once

#include "sim_host/goal.hpp"

namespace vertebra::examples {

// The centre of mass's horizontal distance (m) from the start line of `input`'s run.
double line_offset_m(const sim::RewardInput& input, sim::Vec3 com);

// The reward above, in m/s; `weight` >= 0 is dimensionless (m of progress per m of offset).
double stay_on_line_reward(const sim::RewardInput& input, double weight);

// A Mission's custom reward paying stay_on_line_reward with `weight`.
sim::CustomReward stay_on_line(double weight);

}  // namespace vertebra::examples
