#include "sim_host/goal.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace vertebra::sim {
namespace {

Vec3 horizontal(Vec3 v) { return {v.x, v.y, 0.0}; }

// Rotates a horizontal vector counterclockwise (seen from above) by `angle`.
Vec3 rotated(Vec3 v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y, 0.0};
}

// Parses a whole string as a finite double.
std::optional<double> finite_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

WorldGoal resolve_goal(const Goal& goal, Vec3 com, Vec3 heading) {
  WorldGoal w;
  w.kind = goal.kind;
  const Vec3 ahead = horizontal(heading);
  if (goal.kind == Goal::Kind::kDirection) {
    w.direction = rotated(ahead, goal.direction_rad);
  } else {
    const Vec3 left = rotated(ahead, std::numbers::pi / 2.0);
    w.point = horizontal(com) + goal.ahead_m * ahead + goal.left_m * left;
  }
  return w;
}

Vec3 goal_direction(const WorldGoal& goal, Vec3 com, Vec3 fallback) {
  if (goal.kind == Goal::Kind::kDirection) return goal.direction;
  const Vec3 d = goal.point - horizontal(com);
  const double length = norm(d);
  return length > 1e-3 ? (1.0 / length) * d : fallback;
}

double goal_bearing(const WorldGoal& goal, Vec3 com, Vec3 heading) {
  const Vec3 g = goal_direction(goal, com, heading);
  const double cross = heading.x * g.y - heading.y * g.x;
  const double along = heading.x * g.x + heading.y * g.y;
  return std::atan2(cross, along);
}

double goal_progress(const WorldGoal& goal, Vec3 from, Vec3 to) {
  if (goal.kind == Goal::Kind::kDirection) return dot(horizontal(to - from), goal.direction);
  return goal_distance(goal, from) - goal_distance(goal, to);
}

double goal_distance(const WorldGoal& goal, Vec3 com) {
  if (goal.kind == Goal::Kind::kDirection) return 0.0;
  return norm(goal.point - horizontal(com));
}

std::string_view to_string(RewardKind kind) { return kind == RewardKind::kGoal ? "goal" : "heading"; }

std::string_view reward_name(const Mission& mission) {
  return mission.custom_reward ? std::string_view("custom") : to_string(mission.reward);
}

std::optional<RewardKind> parse_reward_kind(std::string_view text) {
  if (text == "goal") return RewardKind::kGoal;
  if (text == "heading") return RewardKind::kHeading;
  return std::nullopt;
}

Result<Goal> parse_goal_point(const std::string& text) {
  const auto comma = text.find(',');
  const std::string usage = "--goal " + text + ": expected X,Y in metres (X ahead of the start, Y to its left), "
                            "two finite numbers such as 4,2.5";
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) return Error{usage};
  const auto x = finite_number(text.substr(0, comma));
  const auto y = finite_number(text.substr(comma + 1));
  if (!x || !y) return Error{usage};
  if (std::hypot(*x, *y) < 0.01) return Error{"--goal " + text + ": the goal is where the robot starts"};
  Goal g;
  g.kind = Goal::Kind::kPoint;
  g.ahead_m = *x;
  g.left_m = *y;
  return g;
}

Result<Goal> goal_from_heading_deg(double degrees) {
  if (!std::isfinite(degrees) || degrees < -360.0 || degrees > 360.0) {
    return Error{"--heading: expected degrees in [-360, 360], counterclockwise from the initial heading"};
  }
  Goal g;
  g.kind = Goal::Kind::kDirection;
  g.direction_rad = degrees * std::numbers::pi / 180.0;
  return g;
}

}  // namespace vertebra::sim
