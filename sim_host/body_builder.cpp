#include "sim_host/body_builder.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim_host/body_plan.hpp"
#include "sim_host/world.hpp"

namespace vertebra::sim {
namespace {

// Each module's centre along x. While the modules from the head are alike, as i times one pitch rather than
// as a running sum, which rounds differently: the seed's bodies are then built bit for bit as their measured
// reference gaits were.
std::vector<double> stations(const std::vector<ModuleConfig>& modules) {
  std::vector<double> x(modules.size(), 0.0);
  bool alike = true;
  for (std::size_t i = 1; i < modules.size(); ++i) {
    const ModuleConfig& before = modules[i - 1];
    const ModuleConfig& m = modules[i];
    alike = alike && m.length == modules[0].length && (i == 1 || m.gap == modules[1].gap);
    const double pitch = modules[0].length + modules[1].gap;
    x[i] = alike ? -static_cast<int>(i) * pitch : x[i - 1] - before.length / 2.0 - m.gap - m.length / 2.0;
  }
  return x;
}

// The height of the modules' mid-plane: on the ground for a body without legs, held up by the shins otherwise.
double mid_height(const std::vector<ModuleConfig>& modules) {
  double legs = 0.0;
  double boxes = 0.0;
  for (const ModuleConfig& m : modules) {
    if (m.legs) legs = std::max(legs, m.leg.shin_length);
    boxes = std::max(boxes, m.height / 2.0);
  }
  return legs > 0.0 ? legs : boxes;
}

// The mass of a group of modules: a product when they are alike (the seed's multiped's trunk, bit for bit).
double group_mass(const std::vector<ModuleConfig>& modules, const BodyPlan::Group& g) {
  bool alike = true;
  double sum = 0.0;
  for (int i = g.first; i <= g.last; ++i) {
    alike = alike && modules[static_cast<std::size_t>(i)].mass == modules[static_cast<std::size_t>(g.first)].mass;
    sum += modules[static_cast<std::size_t>(i)].mass;
  }
  return alike ? (g.last - g.first + 1) * modules[static_cast<std::size_t>(g.first)].mass : sum;
}

// Tail end to head end when straight; for alike modules in the seed's form, n lengths and n - 1 gaps.
double body_length(const BodyPlan& plan) {
  const std::vector<ModuleConfig>& modules = plan.modules;
  const int n = static_cast<int>(modules.size());
  if (n == 0) return 0.0;
  if (uniform(plan)) return n * modules[0].length + (n - 1) * (n > 1 ? modules[1].gap : 0.0);
  double length = 0.0;
  for (std::size_t i = 0; i < modules.size(); ++i) length += modules[i].length + (i > 0 ? modules[i].gap : 0.0);
  return length;
}

std::string group_name(const BodyPlan& plan, const BodyPlan::Group& g) {
  if (plan.groups.size() == 1) return "trunk";
  if (g.first == g.last) return "segment" + std::to_string(g.first + 1);
  return "modules" + std::to_string(g.first + 1) + "-" + std::to_string(g.last + 1);
}

}  // namespace

RobotModel build_body(World& world, const RobotConfig& config) {
  const BodyPlan plan = body_plan(config);
  const std::vector<ModuleConfig>& modules = plan.modules;
  const std::vector<double> x = stations(modules);
  const double z = mid_height(modules);

  RobotModel model;
  model.kind = config.kind;
  std::vector<int> body_of(modules.size(), 0);
  for (const BodyPlan::Group& g : plan.groups) {
    std::vector<BoxSpec> boxes;
    const double origin = x[static_cast<std::size_t>(g.first)];
    for (int i = g.first; i <= g.last; ++i) {
      const ModuleConfig& m = modules[static_cast<std::size_t>(i)];
      boxes.push_back({{m.length, m.width, m.height}, {x[static_cast<std::size_t>(i)] - origin, 0.0, 0.0}, {1, 0, 0}});
    }
    const int body = make_body(model, world, group_name(plan, g), {origin, 0.0, z}, boxes, group_mass(modules, g));
    for (int i = g.first; i <= g.last; ++i) body_of[static_cast<std::size_t>(i)] = body;
  }

  for (std::size_t neuron = 0; neuron < plan.drives.size(); ++neuron) {
    const Drive& d = plan.drives[neuron];
    if (d.kind != DriveKind::kLegPair) continue;
    const ModuleConfig& m = modules[static_cast<std::size_t>(d.module)];
    const LegConfig& leg = m.leg;
    const double t = leg.thickness;
    const double shin_height = leg.shin_length + t / 2.0;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;  // left (+y), right (-y)
      const Vec3 pivot{x[static_cast<std::size_t>(d.module)], s * m.width / 2.0, z};
      const std::vector<BoxSpec> boxes = {
          {{t, leg.thigh_length, t}, {0.0, s * leg.thigh_length / 2.0, 0.0}, {0, 1, 0}},
          {{t, t, shin_height}, {0.0, s * (leg.thigh_length - t / 2.0), t / 2.0 - shin_height / 2.0}, {0, 1, 0}},
      };
      const std::string name = "leg" + std::to_string(d.module + 1) + (side == 0 ? "L" : "R");
      const int leg_body = make_body(model, world, name, pivot, boxes, leg.mass);
      // Angles are the module's rotation relative to the leg (ODE's convention); these axes make h > 0 swing the
      // foot forwards and v > 0 lift it on either side.
      dJointID joint = make_universal(world, model, body_of[static_cast<std::size_t>(d.module)], leg_body, pivot,
                                      {0.0, 0.0, s}, {-s, 0.0, 0.0}, d.limits);
      model.actuators.push_back({joint, static_cast<int>(neuron), side == 0 ? 1.0 : -1.0, name, d.servo});
    }
  }

  for (std::size_t neuron = 0; neuron < plan.drives.size(); ++neuron) {
    const Drive& d = plan.drives[neuron];
    if (d.kind != DriveKind::kSpineJoint) continue;
    const auto i = static_cast<std::size_t>(d.module);
    const Vec3 anchor{x[i] - modules[i].length / 2.0 - modules[i + 1].gap / 2.0, 0.0, z};
    // ODE measures a universal joint's angles as body 1's rotation relative to body 2; with body 1 on the head
    // side, axis1 = +z and axis2 = -y give the conventions above.
    // axes_roll turns both axes about the body's x axis (exactly the seed's axes when it is 0).
    const double c = std::cos(d.axes_roll);
    const double r = std::sin(d.axes_roll);
    const Vec3 axis1 = d.axes_roll == 0.0 ? Vec3{0, 0, 1} : Vec3{0.0, -r, c};
    const Vec3 axis2 = d.axes_roll == 0.0 ? Vec3{0, -1, 0} : Vec3{0.0, -c, -r};
    dJointID joint = make_universal(world, model, body_of[i], body_of[i + 1], anchor, axis1, axis2, d.limits);
    model.actuators.push_back(
        {joint, static_cast<int>(neuron), 1.0, "joint" + std::to_string(d.module + 1), d.servo});
  }

  model.command_count = static_cast<int>(plan.drives.size());
  for (const Drive& d : plan.drives) model.command_limits.push_back(d.limits);
  model.head_body = 0;
  model.tail_body = body_of.empty() ? 0 : body_of.back();
  // A single rigid body heads along its own x axis; a jointed one from its tail to its head.
  model.heading_body = plan.groups.size() == 1 ? 0 : -1;
  model.body_length = body_length(plan);
  return model;
}

}  // namespace vertebra::sim
