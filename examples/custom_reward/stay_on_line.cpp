#include "examples/custom_reward/stay_on_line.hpp"

#include <cmath>

namespace vertebra::examples {
namespace {

// The start line's unit horizontal direction.
sim::Vec3 line_direction(const sim::RewardInput& input) {
  if (input.goal.kind == sim::Goal::Kind::kDirection) return input.goal.direction;
  const sim::Vec3 towards{input.goal.point.x - input.run_start_com.x, input.goal.point.y - input.run_start_com.y,
                          0.0};
  const double length = sim::norm(towards);
  // A goal point where the robot starts gives no line; the body's heading at the start is the next best.
  if (length < 1e-3) return input.run_start_heading;
  return (1.0 / length) * towards;
}

}  // namespace

double line_offset_m(const sim::RewardInput& input, sim::Vec3 com) {
  const sim::Vec3 d = line_direction(input);
  const double dx = com.x - input.run_start_com.x;
  const double dy = com.y - input.run_start_com.y;
  // The horizontal cross product with the unit direction is the signed distance from the line.
  return std::abs(d.x * dy - d.y * dx);
}

double stay_on_line_reward(const sim::RewardInput& input, double weight) {
  const double growth_m = line_offset_m(input, input.step.com) - line_offset_m(input, input.period_start_com);
  return input.step.goal_speed_mps - weight * growth_m / input.step.period;
}

sim::CustomReward stay_on_line(double weight) {
  return [weight](const sim::RewardInput& input) { return stay_on_line_reward(input, weight); };
}

}  // namespace vertebra::examples
