#include "sim_host/gaits.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace vertebra::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// Serpenoid parameter order: amplitude, frequency, phase_lag, vertical_amplitude, vertical_phase.
// The default grids (documented in docs/simulator.md) keep a sweep to a few minutes on one core.
constexpr std::array<GaitParameterInfo, 5> kSerpenoid = {{
    {"amplitude", "rad", "horizontal amplitude A", 0.8, 0.0, 1.4, {0.0, 0.4, 0.8, 1.0, 1.2}, 5},
    // Up to 2.5 Hz: four control periods of 0.1 s per cycle, the fastest wave a controller deciding every period
    // still samples at quarter cycles.
    {"frequency", "Hz", "wave frequency f", 1.0, 0.01, 10.0, {0.5, 1.0, 1.5, 2.0, 2.5}, 5},
    {"phase_lag", "rad", "phase lag beta between neighbouring joints", 0.8, -kPi, kPi,
     {0.4, 0.6, 0.8, 1.0, 1.2, 1.6}, 6},
    {"vertical_amplitude", "rad", "vertical amplitude Av", 0.0, 0.0, 1.4, {0.0, 0.2, 0.4}, 3},
    {"vertical_phase", "rad", "phase phi_v of the vertical wave relative to the horizontal", kPi / 2.0, -kPi, kPi,
     {0.0, kPi / 2.0}, 2},
}};

// Metachronal parameter order: swing_amplitude, lift_amplitude, frequency, phase_lag, lift_phase.
// A lift phase near -pi/2 lifts the foot on the backward swing and walks backwards, so the grid stays near +pi/2.
constexpr std::array<GaitParameterInfo, 5> kMetachronal = {{
    {"swing_amplitude", "rad", "leg swing amplitude As", 0.5, 0.0, 1.4, {0.4, 0.8, 1.2}, 3},
    {"lift_amplitude", "rad", "leg lift amplitude Al", 0.3, 0.0, 1.4, {0.1, 0.2, 0.3, 0.5}, 4},
    {"frequency", "Hz", "step frequency f", 1.0, 0.01, 10.0, {0.5, 1.0, 1.5, 2.0, 2.5}, 5},
    {"phase_lag", "rad", "phase lag beta between neighbouring modules", 1.0, -kPi, kPi,
     {0.5, 1.0, 1.5, 2.0, 3.0}, 5},
    {"lift_phase", "rad", "phase phi_l of the lift relative to the swing", kPi / 2.0, -kPi, kPi,
     {kPi / 3.0, kPi / 2.0, 2.0 * kPi / 3.0}, 3},
}};

}  // namespace

std::string_view to_string(GaitKind kind) { return kind == GaitKind::kMetachronal ? "metachronal" : "serpenoid"; }

Result<GaitKind> parse_gait_kind(std::string_view text) {
  if (text == "serpenoid") return GaitKind::kSerpenoid;
  if (text == "metachronal") return GaitKind::kMetachronal;
  return Error{"unknown gait \"" + std::string(text) + "\" (serpenoid or metachronal)"};
}

GaitKind gait_for(RobotKind kind) {
  return kind == RobotKind::kMultiped ? GaitKind::kMetachronal : GaitKind::kSerpenoid;
}

std::span<const GaitParameterInfo> gait_parameters(GaitKind kind) {
  if (kind == GaitKind::kMetachronal) return kMetachronal;
  return kSerpenoid;
}

Gait Gait::defaults(GaitKind kind) {
  Gait gait;
  gait.kind = kind;
  const auto params = gait_parameters(kind);
  for (std::size_t i = 0; i < params.size(); ++i) gait.values[i] = params[i].default_value;
  return gait;
}

double Gait::value(std::string_view name) const {
  const auto params = gait_parameters(kind);
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == name) return values[i];
  }
  return 0.0;
}

JointAngles Gait::target(int joint, double t) const {
  const double* p = values.data();
  if (kind == GaitKind::kSerpenoid) {
    const double phase = 2.0 * kPi * p[1] * t - joint * p[2];
    return {p[0] * std::sin(phase), p[3] * std::sin(phase + p[4])};
  }
  const double phase = 2.0 * kPi * p[2] * t - joint * p[3];
  return {p[0] * std::sin(phase), p[1] * std::sin(phase + p[4])};
}

}  // namespace vertebra::sim
