#include "sim_host/hil/line_waker.hpp"

#include <algorithm>
#include <cerrno>
#include <sys/ioctl.h>
#include <unistd.h>

namespace vertebra::sim::hil {
namespace {

// Bytes the line holds that its reader has not taken; 0 when that cannot be told.
int unread_bytes(int slave) {
  int n = 0;
  return ::ioctl(slave, FIONREAD, &n) == 0 ? n : 0;
}

}  // namespace

int LineWaker::poll_timeout_ms(int idle_ms) const {
  if (unread_ == 0) return idle_ms;
  return std::min(idle_ms, static_cast<int>(quiet_.count()));
}

bool LineWaker::service(Clock::time_point now) {
  const int unread = unread_bytes(slave_);
  // The bytes taken are those written less those unread: with nothing written since the last look, the reader
  // took some exactly when the unread count changed. (The pty moves written bytes to the reader's queue
  // asynchronously, so a count that lags reads as bytes taken: a reason to wait longer, never to wake early.)
  const bool moved = written_ != seen_written_ || unread != unread_;
  unread_ = unread;
  seen_written_ = written_;
  if (moved) {  // the reader took some, or more came: it is not stuck on these
    since_ = now;
    return false;
  }
  if (unread == 0 || unread > kMaxUnreadBytes || now - since_ < quiet_) return false;
  const char cr = '\r';
  ssize_t n;
  do {
    n = ::write(master_, &cr, 1);
  } while (n < 0 && errno == EINTR);
  since_ = now;
  if (n != 1) return false;
  ++wakeups_;
  ++written_;
  seen_written_ = written_;
  unread_ = unread + 1;
  return true;
}

}  // namespace vertebra::sim::hil
