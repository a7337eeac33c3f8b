// What the simulator learns about the bus load by listening to it. On SocketCAN the plant's socket hears every
// frame but its own, so a port wrapper that counts what it sends and what it receives sees the whole bus:
//   BusTally     frames per message type and their worst-case bits, the same sums hal::InProcessBus keeps
//                (so an in-process run and a SocketCAN run of the same cycles report the same counts);
//   MonitoredPort<Port>  a hal::CanPort that feeds it and otherwise passes everything through.
// What the modules say about themselves (STATUS pages, SAMPLEs) the plant node keeps (plant_node.hpp,
// ModuleHeard), in both runners.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/can_port.hpp"
#include "hal/host/in_process_bus.hpp"
#include "protocol/bus_load.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/messages.hpp"

namespace vertebra::sim::hil {

class BusTally {
 public:
  void count(const protocol::CanFrame& frame) {
    ++stats_.frames;
    ++stats_.frames_by_type[static_cast<std::size_t>(protocol::classify(frame.id).type)];
    stats_.bits += protocol::worst_case_frame_bits(frame.length);
    stats_.unstuffed_bits += protocol::unstuffed_frame_bits(frame.length);
  }
  void reset() { stats_ = hal::BusStats{}; }
  const hal::BusStats& stats() const { return stats_; }

 private:
  hal::BusStats stats_;
};

template <hal::CanPort Port>
class MonitoredPort {
 public:
  MonitoredPort(Port& port, BusTally& tally) : port_(port), tally_(tally) {}

  hal::SendStatus send(const protocol::CanFrame& frame) {
    const hal::SendStatus s = port_.send(frame);
    if (s == hal::SendStatus::kOk) tally_.count(frame);
    return s;
  }
  bool receive(protocol::CanFrame& out) {
    if (!port_.receive(out)) return false;
    tally_.count(out);
    return true;
  }
  bool set_filters(const hal::CanFilter* filters, std::uint8_t count) { return port_.set_filters(filters, count); }
  hal::CanPortCounters counters() const { return port_.counters(); }

 private:
  Port& port_;
  BusTally& tally_;
};

}  // namespace vertebra::sim::hil
