#include "sim_host/hil/io_wait.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

namespace vertebra::sim::hil {

unsigned wait_readable(std::initializer_list<int> fds, std::chrono::nanoseconds timeout) {
  std::vector<pollfd> watched;
  watched.reserve(fds.size());
  for (int fd : fds) watched.push_back({fd, POLLIN, 0});
  const std::int64_t ns = timeout.count() > 0 ? static_cast<std::int64_t>(timeout.count()) : 0;
  timespec limit{};
  limit.tv_sec = static_cast<time_t>(ns / 1000000000);
  limit.tv_nsec = static_cast<long>(ns % 1000000000);
  const int n = ::ppoll(watched.data(), watched.size(), &limit, nullptr);
  if (n <= 0) return 0;
  unsigned mask = 0;
  for (std::size_t i = 0; i < watched.size() && i < 32; ++i) {
    if ((watched[i].revents & (POLLIN | POLLERR | POLLHUP)) != 0) mask |= 1u << i;
  }
  return mask;
}

unsigned wait_readable_until(std::initializer_list<int> fds, std::chrono::steady_clock::time_point deadline) {
  return wait_readable(fds, deadline - std::chrono::steady_clock::now());
}

StopSignals::StopSignals() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  if (::pthread_sigmask(SIG_BLOCK, &stop, nullptr) != 0) {
    error_ = "cannot block SIGINT/SIGTERM";
    return;
  }
  fd_ = ::signalfd(-1, &stop, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) error_ = std::string("signalfd: ") + std::strerror(errno);
}

StopSignals::~StopSignals() {
  if (fd_ >= 0) ::close(fd_);
}

bool StopSignals::requested() {
  if (fd_ < 0) return false;
  signalfd_siginfo info;
  while (::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
    if (signal_ == 0) signal_ = static_cast<int>(info.ssi_signo);
  }
  return signal_ != 0;
}

}  // namespace vertebra::sim::hil
