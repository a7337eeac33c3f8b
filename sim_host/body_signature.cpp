#include "sim_host/body_signature.hpp"

#include <cmath>
#include <cstdio>

#include "sim_host/body_plan.hpp"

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
  const BodyPlan plan = body_plan(c);
  if (!plan.modules.empty() && uniform(plan)) {
    // Alike modules, in either form: the shorthand's keys, so that a body rewritten as [[robot.module]] keeps
    // its reference.
    const ModuleConfig& m = plan.modules.front();
    const double gap = plan.modules.size() > 1 ? plan.modules[1].gap : m.gap;
    if (c.kind == RobotKind::kSnake) {
      s.insert(s.end(), {{"segment_length", m.length},
                         {"segment_width", m.width},
                         {"segment_height", m.height},
                         {"segment_mass", m.mass},
                         {"gap", gap}});
    } else {
      s.insert(s.end(), {{"module_length", m.length},
                         {"module_width", m.width},
                         {"module_height", m.height},
                         {"module_mass", m.mass},
                         {"gap", gap},
                         {"thigh_length", m.leg.thigh_length},
                         {"shin_length", m.leg.shin_length},
                         {"leg_thickness", m.leg.thickness},
                         {"leg_mass", m.leg.mass}});
    }
  } else {
    // Every module's box, attachment and legs, as module<i>_<key>.
    for (std::size_t i = 0; i < plan.modules.size(); ++i) {
      const ModuleConfig& m = plan.modules[i];
      const std::string p = "module" + std::to_string(i + 1) + "_";
      s.insert(s.end(), {{p + "length", m.length}, {p + "width", m.width}, {p + "height", m.height}, {p + "mass", m.mass}});
      if (i > 0) {
        s.insert(s.end(), {{p + "gap", m.gap}, {p + "universal", m.joint == Attachment::kUniversal ? 1.0 : 0.0}});
      }
      if (i > 0) s.emplace_back(p + "axes_roll", m.axes_roll);
      s.emplace_back(p + "legs", m.legs ? 1.0 : 0.0);
      if (m.legs) {
        s.insert(s.end(), {{p + "thigh_length", m.leg.thigh_length},
                           {p + "shin_length", m.leg.shin_length},
                           {p + "leg_thickness", m.leg.thickness},
                           {p + "leg_mass", m.leg.mass}});
      }
    }
  }
  if (!plan.drives.empty() && !uniform(plan)) {
    // Each actuator's joint settings, as drive<k>_<key> (k: the module id).
    for (std::size_t k = 0; k < plan.drives.size(); ++k) {
      const Drive& d = plan.drives[k];
      const std::string p = "drive" + std::to_string(k + 1) + "_";
      s.insert(s.end(), {{p + "limit_horizontal", d.limits.horizontal},
                         {p + "limit_vertical", d.limits.vertical},
                         {p + "servo_gain", d.servo.gain},
                         {p + "servo_max_speed", d.servo.max_speed},
                         {p + "servo_max_torque", d.servo.max_torque}});
    }
  }
  // The joints' settings: for alike modules their own (the robot's, unless every module overrides them).
  const JointLimitsConfig limits = plan.drives.empty() ? c.limits : plan.drives.front().limits;
  const ServoConfig servo = plan.drives.empty() ? c.servo : plan.drives.front().servo;
  s.insert(s.end(), {{"limit_horizontal", limits.horizontal},
                     {"limit_vertical", limits.vertical},
                     {"servo_gain", servo.gain},
                     {"servo_max_speed", servo.max_speed},
                     {"servo_max_torque", servo.max_torque},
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
