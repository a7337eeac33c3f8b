// SocketCAN implementation of the CAN port. This file and its header are the only places in the project that
// see Linux CAN types; everything else speaks protocol::CanFrame.
#include "hal/host/socketcan_port.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/sock_diag.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

// ARPHRD_CAN from <linux/if_arp.h>, whose declarations clash with glibc's <net/if.h>.
#ifndef ARPHRD_CAN
#define ARPHRD_CAN 280  // NOLINT(cppcoreguidelines-macro-usage): the kernel header's own macro name
#endif

namespace vertebra::hal {
namespace {

// Built with append: GCC 12 at -O3 reports a false -Wrestrict on "'" + std::string (GCC bug 105329).
std::string quoted(std::string_view name) {
  std::string text(1, '\'');
  text.append(name);
  text.push_back('\'');
  return text;
}

std::string system_error(const char* what, int error_number) {
  return std::string(what) + ": " + std::strerror(error_number);
}

// What a failed send means for the caller: no room (try later) or no bus (down, gone, unusable).
SendStatus classify_send_error(int error_number) {
  switch (error_number) {
    case ENOBUFS:
    case EAGAIN:
#if EWOULDBLOCK != EAGAIN
    case EWOULDBLOCK:
#endif
      return SendStatus::kQueueFull;
    default:
      return SendStatus::kBusOff;
  }
}

// A filter passes frame.id when (frame.id & mask) == (id & mask), as for every CanPort. Frame ids have 11 bits,
// so a filter whose (id & mask) has a higher bit set can never pass anything.
bool can_ever_match(const CanFilter& filter) { return ((filter.id & filter.mask) & ~CAN_SFF_MASK) == 0; }

// The kernel applies the same test to the whole can_id word, flags included: putting EFF and RTR into every mask
// with those bits clear in the id admits standard data frames only. Error frames bypass these filters (they
// have their own, CAN_RAW_ERR_FILTER).
can_filter to_kernel_filter(const CanFilter& filter) {
  can_filter kernel{};
  kernel.can_id = filter.id & filter.mask & CAN_SFF_MASK;
  kernel.can_mask = (filter.mask & CAN_SFF_MASK) | CAN_EFF_FLAG | CAN_RTR_FLAG;
  return kernel;
}

bool set_option(int fd, int level, int name, int value) {
  return setsockopt(fd, level, name, &value, sizeof value) == 0;
}

}  // namespace

SocketCanOpenResult SocketCanPort::open(std::string_view interface_name, const SocketCanOptions& options) {
  if (interface_name.empty() || interface_name.size() >= IFNAMSIZ ||
      interface_name.find_first_of("/ \t\n") != std::string_view::npos) {
    return SocketCanOpenResult::failure("CAN interface name " + quoted(interface_name) +
                                        " is not valid (1 to 15 characters, no '/' or spaces)");
  }
  const std::string name(interface_name);

  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int error_number = errno;
    std::string message = "cannot open a CAN socket for " + quoted(name) + " (" +
                          system_error("socket(PF_CAN, SOCK_RAW, CAN_RAW)", error_number) + ")";
    if (error_number == EAFNOSUPPORT || error_number == EPROTONOSUPPORT) {
      message += ": this kernel has no SocketCAN (modules can, can-raw); run under tools/vcan-run";
    }
    return SocketCanOpenResult::failure(std::move(message));
  }
  // From here on the port owns the descriptor: every failure below closes it through the destructor.
  SocketCanPort port(fd, name, 0);

  ifreq request{};
  std::memcpy(request.ifr_name, name.c_str(), name.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) != 0) {  // NOLINT(cppcoreguidelines-pro-type-vararg): POSIX's variadic ioctl/open, no other interface
    const int error_number = errno;
    if (error_number == ENODEV) {
      return SocketCanOpenResult::failure("CAN interface " + quoted(name) + " does not exist");
    }
    return SocketCanOpenResult::failure("cannot look up CAN interface " + quoted(name) + " (" +
                                        system_error("SIOCGIFINDEX", error_number) + ")");
  }
  port.interface_index_ = request.ifr_ifindex;

  if (::ioctl(fd, SIOCGIFHWADDR, &request) != 0) {  // NOLINT(cppcoreguidelines-pro-type-vararg): POSIX's variadic ioctl/open, no other interface
    return SocketCanOpenResult::failure("cannot read the type of interface " + quoted(name) + " (" +
                                        system_error("SIOCGIFHWADDR", errno) + ")");
  }
  if (request.ifr_hwaddr.sa_family != ARPHRD_CAN) {
    return SocketCanOpenResult::failure("interface " + quoted(name) + " is not a CAN interface");
  }

  if (::ioctl(fd, SIOCGIFFLAGS, &request) != 0) {  // NOLINT(cppcoreguidelines-pro-type-vararg): POSIX's variadic ioctl/open, no other interface
    return SocketCanOpenResult::failure("cannot read the state of CAN interface " + quoted(name) + " (" +
                                        system_error("SIOCGIFFLAGS", errno) + ")");
  }
  if ((request.ifr_flags & IFF_UP) == 0) {
    return SocketCanOpenResult::failure("CAN interface " + quoted(name) + " is down (ip link set dev " + name +
                                        " up)");
  }

  const can_err_mask_t error_classes = CAN_ERR_MASK;
  const can_filter accept_all = to_kernel_filter(CanFilter{});
  const bool configured =
      set_option(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, options.receive_own_frames ? 1 : 0) &&
      set_option(fd, SOL_CAN_RAW, CAN_RAW_LOOPBACK, 1) && set_option(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, 0) &&
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &error_classes, sizeof error_classes) == 0 &&
      setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, &accept_all, sizeof accept_all) == 0 &&
      set_option(fd, SOL_SOCKET, SO_RXQ_OVFL, 1) &&
      (options.receive_buffer_bytes <= 0 || set_option(fd, SOL_SOCKET, SO_RCVBUF, options.receive_buffer_bytes));
  if (!configured) {
    return SocketCanOpenResult::failure("cannot configure the CAN socket on " + quoted(name) + " (" +
                                        system_error("setsockopt", errno) + ")");
  }

  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = port.interface_index_;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): bind() takes every address family as sockaddr.
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return SocketCanOpenResult::failure("cannot bind to CAN interface " + quoted(name) + " (" +
                                        system_error("bind", errno) + ")");
  }
  return SocketCanOpenResult(std::move(port));
}

SocketCanPort::SocketCanPort(int fd, std::string interface_name, int interface_index)
    : fd_(fd), interface_name_(std::move(interface_name)), interface_index_(interface_index) {}

SocketCanPort::SocketCanPort(SocketCanPort&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      interface_name_(std::move(other.interface_name_)),
      interface_index_(other.interface_index_),
      filters_(other.filters_),
      filter_count_(other.filter_count_),
      counters_(other.counters_),
      diagnostics_(other.diagnostics_) {}

SocketCanPort& SocketCanPort::operator=(SocketCanPort&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    interface_name_ = std::move(other.interface_name_);
    interface_index_ = other.interface_index_;
    filters_ = other.filters_;
    filter_count_ = other.filter_count_;
    counters_ = other.counters_;
    diagnostics_ = other.diagnostics_;
  }
  return *this;
}

SocketCanPort::~SocketCanPort() { close(); }

void SocketCanPort::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

SendStatus SocketCanPort::send(const CanFrame& frame) {
  if (!protocol::is_well_formed(frame)) {
    ++counters_.send_dropped;
    return SendStatus::kInvalid;
  }
  can_frame kernel{};
  kernel.can_id = frame.id;
  kernel.len = frame.length;  // NOLINT(cppcoreguidelines-pro-type-union-access): struct can_frame's own layout
  std::memcpy(kernel.data, frame.data, frame.length);

  for (;;) {
    const ssize_t written = ::send(fd_, &kernel, sizeof kernel, MSG_DONTWAIT);
    if (written == static_cast<ssize_t>(sizeof kernel)) {
      ++counters_.sent;
      return SendStatus::kOk;
    }
    const int error_number = written < 0 ? errno : EIO;  // a short write of a raw CAN frame is not sent
    if (error_number == EINTR) {
      continue;
    }
    diagnostics_.last_errno = error_number;
    ++counters_.send_dropped;
    return classify_send_error(error_number);
  }
}

CanPortCounters SocketCanPort::counters() const {
  CanPortCounters current = counters_;
  // The socket's drop count; SO_RXQ_OVFL in receive() carries the same number, but only on the next frame
  // queued after the drops.
  std::uint32_t memory_info[SK_MEMINFO_VARS] = {};
  socklen_t size = sizeof memory_info;
  if (fd_ >= 0 && getsockopt(fd_, SOL_SOCKET, SO_MEMINFO, memory_info, &size) == 0 &&
      size >= (SK_MEMINFO_DROPS + 1) * sizeof(std::uint32_t) && memory_info[SK_MEMINFO_DROPS] > current.receive_overruns) {
    current.receive_overruns = memory_info[SK_MEMINFO_DROPS];
  }
  return current;
}

bool SocketCanPort::passes_filters(std::uint32_t id) const {
  if (filter_count_ == 0) {
    return true;
  }
  for (std::uint8_t i = 0; i < filter_count_; ++i) {
    if ((id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) {
      return true;
    }
  }
  return false;
}

bool SocketCanPort::receive(CanFrame& out) {
  // Each pass consumes one queued frame, so the loop ends when the queue is empty.
  for (;;) {
    can_frame kernel{};
    iovec buffer{&kernel, sizeof kernel};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
    msghdr message{};
    message.msg_iov = &buffer;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = sizeof control;

    const ssize_t length = ::recvmsg(fd_, &message, MSG_DONTWAIT);
    if (length < 0) {
      const int error_number = errno;
      if (error_number == EINTR) {
        continue;
      }
      if (error_number != EAGAIN && error_number != EWOULDBLOCK) {
        diagnostics_.last_errno = error_number;
      }
      return false;
    }

    for (cmsghdr* item = CMSG_FIRSTHDR(&message); item != nullptr; item = CMSG_NXTHDR(&message, item)) {
      if (item->cmsg_level == SOL_SOCKET && item->cmsg_type == SO_RXQ_OVFL &&
          item->cmsg_len >= CMSG_LEN(sizeof(std::uint32_t))) {
        // The kernel reports the socket's total of dropped frames so far, not the increment.
        std::uint32_t dropped = 0;
        std::memcpy(&dropped, CMSG_DATA(item), sizeof dropped);
        counters_.receive_overruns = dropped;
      }
    }

    if (length != static_cast<ssize_t>(sizeof kernel) || (message.msg_flags & MSG_TRUNC) != 0) {
      ++diagnostics_.ignored_frames;
      continue;
    }
    if ((kernel.can_id & CAN_ERR_FLAG) != 0) {
      ++counters_.bus_errors;
      diagnostics_.last_error_class = kernel.can_id & CAN_ERR_MASK;
      continue;
    }
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-union-access): struct can_frame's own layout (len/can_dlc)
    if ((kernel.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) != 0 || kernel.len > protocol::kMaxDataLength) {
      ++diagnostics_.ignored_frames;
      continue;
    }
    const std::uint32_t id = kernel.can_id & CAN_SFF_MASK;
    if (!passes_filters(id)) {
      ++diagnostics_.filtered_in_port;
      continue;
    }
    out = CanFrame{};
    out.id = id;
    out.length = kernel.len;  // NOLINT(cppcoreguidelines-pro-type-union-access): struct can_frame's layout
    std::memcpy(out.data, kernel.data, kernel.len);  // NOLINT(cppcoreguidelines-pro-type-union-access): same
    ++counters_.received;
    return true;
  }
}

bool SocketCanPort::receive_for(CanFrame& out, std::chrono::nanoseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    if (receive(out)) {
      return true;
    }
    const auto remaining = deadline - Clock::now();
    if (remaining <= Clock::duration::zero()) {
      return false;
    }
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(remaining);
    timespec wait{};
    wait.tv_sec = static_cast<time_t>(seconds.count());
    wait.tv_nsec = static_cast<long>(std::chrono::duration_cast<std::chrono::nanoseconds>(remaining - seconds).count());
    pollfd watched{fd_, POLLIN, 0};
    const int ready = ::ppoll(&watched, 1, &wait, nullptr);
    if (ready < 0 && errno != EINTR) {
      diagnostics_.last_errno = errno;
      return false;
    }
    // Readable (a frame, an error frame, a socket error) or interrupted: look again; the deadline bounds it.
  }
}

bool SocketCanPort::set_filters(const CanFilter* filters, std::uint8_t count) {
  if (count > kMaxFilters || (count > 0 && filters == nullptr)) {
    return false;
  }
  std::array<can_filter, kMaxFilters> kernel{};
  for (std::uint8_t i = 0; i < count; ++i) {
    if (!can_ever_match(filters[i])) {
      return false;
    }
    kernel[i] = to_kernel_filter(filters[i]);
  }
  if (count == 0) {
    kernel[0] = to_kernel_filter(CanFilter{});
  }
  const std::size_t installed = count == 0 ? 1u : count;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kernel.data(),
                 static_cast<socklen_t>(installed * sizeof(can_filter))) != 0) {
    diagnostics_.last_errno = errno;
    return false;
  }
  for (std::uint8_t i = 0; i < count; ++i) {
    filters_[i] = filters[i];
  }
  filter_count_ = count;
  return true;
}

}  // namespace vertebra::hal
