// The CAN port the module firmware sees. Static polymorphism (as modm does it): the node is a template over a
// type satisfying `CanPort`, so the same app code runs over the in-process bus, SocketCAN, or an MCU's CAN
// peripheral with no virtual calls and no host header in the firmware build.
#pragma once

#include <concepts>
#include <cstdint>

#include "protocol/can_frame.hpp"

namespace vertebra::hal {

using protocol::CanFrame;

enum class SendStatus : std::uint8_t {
  kOk,          // queued for transmission
  kQueueFull,   // transmit queue full: the frame was not sent (counted by the port)
  kBusOff,      // the controller is bus-off or the interface is down
  kInvalid,     // the frame is malformed (identifier or length out of range)
};

// An acceptance filter: a received frame passes when (frame.id & mask) == (id & mask).
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;  // mask 0 accepts every frame
};

// Counters every port keeps; exposed in the node's STATUS.
struct CanPortCounters {
  std::uint32_t sent = 0;
  std::uint32_t received = 0;
  std::uint32_t send_dropped = 0;     // frames not sent (queue full, bus off)
  std::uint32_t receive_overruns = 0; // frames lost because the receive queue was full
  std::uint32_t bus_errors = 0;       // error frames / controller errors seen
};

// send():    non-blocking; never waits for the bus.
// receive(): non-blocking; returns true and fills `out` when a frame that passes the filters is waiting.
// set_filters(): replaces the acceptance filters (at most the port's capacity; returns false if too many, and
//                then the previous filters stay in force). A frame passes when ANY filter accepts it.
//                count == 0 accepts every frame: that is also the state of a freshly opened port. (A kernel
//                CAN_RAW_FILTER list of length 0 receives nothing, so a SocketCAN port installs {0, 0} for it.)
template <class Port>
concept CanPort = requires(Port& port, const CanFrame& frame, CanFrame& out, const CanFilter* filters,
                           std::uint8_t count) {
  { port.send(frame) } -> std::same_as<SendStatus>;
  { port.receive(out) } -> std::same_as<bool>;
  { port.set_filters(filters, count) } -> std::same_as<bool>;
  { port.counters() } -> std::convertible_to<CanPortCounters>;
};

}  // namespace vertebra::hal
