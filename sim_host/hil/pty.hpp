// A pseudo-terminal in raw mode, and the descriptor that owns each of its ends.
//
// `vertebra qemu-node` relays a module's UART to a pty whose slave is a serial line of user-mode Linux
// (qemu_node.cpp), and the line waker's test (tests/hil/line_waker_test.cpp) reads one as that kernel would.
// Both open it here, so the test exercises the same terminal settings as the relay.
//
// Host code.
#pragma once

#include <string>

#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

// A file descriptor closed when it goes out of scope.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = o.fd_;
      o.fd_ = -1;
    }
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset();

 private:
  int fd_ = -1;
};

// The master for the relay, the slave's path for the link. The slave stays open here too, so the master never
// reports a hang-up while nobody has the line open. Both ends are close-on-exec; the slave is in raw mode (no
// echo, no line editing, no CR/LF translation: SLCAN's CR must pass as it is).
struct Pty {
  Fd master;
  Fd slave;
  std::string path;
};

// An Error names the call that failed and why.
Result<Pty> open_pty();

}  // namespace vertebra::sim::hil
