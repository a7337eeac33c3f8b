// Module j's joint as a servo/encoder board on the bus: it takes the SENSOR frames about module j from its own
// CAN endpoint and sends MOTOR frames with module j's id when the app sets targets. The app sees only
// hal::JointIo, so it cannot tell this joint from a driver of a real one. Freestanding: the node image on the
// MCU uses it over the board's serial CAN link, and the host (hal/host/simulated_joint_io.hpp) over the
// in-process bus or SocketCAN.
#pragma once

#include <cmath>
#include <cstdint>

#include "hal/can_port.hpp"
#include "hal/joint_io.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/units.hpp"

namespace vertebra::hal {

struct BusJointCounters {
  std::uint32_t sensor_frames = 0;     // SENSOR frames about this module taken in
  std::uint32_t malformed_frames = 0;  // frames that passed the filter but did not decode as SENSOR(j)
  std::uint32_t motor_frames = 0;      // MOTOR frames sent (targets and limp)
  std::uint32_t send_failures = 0;
  std::uint32_t saturations = 0;       // targets clamped to the wire range (+/- pi)
  std::uint32_t invalid_targets = 0;   // NaN targets refused
};

template <CanPort Port>
class BusJointIo {
 public:
  // Keeps `port` (which this object then uses alone) and `module`; attach() must succeed before use.
  BusJointIo(Port& port, std::uint8_t module) : port_(&port), module_(module) {}

  // Installs the filter "SENSOR about `module`" on the port. False for a module id outside 1..kMaxModuleId or a
  // port that refuses the filter; the joint must not be used then.
  [[nodiscard]] bool attach() {
    const std::uint32_t id = protocol::make_id(protocol::MessageType::kSensor, module_);
    if (id == protocol::kInvalidId) return false;
    const CanFilter filter{id, protocol::kMaxStandardId};
    return port_->set_filters(&filter, 1);
  }

  // The latest SENSOR about this module (frames are taken from the port here, in arrival order).
  JointReading read() {
    CanFrame frame;
    bool fresh = false;
    while (port_->receive(frame)) {
      protocol::Sensor sensor;
      if (protocol::decode(frame, sensor).ok() && sensor.node == module_) {
        latest_ = sensor;
        valid_ = true;
        fresh = true;
        ++counters_.sensor_frames;
      } else {
        ++counters_.malformed_frames;
      }
    }
    JointReading reading;
    reading.valid = valid_;
    reading.fresh = fresh;
    if (valid_) {
      reading.horizontal = protocol::raw_to_angle(latest_.horizontal);
      reading.vertical = protocol::raw_to_angle(latest_.vertical);
      reading.has_bearing = latest_.bearing != protocol::kNoBearing;
      if (reading.has_bearing) reading.bearing = protocol::raw_to_angle(latest_.bearing);
      reading.cycle = latest_.cycle;
    }
    return reading;
  }

  JointStatus set_targets(const JointTargets& targets, std::uint32_t cycle) {
    if (std::isnan(targets.horizontal) || std::isnan(targets.vertical)) {
      ++counters_.invalid_targets;
      return JointStatus::kInvalid;
    }
    const auto horizontal = protocol::angle_to_raw(targets.horizontal);
    const auto vertical = protocol::angle_to_raw(targets.vertical);
    const JointStatus sent = send_motor(protocol::Motor{module_, protocol::cycle_low(cycle), horizontal.raw,
                                                        vertical.raw, false});
    if (sent != JointStatus::kOk) return sent;
    if (horizontal.saturated() || vertical.saturated()) {
      ++counters_.saturations;
      return JointStatus::kSaturated;
    }
    return JointStatus::kOk;
  }

  JointStatus limp(std::uint32_t cycle) {
    return send_motor(protocol::Motor{module_, protocol::cycle_low(cycle), 0, 0, true});
  }

  std::uint8_t module() const { return module_; }
  const BusJointCounters& counters() const { return counters_; }

 private:
  JointStatus send_motor(const protocol::Motor& motor) {
    CanFrame frame;
    if (!protocol::encode(motor, frame).ok()) {  // cannot happen: module id and ranges were checked
      ++counters_.send_failures;
      return JointStatus::kSendFailed;
    }
    if (port_->send(frame) != SendStatus::kOk) {
      ++counters_.send_failures;
      return JointStatus::kSendFailed;
    }
    ++counters_.motor_frames;
    return JointStatus::kOk;
  }

  Port* port_;
  std::uint8_t module_;
  protocol::Sensor latest_ = {};
  bool valid_ = false;
  BusJointCounters counters_ = {};
};

}  // namespace vertebra::hal
