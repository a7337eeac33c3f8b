#include "sim_host/multiped.hpp"

#include <string>
#include <vector>

#include "sim_host/world.hpp"

namespace vertebra::sim {

RobotModel build_multiped(World& world, const RobotConfig& config) {
  const MultipedConfig& m = config.multiped;
  RobotModel model;
  model.kind = RobotKind::kMultiped;
  const double pitch = m.module_length + m.gap;
  // The joint axes are at mid-height of the modules; the feet reach shin_length below them to the ground.
  const double z = m.shin_length;

  std::vector<BoxSpec> trunk;
  for (int i = 0; i < m.modules; ++i) {
    trunk.push_back({{m.module_length, m.module_width, m.module_height}, {-i * pitch, 0.0, 0.0}, {1, 0, 0}});
  }
  const double trunk_mass = m.modules * m.module_mass;
  const int trunk_body = make_body(model, world, "trunk", {0.0, 0.0, z}, trunk, trunk_mass);

  const double t = m.leg_thickness;
  const double shin_height = m.shin_length + t / 2.0;
  for (int i = 0; i < m.modules; ++i) {
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;  // left (+y), right (-y)
      const Vec3 pivot{-i * pitch, s * m.module_width / 2.0, z};
      const std::vector<BoxSpec> leg = {
          {{t, m.thigh_length, t}, {0.0, s * m.thigh_length / 2.0, 0.0}, {0, 1, 0}},
          {{t, t, shin_height}, {0.0, s * (m.thigh_length - t / 2.0), t / 2.0 - shin_height / 2.0}, {0, 1, 0}},
      };
      const std::string name = "leg" + std::to_string(i + 1) + (side == 0 ? "L" : "R");
      const int leg_body = make_body(model, world, name, pivot, leg, m.leg_mass);
      // Angles are the trunk's rotation relative to the leg (ODE's convention); these axes make h > 0 swing the
      // foot forwards and v > 0 lift it on either side.
      const Vec3 axis1{0.0, 0.0, s};
      const Vec3 axis2{-s, 0.0, 0.0};
      dJointID joint = make_universal(world, model, trunk_body, leg_body, pivot, axis1, axis2, config.limits);
      model.actuators.push_back({joint, i, side == 0 ? 1.0 : -1.0, name});
    }
  }
  model.command_count = m.modules;
  model.head_body = trunk_body;
  model.tail_body = trunk_body;
  model.heading_body = trunk_body;
  model.body_length = m.modules * m.module_length + (m.modules - 1) * m.gap;
  return model;
}

}  // namespace vertebra::sim
