// Module j's joint in simulation: hal::BusJointIo (a servo/encoder board on the bus: SENSOR frames about module
// j in, MOTOR frames out) on a host port, throwing where the freestanding class returns false.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "hal/bus_joint_io.hpp"
#include "hal/can_port.hpp"
#include "hal/host/in_process_bus.hpp"
#include "hal/joint_io.hpp"
#include "protocol/ids.hpp"

namespace vertebra::hal {

using SimulatedJointCounters = BusJointCounters;

// hal::BusJointIo with the host's error handling: a joint that cannot attach throws instead of returning false.
template <CanPort Port = InProcessPort>
class SimulatedJointIo : public BusJointIo<Port> {
 public:
  // Installs the filter "SENSOR about `module`" on `port`, which this object then uses alone.
  // Throws std::invalid_argument for a module id outside 1..kMaxModuleId or a port refusing the filter.
  SimulatedJointIo(Port& port, std::uint8_t module) : BusJointIo<Port>(port, module) {
    if (!protocol::is_module_id(module)) {
      throw std::invalid_argument("SimulatedJointIo: module id " + std::to_string(module) + " is outside 1.." +
                                  std::to_string(protocol::kMaxModuleId));
    }
    if (!this->attach()) throw std::invalid_argument("SimulatedJointIo: the port refused the SENSOR filter");
  }
};

// A simulated joint for `module` on its own new endpoint of `bus`.
inline SimulatedJointIo<InProcessPort> attach_simulated_joint(InProcessBus& bus, std::uint8_t module,
                                                              std::size_t queue_capacity = 16) {
  if (!protocol::is_module_id(module)) {
    throw std::invalid_argument("attach_simulated_joint: module id " + std::to_string(module) +
                                " is outside 1.." + std::to_string(protocol::kMaxModuleId));
  }
  return SimulatedJointIo<InProcessPort>(bus.attach(queue_capacity), module);
}

static_assert(JointIo<SimulatedJointIo<InProcessPort>>);

}  // namespace vertebra::hal
