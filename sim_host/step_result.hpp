// What one control period of the plant produced (Plant::advance). Its own header so that a mission's custom
// reward (goal.hpp), which is handed a period's result, does not need the whole plant.
#pragma once

#include "sim_host/vec3.hpp"

namespace vertebra::sim {

struct StepResult {
  double time = 0.0;               // s, simulated time at the end of the period
  double period = 0.0;             // s actually simulated (a whole number of physics steps)
  double reward_mps = 0.0;         // the plant's reward: goal_speed_mps or heading_speed_mps, or the mission's
                                   // custom reward when it has one (goal.hpp)
  double paid_mps = 0.0;           // what the modules are paid: reward_mps + the mission's turn credit
  double goal_speed_mps = 0.0;     // progress towards the goal over the period, / period
  double heading_speed_mps = 0.0;  // COM displacement projected on the heading at the period's start, / period
  double bearing_rad = 0.0;        // the goal's direction from the heading at the period's end, counterclockwise
  double goal_distance_m = 0.0;    // from the COM to a goal point at the period's end (0 for a direction)
  Vec3 com;                        // at the end of the period
  Vec3 heading;                    // unit, horizontal, tail-to-head, at the start of the period
};

}  // namespace vertebra::sim
