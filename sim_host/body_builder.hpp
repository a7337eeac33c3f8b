// Builds a robot's body (body_plan.hpp) in a World: its rigid bodies, their collision boxes, and the motorised
// universal joints, each following the command of the neuron that drives it.
//
// The modules lie in a straight line along -x from the head (its centre at x = 0), each box's low-friction
// direction along the body.
//
// Spine joints (the seed's snake): the universal joint between module i and the module behind it sits in the gap
// between them; its first axis is module i's z (the horizontal-plane angle h), its second axis is the next
// module's lateral axis (the vertical-plane angle v). h > 0 turns the module behind towards module i's +y (its
// left, seen from above with the head leading); v > 0 turns it upwards (+z).
//
// Legs (the seed's multiped): a leg is one rigid body of two boxes: the thigh, from the module's side straight
// outwards, and the shin, from the thigh's outer end down to the foot. It hangs on a universal joint at the
// module's side, at mid-height: axis 1 vertical (h, swing; h > 0 foot forwards), axis 2 along the body (v, lift;
// v > 0 foot up). Standing, the feet touch the ground and the modules are clear of it. A leg's low-friction
// direction is along its thigh, so on the anisotropic ground a foot slides sideways and grips forwards and
// backwards, as a foot with a passive wheel would.
//
// Counterphase: a neuron's command (h, v) drives its module's left leg to (h, v) and its right leg to (-h, -v),
// each in the leg's own convention. A zero-mean periodic leg cycle shifted by half a period is its negative, so
// this is exactly the seed's counterphase: while the left foot swings forwards in the air the right foot is
// pressed down and pushes backwards, so each module always has a foot in stance.
#pragma once

#include "sim_host/result.hpp"
#include "sim_host/robot_model.hpp"

namespace vertebra::sim {

// The config must be valid (validate()).
RobotModel build_body(World& world, const RobotConfig& config);

}  // namespace vertebra::sim
