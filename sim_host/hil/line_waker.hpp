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
// Whether the reader is stuck is judged by what it has taken, not by what the line holds: a reader that keeps up
// with a steady stream can leave the same count unread at every look while it reads every byte. So the relay
// reports every byte it writes to the line (wrote()), and the bytes taken are those written less those unread.
//
// Host code. The relay calls poll_timeout_ms() before it polls, wrote() for what it writes, and service() after
// the poll, with the same clock.
#pragma once

#include <chrono>
#include <cstddef>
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

  // The relay wrote `bytes` to the master (the CRs service() writes are counted by it).
  void wrote(std::size_t bytes) { written_ += bytes; }

  // Looks at what the line holds unread; writes one CR to the master when bytes are waiting and the reader has
  // taken none, and none have come, for the quiet time. True when it did.
  bool service(Clock::time_point now);

  // CRs written so far.
  std::uint32_t wakeups() const { return wakeups_; }

 private:
  int master_;
  int slave_;
  std::chrono::milliseconds quiet_;
  std::uint64_t written_ = 0;       // every byte written to the master, the CRs included
  std::uint64_t seen_written_ = 0;  // written_ at the last look
  int unread_ = 0;                  // what the line held at the last look
  Clock::time_point since_{};       // when the reader last took bytes or more came
  std::uint32_t wakeups_ = 0;
};

}  // namespace vertebra::sim::hil
