// The seed's multiped: N identical modules joined stiffly into one trunk along -x from the head module (centre at
// x = 0), each with an L-shaped leg on its left (+y) and its right (-y) side. The stiff joints are modelled
// exactly, as one rigid trunk body made of N boxes (ODE's fixed joints would sag under QuickStep).
//
// A leg is one rigid body of two boxes: the thigh, from the module's side straight outwards, and the shin, from
// the thigh's outer end down to the foot. It hangs on a universal joint at the module's side, at mid-height: axis 1
// vertical (h, swing forwards/backwards), axis 2 along the body (v, lift). Standing, the feet touch the ground and
// the trunk is clear of it. A leg's low-friction direction is along its thigh (outwards), so on the anisotropic
// ground a foot slides sideways and grips forwards and backwards, as a foot with a passive wheel would.
//
// Counterphase: module i's command (h, v) drives its left leg to (h, v) and its right leg to (-h, -v), each in the
// leg's own convention (h > 0 foot forwards, v > 0 foot up). A zero-mean periodic leg cycle shifted by half a
// period is its negative, so this is exactly the seed's counterphase: while the left foot swings forwards in the
// air the right foot is pressed down and pushes backwards, so each module always has a foot in stance.
#pragma once

#include "sim_host/robot_model.hpp"

namespace vertebra::sim {

RobotModel build_multiped(World& world, const RobotConfig& config);

}  // namespace vertebra::sim
