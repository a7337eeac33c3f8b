// Where the robot is sent, and what its reward pays for.
//
// A goal is given in the *start frame*: the centre of mass and the body's heading when the run starts (t = 0,
// after the plant has settled), x ahead along that heading, y to its left. It is either a direction (an angle
// counterclockwise from the initial heading; the default, 0, is straight ahead) or a point (metres ahead, metres
// to the left). The plant turns it into world coordinates once, at the start.
//
// Rewards (RewardKind):
//   kGoal    (default) progress towards the goal over the period: the centre of mass's velocity along the goal
//            direction, or for a goal point its speed of approach (distance before minus distance after, over
//            the period). A robot going round in circles earns nothing on average.
//   kHeading the centre of mass's velocity along the body's *current* heading: the seed's "speed the robot
//            develops", kept to compare with. It pays a circling robot in full.
// or a reward of one's own (Mission::custom_reward), computed from each period's result.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "sim_host/result.hpp"
#include "sim_host/step_result.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

enum class RewardKind { kGoal, kHeading };

// A goal point counts as reached once the centre of mass comes this close (snake6's body is 0.625 m long).
inline constexpr double kGoalReachedRadiusM = 0.5;

struct Goal {
  enum class Kind { kDirection, kPoint };
  Kind kind = Kind::kDirection;
  double direction_rad = 0.0;  // kDirection: counterclockwise from the initial heading
  double ahead_m = 0.0;        // kPoint: in the start frame
  double left_m = 0.0;
};

// The goal in world coordinates (z ignored), fixed at the start of a run.
struct WorldGoal {
  Goal::Kind kind = Goal::Kind::kDirection;
  Vec3 direction{1.0, 0.0, 0.0};  // unit, horizontal (kDirection)
  Vec3 point;                     // kPoint
};

// What a custom reward is handed at the end of every control period.
struct RewardInput {
  StepResult step;         // the period; step.reward_mps is still the built-in reward (Mission::reward)
  Vec3 period_start_com;   // the centre of mass at the period's start (step.com is at its end)
  WorldGoal goal;          // the goal in world coordinates
  Vec3 run_start_com;      // the centre of mass when the mission was set (t = 0)
  Vec3 run_start_heading;  // unit, horizontal: the body's heading then
};

// A reward of one's own, in the units of the built-in ones (m/s: the modules are paid in 1e-4 m/s steps, and
// beyond +-3.2767 m/s they are paid that bound). Called once per control period, in order, on the thread that
// steps the plant, so it may keep state of its own between calls.
using CustomReward = std::function<double(const RewardInput&)>;

// Where the robot is sent and what it is paid for: the run's mission.
struct Mission {
  Goal goal;
  RewardKind reward = RewardKind::kGoal;
  // Turn credit (turn_credit.hpp) on top of the goal reward: L in m (0: none), and the travel that defines the
  // course, in control periods. kHeading pays none.
  double turn_credit_m = 0.0;
  int turn_window_periods = 6;
  // How much of the turn credit's potential is the body's heading rather than its course (turn_credit.hpp):
  // w in [0, 1], 0 the course alone.
  double turn_credit_heading = 0.0;
  // When set, replaces the plant's reward (StepResult::reward_mps) every control period, and with it what the
  // modules are paid; under kGoal the turn credit is still added on top, under kHeading none. A value that is
  // not finite counts as 0. summary.json then records the reward as "custom", and custom_reward_name as
  // "custom_reward_name" when it is not empty. Unset (the default), nothing changes. (The braces let a
  // Mission{goal, kind} leave both out without -Wmissing-field-initializers.)
  CustomReward custom_reward{};
  std::string custom_reward_name{};
};

// "custom" for a mission with a custom reward, otherwise to_string(mission.reward): summary.json's "reward".
std::string_view reward_name(const Mission& mission);

// `goal` seen from a start pose: centre of mass `com`, unit horizontal heading `heading`.
WorldGoal resolve_goal(const Goal& goal, Vec3 com, Vec3 heading);

// The unit horizontal direction in which the goal lies from `com` (for a point closer than 1 mm, the last one is
// meaningless: the direction towards the point is then taken as `fallback`).
Vec3 goal_direction(const WorldGoal& goal, Vec3 com, Vec3 fallback);

// The angle from `heading` to the goal's direction, counterclockwise, in (-pi, pi].
double goal_bearing(const WorldGoal& goal, Vec3 com, Vec3 heading);

// Progress towards the goal from `from` to `to`, in m (velocity x period for a direction, the fall in distance
// for a point).
double goal_progress(const WorldGoal& goal, Vec3 from, Vec3 to);

// Horizontal distance from `com` to a goal point (0 for a direction).
double goal_distance(const WorldGoal& goal, Vec3 com);

// "goal" / "heading".
std::string_view to_string(RewardKind kind);
std::optional<RewardKind> parse_reward_kind(std::string_view text);

// Command-line forms: --heading DEG (a direction) and --goal X,Y (a point); an Error says what is wrong.
Result<Goal> parse_goal_point(const std::string& text);
Result<Goal> goal_from_heading_deg(double degrees);

}  // namespace vertebra::sim
