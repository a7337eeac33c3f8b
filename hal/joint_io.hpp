// The joint of this module as the firmware sees it: measured angles (with the cycle they belong to) and
// position targets. On a real module it is the servo/encoder driver; in simulation (hal/host/
// simulated_joint_io.hpp) it talks SENSOR and MOTOR frames to the plant, and the app cannot tell the difference.
#pragma once

#include <concepts>
#include <cstdint>

namespace vertebra::hal {

// Angles in radians: horizontal (yaw) and vertical (pitch) of the module's joint or leg, and the goal bearing
// the module's IMU or compass gives with them (where the robot's goal lies, seen from the body's heading,
// counterclockwise, in [-pi, pi]; has_bearing false on a module without one).
struct JointReading {
  float horizontal = 0.0f;
  float vertical = 0.0f;
  std::uint16_t cycle = 0;  // low 16 bits of the control cycle the measurement belongs to
  bool valid = false;       // false until a first measurement arrived; then the angles are the latest one's
  bool fresh = false;       // a new measurement arrived since the previous read()
  float bearing = 0.0f;     // rad; meaningful when has_bearing
  bool has_bearing = false;
};

struct JointTargets {
  float horizontal = 0.0f;
  float vertical = 0.0f;
};

enum class JointStatus : std::uint8_t {
  kOk,
  kSaturated,   // applied, but a target was outside the joint's range and was clamped (counted)
  kInvalid,     // a target was NaN: nothing applied (counted)
  kSendFailed,  // the command could not be passed on (e.g. CAN transmit queue full; counted)
};

// read():                 the latest measurement; never blocks.
// set_targets(t, cycle):  position targets decided in control cycle `cycle`.
template <class J>
concept JointIo = requires(J& io, const JointTargets& targets, std::uint32_t cycle) {
  { io.read() } -> std::same_as<JointReading>;
  { io.set_targets(targets, cycle) } -> std::same_as<JointStatus>;
};

}  // namespace vertebra::hal
