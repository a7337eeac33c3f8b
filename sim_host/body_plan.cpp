#include "sim_host/body_plan.hpp"

#include <algorithm>

namespace vertebra::sim {
namespace {

ModuleConfig snake_segment(const SnakeConfig& s) {
  ModuleConfig m;
  m.length = s.segment_length;
  m.width = s.segment_width;
  m.height = s.segment_height;
  m.mass = s.segment_mass;
  m.gap = s.gap;
  m.joint = Attachment::kUniversal;
  m.legs = false;
  return m;
}

ModuleConfig multiped_module(const MultipedConfig& c) {
  ModuleConfig m;
  m.length = c.module_length;
  m.width = c.module_width;
  m.height = c.module_height;
  m.mass = c.module_mass;
  m.gap = c.gap;
  m.joint = Attachment::kRigid;
  m.legs = true;
  m.leg = {c.thigh_length, c.shin_length, c.leg_thickness, c.leg_mass};
  return m;
}

// The box and the legs; the attachment is compared separately (the head's is unused).
bool same_shape(const ModuleConfig& a, const ModuleConfig& b) {
  const bool same_legs = a.legs == b.legs && (!a.legs || (a.leg.thigh_length == b.leg.thigh_length &&
                                                          a.leg.shin_length == b.leg.shin_length &&
                                                          a.leg.thickness == b.leg.thickness &&
                                                          a.leg.mass == b.leg.mass));
  return a.length == b.length && a.width == b.width && a.height == b.height && a.mass == b.mass && same_legs;
}

// A drive with the settings of the module that owns its joints: its own where it overrides the robot's.
Drive settled(DriveKind kind, int module, const ModuleConfig& owner, const RobotConfig& config) {
  Drive d;
  d.kind = kind;
  d.module = module;
  d.limits.horizontal = owner.horizontal_limit.value_or(config.limits.horizontal);
  d.limits.vertical = owner.vertical_limit.value_or(config.limits.vertical);
  d.servo.gain = owner.servo_gain.value_or(config.servo.gain);
  d.servo.max_speed = owner.servo_max_speed.value_or(config.servo.max_speed);
  d.servo.max_torque = owner.servo_max_torque.value_or(config.servo.max_torque);
  d.axes_roll = d.kind == DriveKind::kSpineJoint ? owner.axes_roll : 0.0;
  return d;
}

bool same_settings(const Drive& a, const Drive& b) {
  return a.limits.horizontal == b.limits.horizontal && a.limits.vertical == b.limits.vertical &&
         a.servo.gain == b.servo.gain && a.servo.max_speed == b.servo.max_speed &&
         a.servo.max_torque == b.servo.max_torque && a.axes_roll == b.axes_roll;
}

std::string module_list(const std::vector<int>& modules) {
  std::string text;
  for (std::size_t i = 0; i < modules.size() && i < 4; ++i) {
    text += (i == 0 ? "" : ", ") + std::to_string(modules[i] + 1);
  }
  if (modules.size() > 4) text += ", ...";
  return text;
}

}  // namespace

BodyPlan body_plan(const RobotConfig& config) {
  BodyPlan plan;
  if (config.general()) {
    for (const ModuleConfig& entry : config.body.modules) {
      ModuleConfig one = entry;
      one.count = 1;
      for (int k = 0; k < entry.count; ++k) plan.modules.push_back(one);
    }
  } else if (config.kind == RobotKind::kSnake) {
    plan.modules.assign(static_cast<std::size_t>(std::max(config.snake.segments, 0)), snake_segment(config.snake));
  } else {
    plan.modules.assign(static_cast<std::size_t>(std::max(config.multiped.modules, 0)),
                        multiped_module(config.multiped));
  }
  const int n = static_cast<int>(plan.modules.size());
  for (int i = 0; i < n; ++i) {
    const bool joined_behind = i + 1 < n && plan.modules[static_cast<std::size_t>(i + 1)].joint == Attachment::kUniversal;
    if (plan.modules[static_cast<std::size_t>(i)].legs) {
      plan.drives.push_back(settled(DriveKind::kLegPair, i, plan.modules[static_cast<std::size_t>(i)], config));
    }
    if (joined_behind) {
      plan.drives.push_back(settled(DriveKind::kSpineJoint, i, plan.modules[static_cast<std::size_t>(i + 1)], config));
    }
    const bool starts_group = i == 0 || plan.modules[static_cast<std::size_t>(i)].joint == Attachment::kUniversal;
    if (starts_group) {
      plan.groups.push_back({i, i});
    } else {
      plan.groups.back().last = i;
    }
  }
  return plan;
}

int neuron_count(const RobotConfig& config) { return static_cast<int>(body_plan(config).drives.size()); }

Result<RobotKind> actuation(const BodyPlan& plan) {
  std::vector<int> joints;
  std::vector<int> legs;
  for (const Drive& d : plan.drives) (d.kind == DriveKind::kSpineJoint ? joints : legs).push_back(d.module);
  if (joints.empty() && legs.empty()) {
    return Error{"the body has nothing to drive: no module has legs and none is attached by a universal joint"};
  }
  if (!joints.empty() && !legs.empty()) {
    return Error{"the body drives both joints (behind modules " + module_list(joints) + ") and legs (of modules " +
                 module_list(legs) +
                 "): its modules share one output alphabet, so they must all drive joints (every module without "
                 "legs) or all drive legs (every joint rigid)"};
  }
  return joints.empty() ? RobotKind::kMultiped : RobotKind::kSnake;
}

bool uniform(const BodyPlan& plan) {
  for (std::size_t i = 1; i < plan.modules.size(); ++i) {
    const ModuleConfig& m = plan.modules[i];
    if (!same_shape(m, plan.modules.front())) return false;
    if (m.joint != plan.modules[1].joint || m.gap != plan.modules[1].gap) return false;
  }
  for (const Drive& d : plan.drives) {
    if (!same_settings(d, plan.drives.front())) return false;
  }
  return true;
}

}  // namespace vertebra::sim
