// Scripted reference gaits: the yardstick the learned gaits are measured against.
//
// Serpenoid (snake), joint i counted from the head (0-based):
//   h_i(t) = A  sin(2 pi f t - i beta)
//   v_i(t) = Av sin(2 pi f t - i beta + phi_v)
// Each joint lags its head-side neighbour by beta, so the wave runs from head to tail and pushes the snake head
// first (the other common form, "+ i beta", counts joints from the tail). Av = 0 is lateral undulation; Av > 0 with
// phi_v = pi/2 is sidewinding; A = 0 is a vertical travelling wave.
//
// Metachronal (multiped), module i from the head (0-based), its left leg:
//   h_i(t) = As sin(2 pi f t - i beta)            (swing, h > 0 foot forwards)
//   v_i(t) = Al sin(2 pi f t - i beta + phi_l)     (lift,  v > 0 foot up)
// phi_l = pi/2 lifts the foot while it swings forwards and presses it down while it swings back (the stance push).
// The right leg follows in counterphase (body_builder.hpp).
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <vector>

#include "sim_host/plant.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim {

enum class GaitKind { kSerpenoid, kMetachronal };

inline constexpr int kMaxGaitParameters = 5;

struct GaitParameterInfo {
  std::string_view name;  // key in sweep.csv and best.json; the flag is --<name with '-' for '_'>
  std::string_view unit;
  std::string_view help;
  double default_value;
  double min;
  double max;
  std::array<double, 8> grid;  // the sweep's default values (first grid_size of them)
  int grid_size;
};

std::string_view to_string(GaitKind kind);
Result<GaitKind> parse_gait_kind(std::string_view text);
// The gait a robot kind walks with.
GaitKind gait_for(RobotKind kind);
std::span<const GaitParameterInfo> gait_parameters(GaitKind kind);

struct Gait {
  GaitKind kind = GaitKind::kSerpenoid;
  std::array<double, kMaxGaitParameters> values{};  // in gait_parameters(kind) order

  static Gait defaults(GaitKind kind);
  double value(std::string_view name) const;  // 0 for an unknown name
  // The target of joint `joint` at time t (before the plant clamps it to the joint limits).
  JointAngles target(int joint, double t) const;
};

}  // namespace vertebra::sim
