// Turn credit: the part of the goal reward that pays a change of course when it is made, not seconds later.
//
// Under the goal reward a neuron is paid the progress towards the goal over its reward horizon (0.6 s for the
// step alphabet). A steering deviation, such as the head holding its phase while it is bent towards the goal,
// turns the body by a few degrees and costs a little speed within that horizon; what it gains, the better
// course, is paid only over the seconds after. So within the horizon a turn towards the goal looks like a loss,
// and the head never learns to steer (docs/learning.md, "Turn credit").
//
// The credit is potential-based reward shaping (Ng, Harada and Russell, "Policy invariance under reward
// transformations", 1999): with the potential
//   phi(t) = L cos(angle between the travel direction and the goal's direction),
// where the travel direction is the centre of mass's displacement over the last `window_s` (one oscillation of
// the wave, so the wave's own sway cancels), each period pays (phi(t) - phi(t - period)) / period on top of the
// progress. Summed over a horizon it is L times the change in how well the course points at the goal: turning
// the course towards the goal by a small angle is paid what travelling L metres more along it would be. Summed
// over a whole run it telescopes to L (phi_end - phi_start) / run length, so it does not change which gait is
// best, only how soon a turn is credited. L = 0 turns it off.
//
// The course cannot pay turning the body round while it walks backwards towards the goal: its travel already
// points at the goal. So the potential can also weigh the body's heading (its unit horizontal direction, the
// plant's):
//   phi(t) = L ((1 - w) cos(travel, goal) + w cos(heading, goal)),   w = heading_weight in [0, 1].
// It is potential-based shaping for any w, so it telescopes as well. A multiped, whose trunk is rigid, so that its
// heading does not sway with the wave, takes w = 1 by default: with the course alone a multiped whose head died
// turned away from the goal and walked backwards towards it at half its speed, for good (docs/robustness.md).
#pragma once

#include <cstddef>
#include <vector>

#include "sim_host/robot_config.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

// The turn credit a learning run pays when --turn-credit is not given: 0.25 m for a multiped, whose turn outputs
// it helps most (docs/learning.md, "Steering"), none for a snake, which did better without it.
inline constexpr double kMultipedTurnCreditM = 0.25;
constexpr double default_turn_credit_m(RobotKind kind) { return kind == RobotKind::kMultiped ? kMultipedTurnCreditM : 0.0; }
// The heading's weight in the potential by default: 1 for a multiped, 0 (the course alone) otherwise.
inline constexpr double kMultipedTurnCreditHeading = 1.0;
constexpr double default_turn_credit_heading(RobotKind kind) {
  return kind == RobotKind::kMultiped ? kMultipedTurnCreditHeading : 0.0;
}

class TurnCredit {
 public:
  // `length_m` L >= 0; `window_periods` >= 1 control periods of travel define the course; `heading_weight` w
  // (clamped to [0, 1]) is the heading's share of the potential.
  TurnCredit(double length_m, int window_periods, double heading_weight = 0.0);

  // Forget the travel so far; the course is then measured from `com`.
  void reset(Vec3 com);

  // One control period ended with the centre of mass at `com`, the goal's unit horizontal direction from there
  // being `goal_direction`. Returns the credit for that period, in m/s. The first window_periods periods after
  // reset() pay nothing: until then there is no course to compare with (and paying the first potential, against
  // none, would be a bonus for starting).
  double period(Vec3 com, Vec3 goal_direction, double period_s);
  // The same with the body's horizontal heading at the end of the period (used when heading_weight > 0).
  double period(Vec3 com, Vec3 goal_direction, Vec3 heading, double period_s);

  double length_m() const { return length_m_; }
  double heading_weight() const { return heading_weight_; }
  // The last potential, for tests.
  double potential() const { return potential_; }

 private:
  // Travel shorter than this (a body that barely moves) has no direction worth paying for: the potential is
  // scaled down with the distance below it, so a twitching body is not paid for the noise of its course.
  static constexpr double kMinTravelM = 0.01;

  double length_m_ = 0.0;
  double heading_weight_ = 0.0;
  std::vector<Vec3> ring_;  // the last window_periods positions (the start's until then)
  std::size_t next_ = 0;    // the oldest position, where the next one goes
  std::size_t periods_ = 0;  // since reset(), up to the window
  bool started_ = false;
  double potential_ = 0.0;
};

}  // namespace vertebra::sim
