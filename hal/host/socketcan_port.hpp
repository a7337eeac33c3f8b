// A CAN port on a Linux SocketCAN interface (vcan0, can0, ...): a raw CAN socket bound to one interface,
// classic 11-bit data frames only. It satisfies vertebra::hal::CanPort, so the module firmware runs on it
// unchanged as a Linux process (host-in-the-loop).
//
// No Linux header is included here: they stay in socketcan_port.cpp, so code that uses the port (the node and
// simulator executables, tests) sees only project and standard types.
//
// Behaviour:
//  - send() and receive() never block; receive_for() waits with poll() up to a timeout; fd() can join a poll loop
//    (it becomes readable when a frame, an error frame or a socket error is waiting).
//  - Filters are installed in the kernel (CAN_RAW_FILTER), so frames that do not pass never reach the socket's
//    queue; the port re-checks them too, because frames queued before set_filters() are still in the queue.
//  - Error frames are enabled (every error class) and counted in counters().bus_errors; they are never delivered
//    as data. Extended (29-bit), remote and CAN FD frames are not delivered either: the kernel filter excludes
//    them.
//  - The socket does not receive the frames it sent itself (CAN_RAW_RECV_OWN_MSGS off) unless asked to; other
//    sockets on the same host do see them (local loopback stays on), which is what lets several processes share
//    a vcan interface.
//  - Frames the kernel dropped because the socket's receive queue was full show in counters().receive_overruns.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "hal/can_port.hpp"

namespace vertebra::hal {

struct SocketCanOptions {
  bool receive_own_frames = false;  // deliver this socket's own frames back to it (CAN_RAW_RECV_OWN_MSGS)
  int receive_buffer_bytes = 0;     // SO_RCVBUF request; 0 keeps the system default
};

// Port-specific diagnostics beyond CanPortCounters.
struct SocketCanDiagnostics {
  std::uint32_t filtered_in_port = 0;  // frames the port dropped itself: queued before the filters changed
  std::uint32_t ignored_frames = 0;    // frames of a kind the port does not deliver (should stay 0)
  std::uint32_t last_error_class = 0;  // CAN_ERR_* class bits of the last error frame (0: none seen)
  int last_errno = 0;                  // the last system error a send or receive met (0: none)
};

class SocketCanOpenResult;

class SocketCanPort {
 public:
  static constexpr std::uint8_t kMaxFilters = 32;

  // Opens a raw CAN socket on `interface_name`. Fails with a message naming the interface when it does not
  // exist, is not a CAN interface, is down, or the kernel has no SocketCAN.
  static SocketCanOpenResult open(std::string_view interface_name, const SocketCanOptions& options = {});

  SocketCanPort(SocketCanPort&& other) noexcept;
  SocketCanPort& operator=(SocketCanPort&& other) noexcept;
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;
  ~SocketCanPort();

  // kInvalid for a malformed frame; kQueueFull when the kernel has no room (ENOBUFS/EAGAIN); kBusOff when the
  // interface is down or gone. Each of them counts in send_dropped, as with the in-process bus.
  SendStatus send(const CanFrame& frame);

  // Non-blocking: true and `out` filled when a data frame that passes the filters is waiting. Error frames met
  // on the way are consumed and counted.
  bool receive(CanFrame& out);

  // Waits up to `timeout` for a frame (returns as soon as one arrives); false when none came in time.
  bool receive_for(CanFrame& out, std::chrono::nanoseconds timeout);

  // Replaces the acceptance filters (CanPort semantics: a frame passes when any filter accepts it; count 0
  // accepts every frame). False, with the previous filters kept, when count > kMaxFilters, `filters` is null with
  // a non-zero count, a filter can never match an 11-bit id ((id & mask) above 0x7FF), or the kernel refuses.
  [[nodiscard]] bool set_filters(const CanFilter* filters, std::uint8_t count);

  // receive_overruns is read from the socket each time (SO_MEMINFO), so drops show at once, not only when the
  // next frame after them is received.
  CanPortCounters counters() const;
  const SocketCanDiagnostics& diagnostics() const { return diagnostics_; }

  int fd() const { return fd_; }  // -1 after a move
  const std::string& interface_name() const { return interface_name_; }
  int interface_index() const { return interface_index_; }

 private:
  SocketCanPort(int fd, std::string interface_name, int interface_index);
  void close();
  bool passes_filters(std::uint32_t id) const;

  int fd_ = -1;
  std::string interface_name_;
  int interface_index_ = 0;
  std::array<CanFilter, kMaxFilters> filters_{};
  std::uint8_t filter_count_ = 0;  // 0: accept every frame
  CanPortCounters counters_{};
  SocketCanDiagnostics diagnostics_{};
};

static_assert(CanPort<SocketCanPort>);

// The outcome of SocketCanPort::open(): the port, or a message for a person saying what went wrong.
class [[nodiscard]] SocketCanOpenResult {
 public:
  // Implicit on purpose: open() returns the port itself on success, like a Result<T>.
  // cppcheck-suppress noExplicitConstructor
  SocketCanOpenResult(SocketCanPort port) : state_(std::in_place_index<0>, std::move(port)) {}  // NOLINT
  static SocketCanOpenResult failure(std::string message) { return SocketCanOpenResult(std::move(message)); }

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  SocketCanPort& value() & { return std::get<0>(state_); }
  SocketCanPort&& value() && { return std::get<0>(std::move(state_)); }
  const std::string& error() const { return std::get<1>(state_); }

 private:
  explicit SocketCanOpenResult(std::string message) : state_(std::in_place_index<1>, std::move(message)) {}
  std::variant<SocketCanPort, std::string> state_;
};

}  // namespace vertebra::hal
