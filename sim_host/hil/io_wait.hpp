// The two OS services the host-in-the-loop processes need besides the CAN socket, kept out of the runners'
// headers: waiting for any of several file descriptors, and SIGINT/SIGTERM as a readable descriptor, so a
// process waiting on its sockets also wakes up, at once and without a race, when asked to stop.
#pragma once

#include <chrono>
#include <initializer_list>
#include <string>

namespace vertebra::sim::hil {

// Waits until one of `fds` is readable (or has an error or hang-up pending) or `timeout` passes. Returns a mask
// with bit i set for fds[i] ready; 0 on timeout or when interrupted. A timeout of zero or less only looks: it
// never waits. (There is no "wait without limit": a timeout computed as "deadline - now" turns negative when
// the process is descheduled after its last look at the clock, and must then end the wait, not make it
// endless.)
unsigned wait_readable(std::initializer_list<int> fds, std::chrono::nanoseconds timeout);

// The same until the steady clock reaches `deadline`; at once (a look, no wait) when it already has. The time
// left is taken from one reading of the clock, here, so callers need not subtract it themselves.
unsigned wait_readable_until(std::initializer_list<int> fds, std::chrono::steady_clock::time_point deadline);

// Blocks SIGINT and SIGTERM in the calling thread and delivers them through a descriptor. Create it in a
// single-threaded process before any thread starts (the mask is inherited by new threads). The signals stay
// blocked after it is gone: one that arrives while the process winds down must not kill it with a status other
// than the one it is about to return (a child process started later gets the default mask back itself).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool ok() const { return fd_ >= 0; }
  const std::string& error() const { return error_; }
  int fd() const { return fd_; }
  // True once SIGINT or SIGTERM has arrived (reads every pending one); stays true.
  bool requested();
  // The signal that asked to stop (SIGINT or SIGTERM), 0 when none did.
  int signal() const { return signal_; }

 private:
  int fd_ = -1;
  int signal_ = 0;
  std::string error_;
};

}  // namespace vertebra::sim::hil
