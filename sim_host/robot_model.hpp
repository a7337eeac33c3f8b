// What the body builder (body_builder.hpp) leaves in a World: its rigid bodies, their collision boxes, and
// the motorised universal joints with the command each one follows. Plant drives it; nothing outside sim_host
// sees these ODE handles.
//
// Angle conventions (the builder sets its joint axes so that ODE's angles follow them):
//   spine joint between module i (head side) and i+1:  h > 0 turns module i+1 towards module i's +y
//     (its left, seen from above with the head leading); v > 0 turns module i+1 upwards (+z).
//   each leg: h > 0 swings the foot forwards (towards the head); v > 0 lifts the foot.
#pragma once

#include <string>
#include <vector>

#include <ode/ode.h>

#include "sim_host/robot_config.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::sim {

class World;

struct BodyPart {
  dBodyID id = nullptr;
  std::string name;
  double mass = 0.0;  // kg
};

// A collision (and render) box fixed to a body: full edge lengths, centre offset in the body frame.
struct BoxShape {
  int body = 0;
  Vec3 size;
  Vec3 offset;
  Quat rotation;  // in the body frame (identity for every box the builders make)
};

// One motorised universal joint. It follows command `command` multiplied by `phase`: +1 for the joint the command
// names, -1 for a multiped's right leg, which moves in counterphase (see body_builder.hpp).
struct Actuator {
  dJointID joint = nullptr;
  int command = 0;
  double phase = 1.0;
  std::string name;
  ServoConfig servo;  // its motors' servo (the robot's, or its module's own)
};

struct RobotModel {
  RobotKind kind = RobotKind::kSnake;
  std::vector<BodyPart> bodies;
  std::vector<BoxShape> shapes;
  std::vector<Actuator> actuators;
  int command_count = 0;  // joints a controller commands
  std::vector<JointLimitsConfig> command_limits;  // each command's joint stops, which its targets are clamped to
  int head_body = 0;
  int tail_body = 0;
  // When >= 0, the heading is this body's x axis (a rigid trunk); otherwise it is tail-to-head.
  int heading_body = -1;
  double body_length = 0.0;  // m, tail end to head end when straight
  double total_mass = 0.0;   // kg
};

// A box for make_body(): size, centre relative to the body's reference point, and the direction (body frame) of
// low anisotropic friction.
struct BoxSpec {
  Vec3 size;
  Vec3 centre;
  Vec3 long_axis{1.0, 0.0, 0.0};
};

// Creates one rigid body made of `boxes`, of total `mass` spread by volume, with its reference point at
// `reference` (world). The body's origin is put at the boxes' centre of mass, as ODE requires. Registers every
// box with the world as a ground collider. Returns the body's index in `model.bodies`.
int make_body(RobotModel& model, World& world, std::string name, Vec3 reference, const std::vector<BoxSpec>& boxes,
              double mass);

// A motorised universal joint between bodies a (axis1 fixed to it) and b (axis2 fixed to it), anchored at
// `anchor` (world), with stops at +/- the configured limits.
dJointID make_universal(World& world, const RobotModel& model, int a, int b, Vec3 anchor, Vec3 axis1, Vec3 axis2,
                        const JointLimitsConfig& limits);

}  // namespace vertebra::sim
