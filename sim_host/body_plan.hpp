// A robot's body as one list of modules, whichever form the robot file used, and what follows from its structure:
// which modules are one rigid body, and which actuator each neuron drives (the wiring).
//
// A module is attached to the one before it by a motorised universal joint or rigidly. Modules joined rigidly are
// one rigid body (ODE's fixed joints would sag under QuickStep). The actuators are, from the head: a module's leg
// pair, then the universal joint behind it. Each actuator is one jointed module of the firmware, with one neuron
// (module id = its index + 1), and each neuron's feeder is the one before it (firmware/app/robot_profile.hpp), so
// the chain of actuators is the chain of the neural circuit. A snake of N segments has N - 1 neurons, one per
// joint; a multiped one per leg pair. A module with neither (a rigid module without legs) has no neuron.
//
// All of a body's actuators must be of one kind, joints or leg pairs: the modules share one output alphabet
// (robot_profile.hpp), whose targets mean a joint's bend for one and a leg's swing and lift for the other.
#pragma once

#include <string>
#include <vector>

#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

enum class DriveKind { kSpineJoint, kLegPair };

// What one neuron drives: the universal joint between `module` and `module + 1`, or `module`'s two legs, with
// the joint settings that apply to it (the module behind's for a spine joint, the module's own for legs).
struct Drive {
  DriveKind kind = DriveKind::kSpineJoint;
  int module = 0;  // 0-based, from the head
  JointLimitsConfig limits;
  ServoConfig servo;
  double axes_roll = 0.0;  // rad, spine joints only
};

struct BodyPlan {
  std::vector<ModuleConfig> modules;  // one entry per module (count 1), from the head
  std::vector<Drive> drives;          // one per neuron, in module id order
  // The rigid bodies: each is a run of modules joined rigidly, [first, last], from the head.
  struct Group {
    int first = 0;
    int last = 0;
  };
  std::vector<Group> groups;
};

// The body of `config`: its [[robot.module]] list, or the snake or multiped shorthand expanded into one.
BodyPlan body_plan(const RobotConfig& config);

// Neurons the body needs: one per actuator.
int neuron_count(const RobotConfig& config);

// What the body's actuators are (RobotConfig::kind for a general body); an Error when they are of both kinds or
// there are none, naming the modules.
Result<RobotKind> actuation(const BodyPlan& plan);

// Whether every module is the same box with the same attachment and legs (the seed's snake and multiped): such
// a body is measured against the reference speeds of its shorthand's keys (body_signature.hpp).
bool uniform(const BodyPlan& plan);

}  // namespace vertebra::sim
