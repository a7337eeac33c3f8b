// What the simulator learns about the bus by listening to it. On SocketCAN the plant's socket hears every
// frame but its own, so a port wrapper that counts what it sends and what it receives sees the whole bus:
//   BusTally     frames per message type and their worst-case bits, the same sums hal::InProcessBus keeps
//                (so an in-process run and a SocketCAN run of the same cycles report the same counts);
//   StatusBoard  each module's latest STATUS error pages (the counters a node publishes about itself);
//   MonitoredPort<Port>  a hal::CanPort that feeds both and otherwise passes everything through.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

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

// The latest STATUS error pages of modules 1..modules, as published on the bus.
class StatusBoard {
 public:
  explicit StatusBoard(int modules) : entries_(static_cast<std::size_t>(modules > 0 ? modules : 0)) {}

  void observe(const protocol::CanFrame& frame) {
    const protocol::Classified c = protocol::classify(frame.id);
    if (c.type != protocol::MessageType::kStatus || c.node < 1 || c.node > entries_.size()) return;
    Entry& e = entries_[c.node - 1u];
    protocol::StatusPage page;
    if (!protocol::status_page(frame, page).ok()) return;
    switch (page) {
      case protocol::StatusPage::kSummary: break;  // the plant node keeps the rule counts
      case protocol::StatusPage::kFrameErrors:
        e.has_frame = protocol::decode(frame, e.frame).ok() || e.has_frame;
        break;
      case protocol::StatusPage::kLearningErrors:
        e.has_learning = protocol::decode(frame, e.learning).ok() || e.has_learning;
        break;
      case protocol::StatusPage::kIoErrors:
        e.has_io = protocol::decode(frame, e.io).ok() || e.has_io;
        break;
    }
  }

  // The counters module `module` last published (keys only for the pages heard).
  nlohmann::json counters(int module) const {
    nlohmann::json out = nlohmann::json::object();
    if (module < 1 || static_cast<std::size_t>(module) > entries_.size()) return out;
    const Entry& e = entries_[static_cast<std::size_t>(module - 1)];
    if (e.has_frame) {
      out["malformed_frames"] = e.frame.malformed_frames;
      out["unknown_frames"] = e.frame.unknown_frames;
      out["receive_overruns"] = e.frame.receive_overruns;
    }
    if (e.has_learning) {
      out["missing_rewards"] = e.learning.missing_rewards;
      out["missing_samples"] = e.learning.missing_samples;
      out["table_overflows"] = e.learning.table_overflows;
    }
    if (e.has_io) {
      out["send_failures"] = e.io.send_failures;
      out["late_frames"] = e.io.late_frames;
    }
    return out;
  }

 private:
  struct Entry {
    protocol::StatusFrameErrors frame;
    protocol::StatusLearningErrors learning;
    protocol::StatusIoErrors io;
    bool has_frame = false;
    bool has_learning = false;
    bool has_io = false;
  };
  std::vector<Entry> entries_;
};

template <hal::CanPort Port>
class MonitoredPort {
 public:
  MonitoredPort(Port& port, BusTally& tally, StatusBoard& board) : port_(port), tally_(tally), board_(board) {}

  hal::SendStatus send(const protocol::CanFrame& frame) {
    const hal::SendStatus s = port_.send(frame);
    if (s == hal::SendStatus::kOk) tally_.count(frame);
    return s;
  }
  bool receive(protocol::CanFrame& out) {
    if (!port_.receive(out)) return false;
    tally_.count(out);
    board_.observe(out);
    return true;
  }
  bool set_filters(const hal::CanFilter* filters, std::uint8_t count) { return port_.set_filters(filters, count); }
  hal::CanPortCounters counters() const { return port_.counters(); }

 private:
  Port& port_;
  BusTally& tally_;
  StatusBoard& board_;
};

}  // namespace vertebra::sim::hil
