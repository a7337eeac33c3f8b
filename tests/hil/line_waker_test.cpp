// The relay's wake-up of a serial line that left its bytes unread (sim_host/hil/line_waker.hpp), on a real
// pseudo-terminal whose reader is this test: a CR goes in only once the reader has taken nothing, and nothing has
// come, for the quiet time; never while the reader keeps up, and never past the unread bound.
#include "sim_host/hil/line_waker.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <string>
#include <sys/ioctl.h>
#include <unistd.h>
#include <utility>

#include "sim_host/hil/pty.hpp"

namespace vertebra::sim::hil {
namespace {

using namespace std::chrono_literals;

// The relay's pty (pty.hpp), read here as user-mode Linux would read its serial line.
struct RawPty {
  Pty pty;
  int master = -1;
  int slave = -1;
  RawPty() {
    auto opened = open_pty();
    EXPECT_TRUE(opened.ok()) << (opened ? std::string() : opened.error().message);
    if (!opened) return;
    pty = std::move(opened.value());
    master = pty.master.get();
    slave = pty.slave.get();
    // take() must never block the test when the bytes it waited for did not come.
    EXPECT_EQ(::fcntl(slave, F_SETFL, ::fcntl(slave, F_GETFL) | O_NONBLOCK), 0);
  }

  // Writes as the relay does: to the master, telling the waker.
  void put(const std::string& bytes, LineWaker& waker) const {
    ASSERT_EQ(::write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
    waker.wrote(bytes.size());
  }
  // What the reader has waiting; the pty moves written bytes to the slave's queue asynchronously, so it waits (up
  // to a second) for `expected`.
  int unread(int expected) const {
    int n = 0;
    for (int i = 0; i < 1000; ++i) {
      if (::ioctl(slave, FIONREAD, &n) != 0) return -1;
      if (n == expected) break;
      ::usleep(1000);
    }
    return n;
  }
  std::string take() const {
    char buffer[4096];
    const ssize_t n = ::read(slave, buffer, sizeof buffer);
    return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  }
};

const LineWaker::Clock::time_point t0{};

TEST(LineWaker, BytesLeftUnreadForTheQuietTimeGetOneEmptyLine) {
  RawPty pty;
  LineWaker waker(pty.master, pty.slave, 50ms);
  EXPECT_EQ(waker.poll_timeout_ms(200), 200);  // nothing waits: the relay sleeps as long as it likes
  pty.put("t1238\r", waker);
  ASSERT_EQ(pty.unread(6), 6);
  EXPECT_FALSE(waker.service(t0));  // first seen now
  EXPECT_EQ(waker.poll_timeout_ms(200), 50);
  EXPECT_FALSE(waker.service(t0 + 49ms));
  EXPECT_EQ(pty.unread(6), 6);
  EXPECT_TRUE(waker.service(t0 + 50ms));
  EXPECT_EQ(waker.wakeups(), 1u);
  EXPECT_EQ(pty.unread(7), 7);
  // Still unread: another quiet time, another CR.
  EXPECT_FALSE(waker.service(t0 + 99ms));
  EXPECT_TRUE(waker.service(t0 + 100ms));
  EXPECT_EQ(pty.unread(8), 8);
  EXPECT_EQ(pty.take(), "t1238\r\r\r");
  EXPECT_FALSE(waker.service(t0 + 200ms));
  EXPECT_EQ(waker.poll_timeout_ms(200), 200);
  EXPECT_EQ(waker.wakeups(), 2u);
}

TEST(LineWaker, AReaderThatKeepsUpIsNeverWoken) {
  RawPty pty;
  LineWaker waker(pty.master, pty.slave, 50ms);
  for (int k = 0; k < 10; ++k) {
    pty.put("t12380\r", waker);
    ASSERT_EQ(pty.unread(7), 7);
    EXPECT_FALSE(waker.service(t0 + k * 40ms));
    EXPECT_EQ(pty.take(), "t12380\r");
    EXPECT_FALSE(waker.service(t0 + k * 40ms + 20ms));
  }
  // More coming in resets the wait too: the reader is not stuck on bytes that are still arriving.
  pty.put("t1238\r", waker);
  ASSERT_EQ(pty.unread(6), 6);
  EXPECT_FALSE(waker.service(t0 + 1000ms));
  pty.put("t1239\r", waker);
  ASSERT_EQ(pty.unread(12), 12);
  EXPECT_FALSE(waker.service(t0 + 1040ms));
  EXPECT_FALSE(waker.service(t0 + 1080ms));
  EXPECT_EQ(waker.wakeups(), 0u);
}

// A reader that takes, between two looks, as many bytes as came meanwhile leaves the same count unread at every
// look; it is keeping up, and is never woken.
TEST(LineWaker, AReaderThatTakesWhatComesBetweenLooksIsNeverWoken) {
  RawPty pty;
  LineWaker waker(pty.master, pty.slave, 50ms);
  pty.put("t1238\r", waker);
  ASSERT_EQ(pty.unread(6), 6);
  EXPECT_FALSE(waker.service(t0));
  for (int k = 1; k <= 10; ++k) {
    EXPECT_EQ(pty.take(), "t1238\r");
    pty.put("t1238\r", waker);
    ASSERT_EQ(pty.unread(6), 6);
    EXPECT_FALSE(waker.service(t0 + k * 60ms)) << "look " << k;
  }
  EXPECT_EQ(waker.wakeups(), 0u);
  // Once it stops taking, the same six bytes wait the quiet time and get their CR.
  EXPECT_TRUE(waker.service(t0 + 660ms));
  EXPECT_EQ(waker.wakeups(), 1u);
}

TEST(LineWaker, AReaderGoneForGoodGetsNoMoreThanTheBound) {
  RawPty pty;
  LineWaker waker(pty.master, pty.slave, 1ms);
  const std::string line = "t123" + std::string(LineWaker::kMaxUnreadBytes - 7, '0') + "\r";
  pty.put(line, waker);
  const int start = static_cast<int>(line.size());
  ASSERT_EQ(pty.unread(start), start);
  auto now = t0;
  for (int i = 0; i < 100; ++i) {
    waker.service(now);
    now += 1ms;
    pty.unread(start + static_cast<int>(waker.wakeups()));
  }
  EXPECT_EQ(waker.wakeups(), static_cast<std::uint32_t>(LineWaker::kMaxUnreadBytes - start + 1));
  EXPECT_EQ(pty.unread(LineWaker::kMaxUnreadBytes + 1), LineWaker::kMaxUnreadBytes + 1);
}

}  // namespace
}  // namespace vertebra::sim::hil
