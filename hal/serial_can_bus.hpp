// A CAN bus reached over a serial line in SLCAN framing (protocol/slcan.hpp): the module plays the USB-CAN
// adapter, and the host attaches its serial port with `slcand` as an slcanN interface. On the module, the bus
// has a few local endpoints (the node's own port, its joint's), each a hal::CanPort with its own acceptance
// filters and receive queue, as SocketCAN gives each socket on one interface:
// - a frame received on the line goes to every endpoint whose filters accept it;
// - a frame an endpoint sends goes out on the line and to every *other* endpoint whose filters accept it (the
//   kernel's local loopback: a socket hears what other sockets on its interface send, never its own frames).
// The adapter side of the protocol: "O" opens the channel, "C" closes it; frames are carried only while it is
// open (a closed adapter refuses a frame line with BEL and sends nothing); every command gets '\r' (OK) or '\a'
// (error) back, frames get no reply. What the line delivers that is not a standard data frame (a malformed
// line, an extended or remote frame) is counted and dropped.
//
// Nothing is lost inside the bus: when an endpoint's queue is full the bus stops taking bytes off the line
// (they wait in the serial driver, which in turn stops the sender) until that endpoint has read its queue.
// Freestanding: the Serial type is the board's (an interrupt-fed ring on the MCU, a buffer in the tests).
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "hal/can_port.hpp"
#include "protocol/slcan.hpp"

namespace vertebra::hal {

// A byte-oriented serial line: read_byte() is non-blocking (false when nothing is waiting); write() sends all
// `size` bytes or reports false (counted by the bus as a frame or reply not sent).
template <class S>
concept SerialLine = requires(S& serial, std::uint8_t& byte, const char* data, std::size_t size) {
  { serial.read_byte(byte) } -> std::same_as<bool>;
  { serial.write(data, size) } -> std::same_as<bool>;
};

// What the bus saw on the line, beyond each endpoint's CanPortCounters.
struct SerialCanCounters {
  std::uint32_t bytes_in = 0;         // bytes taken off the line
  std::uint32_t bytes_out = 0;        // bytes written to the line (frames and replies)
  std::uint32_t frames_in = 0;        // standard data frames received on the line
  std::uint32_t frames_out = 0;       // frames sent on the line
  std::uint32_t commands = 0;         // adapter commands answered OK
  std::uint32_t refused_commands = 0; // commands answered with BEL (e.g. a bit rate change while open)
  std::uint32_t unusable_lines = 0;   // malformed lines, extended and remote frames: counted and dropped
  std::uint32_t closed_drops = 0;     // frames not carried because the channel was closed (both directions)
  std::uint32_t write_failures = 0;   // writes the line refused
};

template <SerialLine Serial, std::size_t kEndpoints, std::size_t kQueueDepth = 32, std::size_t kMaxFilters = 4>
class SerialCanBus {
  static_assert(kEndpoints >= 1 && kEndpoints <= 8);
  static_assert(kQueueDepth >= 1 && kQueueDepth <= 1024);

 public:
  class Port {
   public:
    SendStatus send(const CanFrame& frame) { return bus_->transmit(index_, frame); }

    bool receive(CanFrame& out) {
      if (count_ == 0 && !bus_->refill(*this)) return false;
      out = queue_[head_];
      head_ = (head_ + 1) % kQueueDepth;
      --count_;
      ++counters_.received;
      return true;
    }

    bool set_filters(const CanFilter* filters, std::uint8_t count) {
      if (count > kMaxFilters || (count > 0 && filters == nullptr)) return false;
      for (std::uint8_t i = 0; i < count; ++i) filters_[i] = filters[i];
      filter_count_ = count;
      return true;
    }

    const CanPortCounters& counters() const { return counters_; }
    std::size_t queued() const { return count_; }

   private:
    friend class SerialCanBus;

    bool accepts(const CanFrame& frame) const {
      if (filter_count_ == 0) return true;
      for (std::uint8_t i = 0; i < filter_count_; ++i) {
        if ((frame.id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) return true;
      }
      return false;
    }
    bool full() const { return count_ == kQueueDepth; }
    void push(const CanFrame& frame) {
      if (full()) {  // not reached from the line (pump() stops first); a local sender's frame is lost
        ++counters_.receive_overruns;
        return;
      }
      queue_[(head_ + count_) % kQueueDepth] = frame;
      ++count_;
    }

    SerialCanBus* bus_ = nullptr;
    std::size_t index_ = 0;
    std::array<CanFrame, kQueueDepth> queue_{};
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    std::array<CanFilter, kMaxFilters> filters_{};
    std::uint8_t filter_count_ = 0;
    CanPortCounters counters_{};
  };

  explicit SerialCanBus(Serial& serial) : serial_(&serial) {
    for (std::size_t i = 0; i < kEndpoints; ++i) {
      ports_[i].bus_ = this;
      ports_[i].index_ = i;
    }
  }
  SerialCanBus(const SerialCanBus&) = delete;
  SerialCanBus& operator=(const SerialCanBus&) = delete;
  ~SerialCanBus() = default;

  // Endpoint i, 0 <= i < kEndpoints (out of range: the last one; the index is a compile-time choice of the
  // board, so this only keeps a mistake defined).
  Port& port(std::size_t i) { return ports_[i < kEndpoints ? i : kEndpoints - 1]; }

  // Takes bytes off the line until it is empty or an endpoint's queue is full. Every endpoint's receive() calls
  // this when its queue is empty; a board may call it too.
  void pump() {
    while (!any_full()) {
      std::uint8_t byte = 0;
      if (!serial_->read_byte(byte)) return;
      ++counters_.bytes_in;
      handle(decoder_.push(static_cast<char>(byte)));
    }
  }

  bool open() const { return open_; }
  const SerialCanCounters& counters() const { return counters_; }
  const protocol::slcan::DecoderCounters& decoder_counters() const { return decoder_.counters(); }

 private:
  // Pumps the line for an endpoint whose queue is empty; true when a frame has come for it.
  bool refill(const Port& p) {
    pump();
    return p.count_ > 0;
  }

  bool any_full() const {
    for (const Port& p : ports_) {
      if (p.full()) return true;
    }
    return false;
  }

  void handle(const protocol::slcan::Event& event) {
    using protocol::slcan::EventKind;
    switch (event.kind) {
      case EventKind::kNone:
      case EventKind::kEmptyLine:
      case EventKind::kBell:
        return;
      case EventKind::kFrame:
        if (!open_) {
          ++counters_.closed_drops;
          reply(protocol::slcan::kReplyError);
          return;
        }
        ++counters_.frames_in;
        for (Port& p : ports_) {
          if (p.accepts(event.frame)) p.push(event.frame);
        }
        return;
      case EventKind::kCommand:
        reply(command(event.command) ? protocol::slcan::kReplyOk : protocol::slcan::kReplyError);
        return;
      default:  // malformed lines, extended and remote frames
        ++counters_.unusable_lines;
        for (Port& p : ports_) ++p.counters_.bus_errors;
        reply(protocol::slcan::kReplyError);
        return;
    }
  }

  // Carries out an adapter command; false for one this adapter refuses.
  bool command(const protocol::slcan::Command& c) {
    using protocol::slcan::CommandKind;
    bool ok = true;
    switch (c.kind) {
      case CommandKind::kOpen: open_ = true; break;
      case CommandKind::kClose: open_ = false; break;
      // The bit rate is the bus's, not the line's: accepted while closed, as an adapter does.
      case CommandKind::kBitrate:
      case CommandKind::kBitTiming:
      case CommandKind::kTimestamps: ok = !open_ && (c.kind != CommandKind::kTimestamps || c.argument == 0); break;
      case CommandKind::kStatusFlags: break;
      default: ok = false; break;  // listen-only, version and serial-number queries, the rest: not offered
    }
    if (ok) {
      ++counters_.commands;
    } else {
      ++counters_.refused_commands;
    }
    return ok;
  }

  void reply(char c) {
    if (serial_->write(&c, 1)) {
      ++counters_.bytes_out;
    } else {
      ++counters_.write_failures;
    }
  }

  SendStatus transmit(std::size_t from, const CanFrame& frame) {
    Port& sender = ports_[from];
    if (!protocol::is_well_formed(frame)) return SendStatus::kInvalid;
    if (!open_) {
      ++counters_.closed_drops;
      ++sender.counters_.send_dropped;
      return SendStatus::kBusOff;
    }
    char line[protocol::slcan::kMaxStandardLineBytes];
    const std::size_t size = protocol::slcan::encode(frame, line, sizeof line);
    if (size == 0 || !serial_->write(line, size)) {
      ++counters_.write_failures;
      ++sender.counters_.send_dropped;
      return SendStatus::kQueueFull;
    }
    counters_.bytes_out += static_cast<std::uint32_t>(size);
    ++counters_.frames_out;
    ++sender.counters_.sent;
    for (std::size_t i = 0; i < kEndpoints; ++i) {
      if (i != from && ports_[i].accepts(frame)) ports_[i].push(frame);
    }
    return SendStatus::kOk;
  }

  Serial* serial_;
  protocol::slcan::LineDecoder decoder_{};
  std::array<Port, kEndpoints> ports_{};
  bool open_ = false;
  SerialCanCounters counters_{};
};

}  // namespace vertebra::hal
