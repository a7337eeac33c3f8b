#include "sim_host/turn_credit.hpp"

#include <algorithm>

namespace vertebra::sim {

TurnCredit::TurnCredit(double length_m, int window_periods, double heading_weight)
    : length_m_(length_m),
      heading_weight_(std::clamp(heading_weight, 0.0, 1.0)),
      ring_(static_cast<std::size_t>(std::max(1, window_periods))) {}

void TurnCredit::reset(Vec3 com) {
  std::fill(ring_.begin(), ring_.end(), com);
  next_ = 0;
  periods_ = 0;
  started_ = true;
  potential_ = 0.0;
}

double TurnCredit::period(Vec3 com, Vec3 goal_direction, double period_s) {
  return period(com, goal_direction, Vec3{}, period_s);
}

double TurnCredit::period(Vec3 com, Vec3 goal_direction, Vec3 heading, double period_s) {
  if (!started_) reset(com);
  const Vec3 oldest = ring_[next_];  // window_periods ago, or the start
  ring_[next_] = com;
  next_ = (next_ + 1) % ring_.size();

  Vec3 travel = com - oldest;
  travel.z = 0.0;
  const double distance = norm(travel);
  double cosine = dot(travel, goal_direction) / std::max(distance, kMinTravelM);  // the course's
  if (heading_weight_ > 0.0) {
    heading.z = 0.0;
    const double length = norm(heading);
    const double facing = length > 1e-9 ? dot(heading, goal_direction) / length : 0.0;
    cosine = (1.0 - heading_weight_) * cosine + heading_weight_ * facing;
  }
  const double potential = length_m_ * cosine;
  const double before = potential_;
  potential_ = potential;
  if (periods_ < ring_.size()) {
    ++periods_;
    return 0.0;
  }
  return (potential - before) / period_s;
}

}  // namespace vertebra::sim
