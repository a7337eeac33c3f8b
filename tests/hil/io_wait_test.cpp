// The waits of the host-in-the-loop processes (sim_host/hil/io_wait.hpp). No CAN needed: pipes stand in for the
// sockets.
//   - A timeout that has turned negative (a deadline computed against a clock reading taken before the process
//     was descheduled) only looks and returns: it must never become a wait without limit. The simulator's
//     realtime pacing computed "due - now" from a second reading of the clock; when the first said "not due yet"
//     and the second came after the due time, the wait had no limit and the run hung.
//   - wait_readable_until returns at once for a deadline already past, waits until one in the future, and reports
//     a descriptor that is readable.
#include <gtest/gtest.h>

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "sim_host/hil/io_wait.hpp"

namespace vertebra::sim::hil {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

class Pipe {
 public:
  Pipe() { EXPECT_EQ(::pipe(fds_), 0); }
  ~Pipe() {
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  int read_end() const { return fds_[0]; }
  void put() const { EXPECT_EQ(::write(fds_[1], "x", 1), 1); }

 private:
  int fds_[2] = {-1, -1};
};

// A wait that would not return on its own ends when this writes to the pipe, `after` from now, so that a
// regression fails the test (with the time it took) instead of hanging it. Gone before then, it writes nothing.
class Rescue {
 public:
  Rescue(const Pipe& pipe, std::chrono::milliseconds after)
      : thread_([this, &pipe, after] {
          std::unique_lock<std::mutex> lock(mutex_);
          if (!done_.wait_for(lock, after, [this] { return cancelled_; })) pipe.put();
        }) {}
  ~Rescue() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      cancelled_ = true;
    }
    done_.notify_one();
    thread_.join();
  }
  Rescue(const Rescue&) = delete;
  Rescue& operator=(const Rescue&) = delete;

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  bool cancelled_ = false;
  std::thread thread_;  // last: starts once the members it uses exist
};

TEST(IoWait, ANegativeTimeoutLooksAndReturnsInsteadOfWaitingWithoutLimit) {
  Pipe pipe;
  const Rescue rescue(pipe, 3s);
  for (const std::chrono::nanoseconds timeout : {std::chrono::nanoseconds(-1ns), std::chrono::nanoseconds(-1ms),
                                                  std::chrono::nanoseconds(-5s)}) {
    const auto start = Clock::now();
    const unsigned ready = wait_readable({pipe.read_end()}, timeout);
    const auto took = Clock::now() - start;
    EXPECT_EQ(ready, 0u) << "timeout " << timeout.count() << " ns: woken by the rescue write, not by the timeout";
    EXPECT_LT(took, 1s) << "timeout " << timeout.count() << " ns waited "
                        << std::chrono::duration<double>(took).count() << " s";
  }
}

TEST(IoWait, AZeroTimeoutReportsWhatIsAlreadyReadable) {
  Pipe idle;
  Pipe ready;
  ready.put();
  EXPECT_EQ(wait_readable({idle.read_end(), ready.read_end()}, 0ns), 2u);
  EXPECT_EQ(wait_readable({idle.read_end(), ready.read_end()}, -1ns), 2u);
  EXPECT_EQ(wait_readable({idle.read_end()}, 0ns), 0u);
}

// The pacing wait's shape: a deadline that passed between the caller's last look at the clock and the wait.
TEST(IoWait, ADeadlineAlreadyPastReturnsAtOnce) {
  Pipe pipe;
  const Rescue rescue(pipe, 3s);
  const auto start = Clock::now();
  EXPECT_EQ(wait_readable_until({pipe.read_end()}, start - 1ns), 0u);
  EXPECT_EQ(wait_readable_until({pipe.read_end()}, start - 10s), 0u);
  EXPECT_LT(Clock::now() - start, 1s);
}

TEST(IoWait, AFutureDeadlineIsWaitedFor) {
  Pipe pipe;
  const auto start = Clock::now();
  EXPECT_EQ(wait_readable_until({pipe.read_end()}, start + 50ms), 0u);
  EXPECT_GE(Clock::now() - start, 50ms);
}

TEST(IoWait, AReadableDescriptorEndsTheWaitEarly) {
  Pipe quiet;
  Pipe busy;
  const Rescue writer(busy, 20ms);
  const auto start = Clock::now();
  EXPECT_EQ(wait_readable_until({quiet.read_end(), busy.read_end()}, start + 10s), 2u);
  EXPECT_LT(Clock::now() - start, 5s);
}

}  // namespace
}  // namespace vertebra::sim::hil
