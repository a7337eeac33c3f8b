// Wakes a reader that has missed the bytes waiting for it on a pseudo-terminal.
//
// `vertebra qemu-node` relays a module's UART to a pty whose slave is a serial line of user-mode Linux. That
// kernel reads its line when the host signals it (SIGIO), and now and then it misses the signal: the bytes then
// sit in the pty until the next ones come. In lockstep no next ones come, since the module waits for the
// simulator and the simulator for those bytes, so the cycle waits out the simulator's whole timeout (seen in
// about one snake6 run of three under tests/hil's QEMU test: 66 bytes, a SAMPLE and a STATUS, unread for 30 s).
// An SLCAN reader ignores an empty line (slcan takes a line of 5 bytes or more as a frame), so a lone CR written
// after the bytes have stayed unread for `quiet` raises the signal again and changes nothing on the bus.
//
// Host code. The relay calls poll_timeout_ms() before it polls and service() after, with the same clock.
#pragma once

#include <chrono>
#include <cstdint>

namespace vertebra::sim::hil {

class LineWaker {
 public:
  using Clock = std::chrono::steady_clock;
  // Never wake while more than this is unread: a reader that has stopped for good (its kernel halted) then gets
  // at most this many CRs, far below what the pty holds, so the relay's own writes never block on them.
  static constexpr int kMaxUnreadBytes = 1024;

  // `master` is written to, `slave` only asked how much it holds; both stay the caller's.
  LineWaker(int master, int slave, std::chrono::milliseconds quiet) : master_(master), slave_(slave), quiet_(quiet) {}

  // How long the relay's poll may sleep: `idle_ms` while nothing waits unread, else no longer than the quiet time.
  int poll_timeout_ms(int idle_ms) const;

  // Looks at what the line holds unread; writes one CR to the master when the same count has stayed unread for
  // the quiet time. True when it did.
  bool service(Clock::time_point now);

  // CRs written so far.
  std::uint32_t wakeups() const { return wakeups_; }

 private:
  int master_;
  int slave_;
  std::chrono::milliseconds quiet_;
  int unread_ = 0;             // what the line held at the last look
  Clock::time_point since_{};  // when that count was first seen
  std::uint32_t wakeups_ = 0;
};

}  // namespace vertebra::sim::hil
