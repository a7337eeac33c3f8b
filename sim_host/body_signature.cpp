#include "sim_host/body_signature.hpp"

#include <cmath>
#include <cstdio>

namespace vertebra::sim {

namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

// The file stores the signature with %.9g (tools/sweep-reference prints it from best.json's doubles at full
// precision, but a hand-edited entry may be rounded): equal to 1e-9 of the larger magnitude counts as equal.
bool same(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::fmax(1.0, std::fmax(std::fabs(a), std::fabs(b))); }

}  // namespace

BodySignature body_signature(const RobotConfig& c) {
  BodySignature s = {
      {"gravity", c.world.gravity},
      {"physics_step", c.world.step},
      {"solver_iterations", static_cast<double>(c.world.solver_iterations)},
      {"erp", c.world.erp},
      {"cfm", c.world.cfm},
      {"contact_erp", c.world.contact_erp},
      {"contact_cfm", c.world.contact_cfm},
      {"contacts_per_geom", static_cast<double>(c.world.contacts_per_geom)},
      {"settle_time", c.world.settle_time},
  };
  // Only the coefficients the friction model uses: the model itself is in the key.
  if (c.friction.model == FrictionModel::kAnisotropic) {
    s.emplace_back("mu_along", c.friction.mu_along);
    s.emplace_back("mu_across", c.friction.mu_across);
  } else {
    s.emplace_back("mu_isotropic", c.friction.mu_isotropic);
  }
  if (c.kind == RobotKind::kSnake) {
    s.insert(s.end(), {{"segment_length", c.snake.segment_length},
                       {"segment_width", c.snake.segment_width},
                       {"segment_height", c.snake.segment_height},
                       {"segment_mass", c.snake.segment_mass},
                       {"gap", c.snake.gap}});
  } else {
    s.insert(s.end(), {{"module_length", c.multiped.module_length},
                       {"module_width", c.multiped.module_width},
                       {"module_height", c.multiped.module_height},
                       {"module_mass", c.multiped.module_mass},
                       {"gap", c.multiped.gap},
                       {"thigh_length", c.multiped.thigh_length},
                       {"shin_length", c.multiped.shin_length},
                       {"leg_thickness", c.multiped.leg_thickness},
                       {"leg_mass", c.multiped.leg_mass}});
  }
  s.insert(s.end(), {{"limit_horizontal", c.limits.horizontal},
                     {"limit_vertical", c.limits.vertical},
                     {"servo_gain", c.servo.gain},
                     {"servo_max_speed", c.servo.max_speed},
                     {"servo_max_torque", c.servo.max_torque},
                     {"control_period", c.control.period}});
  return s;
}

std::string body_difference(const BodySignature& measured, const RobotConfig& config) {
  std::string missing;
  for (const auto& [name, value] : body_signature(config)) {
    const std::pair<std::string, double>* found = nullptr;
    for (const auto& m : measured) {
      if (m.first == name) found = &m;
    }
    if (found == nullptr) {
      missing += (missing.empty() ? "" : ", ") + name;
      continue;
    }
    if (!same(found->second, value)) {
      return name + " " + number(value) + " (the reference was measured with " + number(found->second) + ")";
    }
  }
  if (!missing.empty()) return "the reference does not record " + missing + " (regenerate it: tools/sweep-reference)";
  return "";
}

}  // namespace vertebra::sim
