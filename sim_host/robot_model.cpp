#include "sim_host/robot_model.hpp"

#include "sim_host/world.hpp"

namespace vertebra::sim {

int make_body(RobotModel& model, World& world, std::string name, Vec3 reference, const std::vector<BoxSpec>& boxes,
              double mass) {
  double volume = 0.0;
  Vec3 centre;
  for (const BoxSpec& box : boxes) {
    const double v = box.size.x * box.size.y * box.size.z;
    volume += v;
    centre = centre + v * box.centre;
  }
  centre = (1.0 / volume) * centre;

  dBodyID body = dBodyCreate(world.id());
  const Vec3 origin = reference + centre;
  dBodySetPosition(body, origin.x, origin.y, origin.z);

  dMass total;
  dMassSetZero(&total);
  const int index = static_cast<int>(model.bodies.size());
  for (const BoxSpec& box : boxes) {
    const Vec3 offset = box.centre - centre;
    dMass part;
    dMassSetBoxTotal(&part, mass * (box.size.x * box.size.y * box.size.z) / volume, box.size.x, box.size.y,
                     box.size.z);
    dMassTranslate(&part, offset.x, offset.y, offset.z);
    dMassAdd(&total, &part);

    dGeomID geom = dCreateBox(nullptr, box.size.x, box.size.y, box.size.z);
    dGeomSetBody(geom, body);
    dGeomSetOffsetPosition(geom, offset.x, offset.y, offset.z);
    world.add_collider(geom, box.long_axis);
    model.shapes.push_back({index, box.size, offset, Quat{}});
  }
  // The parts' centre is the origin by construction; clear the rounding left by the sums.
  dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
  total.c[0] = total.c[1] = total.c[2] = 0.0;
  dBodySetMass(body, &total);

  model.bodies.push_back({body, std::move(name), mass});
  model.total_mass += mass;
  return index;
}

dJointID make_universal(World& world, const RobotModel& model, int a, int b, Vec3 anchor, Vec3 axis1, Vec3 axis2,
                        const JointLimitsConfig& limits) {
  dJointID joint = dJointCreateUniversal(world.id(), nullptr);
  dJointAttach(joint, model.bodies[static_cast<std::size_t>(a)].id, model.bodies[static_cast<std::size_t>(b)].id);
  dJointSetUniversalAnchor(joint, anchor.x, anchor.y, anchor.z);
  dJointSetUniversalAxis1(joint, axis1.x, axis1.y, axis1.z);
  dJointSetUniversalAxis2(joint, axis2.x, axis2.y, axis2.z);
  dJointSetUniversalParam(joint, dParamLoStop, -limits.horizontal);
  dJointSetUniversalParam(joint, dParamHiStop, limits.horizontal);
  dJointSetUniversalParam(joint, dParamLoStop2, -limits.vertical);
  dJointSetUniversalParam(joint, dParamHiStop2, limits.vertical);
  dJointSetUniversalParam(joint, dParamFMax, 0.0);
  dJointSetUniversalParam(joint, dParamFMax2, 0.0);
  return joint;
}

}  // namespace vertebra::sim
