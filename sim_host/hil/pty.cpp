#include "sim_host/hil/pty.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace vertebra::sim::hil {
namespace {

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

void Fd::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<Pty> open_pty() {
  Pty p;
  p.master = Fd(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (p.master.get() < 0) return Error{errno_text("posix_openpt")};
  if (::grantpt(p.master.get()) != 0 || ::unlockpt(p.master.get()) != 0) return Error{errno_text("grantpt")};
  char name[128];
  if (::ptsname_r(p.master.get(), name, sizeof name) != 0) return Error{errno_text("ptsname")};
  p.path = name;
  p.slave = Fd(::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (p.slave.get() < 0) return Error{errno_text(name)};
  termios t{};
  if (::tcgetattr(p.slave.get(), &t) != 0) return Error{errno_text("tcgetattr")};
  ::cfmakeraw(&t);
  if (::tcsetattr(p.slave.get(), TCSANOW, &t) != 0) return Error{errno_text("tcsetattr")};
  return p;
}

}  // namespace vertebra::sim::hil
