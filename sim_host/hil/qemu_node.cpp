#include "sim_host/hil/qemu_node.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "firmware/boards/mps2_an386/serial_can/provisioning_address.hpp"
#include "protocol/slcan.hpp"
#include "sim_host/hil/line_waker.hpp"
#include "sim_host/hil/pty.hpp"
#include "sim_host/hil/spawn.hpp"

namespace vertebra::sim::hil {
namespace {

using Clock = std::chrono::steady_clock;
// How long bytes may wait unread on the line to the bus before the relay wakes its reader (line_waker.hpp). A
// wake-up is harmless (a reader that was only slow gets an empty line), so this errs short.
constexpr std::chrono::milliseconds kWakeAfter{50};

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended with wait status " + std::to_string(status);
}

std::string errno_text(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

struct Child {
  pid_t pid = -1;
  Fd out;  // QEMU's standard output and error
};

// Passes QEMU's messages on to our standard error a line at a time, but for two that every run prints and that
// say nothing about it: the board's Ethernet controller has no network (the module has none), and QEMU ending on
// the SIGTERM this runner sent it.
class QemuMessages {
 public:
  void add(const char* data, std::size_t size) {
    pending_.append(data, size);
    std::size_t newline;
    while ((newline = pending_.find('\n')) != std::string::npos) {
      const std::string line = pending_.substr(0, newline + 1);
      pending_.erase(0, newline + 1);
      if (line.find("nic lan9118.0 has no peer") != std::string::npos) continue;
      if (line.find("terminating on signal 15 from pid " + std::to_string(::getpid())) != std::string::npos) continue;
      std::fwrite(line.data(), 1, line.size(), stderr);
    }
  }

 private:
  std::string pending_;
};

// QEMU with its standard output and error on a pipe of ours, SIGKILL as its parent-death signal (an emulator
// must never outlive its runner).
Result<Child> start(const std::string& program, const std::vector<std::string>& args) {
  int out[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return Error{errno_text("pipe")};
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  int exec_errno = 0;
  auto spawned = spawn(argv, SpawnOptions{SIGKILL, false, true, out[1]}, &exec_errno);
  ::close(out[1]);
  if (!spawned) {
    ::close(out[0]);
    return Error{spawned.error().message + (exec_errno == ENOENT ? " (install it: tools/install-deps --cross)" : "")};
  }
  return Child{spawned->pid, Fd(out[0])};
}

// Stops QEMU: SIGTERM, then SIGKILL after a second.
void stop_child(pid_t pid) {
  ::kill(pid, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::seconds(1);
  int status = 0;
  while (Clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
}

// Connects to QEMU's UART socket, which it creates as it starts.
Result<Fd> connect_uart(const std::string& path, pid_t qemu, Clock::time_point deadline) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) return Error{path + ": too long for a socket path"};
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  for (;;) {
    Fd s(::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
    if (s.get() < 0) return Error{errno_text("socket")};
    if (::connect(s.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) return s;
    int status = 0;
    if (::waitpid(qemu, &status, WNOHANG) == qemu) return Error{"the emulator " + describe(status) + " as it started"};
    if (Clock::now() >= deadline) return Error{path + ": the emulator's UART socket did not open in time"};
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// Writes all of `data` to a blocking descriptor; false on an error (the other end is gone).
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool is_line_end(char c) { return c == protocol::slcan::kReplyOk || c == protocol::slcan::kReplyError; }

}  // namespace

std::vector<std::string> qemu_arguments(const QemuNodeOptions& o) {
  char address[32];
  std::snprintf(address, sizeof address, "0x%08lx", static_cast<unsigned long>(board::kProvisioningBase));
  std::vector<std::string> args = {
      "-M", "mps2-an386", "-display", "none", "-monitor", "none", "-nodefaults", "-net", "none",
      // UART 0, the module's serial CAN link: a socket this runner connects to.
      "-chardev", "socket,id=can,path=" + o.tty_link + ".uart,server=on,wait=off", "-serial", "chardev:can",
      // The console (semihosting) to the log.
      "-chardev", "file,id=console,path=" + o.log, "-semihosting-config", "enable=on,target=native,chardev=console",
      // The provisioning record in the provisioning page.
      "-device", "loader,file=" + o.provisioning + ",addr=" + address + ",force-raw=on",
      "-kernel", o.image};
  if (o.icount) args.insert(args.end(), {"-icount", "shift=0"});
  return args;
}

Result<void> run_qemu_node(const QemuNodeOptions& o, StopSignals& stop) {
  if (!stop.ok()) return Error{"qemu-node: " + stop.error()};
  for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"--image", o.image},
                                   std::pair<const char*, const std::string&>{"--provisioning", o.provisioning}}) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return Error{std::string(what) + " " + path + ": no such file"};
  }
  const std::string socket_path = o.tty_link + ".uart";
  std::error_code ec;
  std::filesystem::remove(socket_path, ec);
  auto pty = open_pty();
  if (!pty) return pty.error();
  auto child = start(o.qemu, qemu_arguments(o));
  if (!child) return child.error();
  const pid_t pid = child->pid;
  const int out = child->out.get();
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.start_timeout_s));
  auto uart = connect_uart(socket_path, pid, deadline);
  if (!uart) {
    stop_child(pid);
    return Error{uart.error().message + "; the image's console: " + o.log};
  }
  // The link appears whole or not at all (a symlink renamed into place), so a reader never sees a half-made one.
  const std::string temporary = o.tty_link + ".new";
  std::filesystem::remove(temporary, ec);
  std::filesystem::create_symlink(pty->path, temporary, ec);
  if (!ec) std::filesystem::rename(temporary, o.tty_link, ec);
  if (ec) {
    stop_child(pid);
    return Error{"--tty-link " + o.tty_link + ": cannot make the link to " + pty->path + ": " + ec.message()};
  }

  // The relay. Bytes to the module go on as they come. Bytes from it come one at a time (the UART sends each
  // on its own), and are passed on a whole line at a time: inside user-mode Linux every wake of the reader on
  // the other side costs several system calls, so a line per wake, not a byte.
  const int u = uart->get();
  const int m = pty->master.get();
  std::string line;
  QemuMessages messages;
  Result<void> outcome = {};
  bool running = true;
  bool ended = false;  // QEMU has ended (and was reaped)
  LineWaker waker(m, pty->slave.get(), kWakeAfter);
  while (running) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ended = true;
      outcome = Error{"the module's emulator " + describe(status) + "; the image's console: " + o.log};
      break;
    }
    pollfd fds[4] = {{u, POLLIN, 0}, {m, POLLIN, 0}, {stop.fd(), POLLIN, 0}, {out, POLLIN, 0}};
    if (::poll(fds, 4, waker.poll_timeout_ms(200)) < 0) {
      if (errno == EINTR) continue;
      outcome = Error{errno_text("poll")};
      break;
    }
    if ((fds[2].revents & POLLIN) != 0 && stop.requested()) break;
    char buffer[4096];
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      const ssize_t n = ::read(u, buffer, sizeof buffer);
      if (n <= 0) {
        ::waitpid(pid, &status, 0);
        ended = true;
        outcome = Error{"the module's emulator " + describe(status) + "; the image's console: " + o.log};
        break;
      }
      line.append(buffer, static_cast<std::size_t>(n));
      std::size_t end = line.size();
      while (end > 0 && !is_line_end(line[end - 1])) --end;
      // Whole lines; a run without a line end as long as the longest line goes on anyway (it is not SLCAN).
      if (end == 0 && line.size() >= protocol::slcan::kMaxLineBytes) end = line.size();
      if (end > 0) {
        if (!write_all(m, line.data(), end)) {
          outcome = Error{errno_text("writing to the pseudo-terminal")};
          running = false;
        }
        waker.wrote(end);
        line.erase(0, end);
      }
    }
    if ((fds[1].revents & POLLIN) != 0) {
      const ssize_t n = ::read(m, buffer, sizeof buffer);
      if (n > 0 && !write_all(u, buffer, static_cast<std::size_t>(n))) {
        outcome = Error{errno_text("writing to the emulator's UART")};
        running = false;
      }
    }
    if ((fds[3].revents & (POLLIN | POLLHUP)) != 0) {
      const ssize_t n = ::read(out, buffer, sizeof buffer);
      if (n > 0) messages.add(buffer, static_cast<std::size_t>(n));
    }
    waker.service(Clock::now());
  }
  if (waker.wakeups() > 0) {
    std::fprintf(stderr, "qemu-node: %s: bytes waited unread on the line %u time(s); an empty line woke its reader\n",
                 o.tty_link.c_str(), static_cast<unsigned>(waker.wakeups()));
  }
  if (!ended) stop_child(pid);
  for (;;) {  // what QEMU said as it ended
    char buffer[4096];
    const ssize_t n = ::read(out, buffer, sizeof buffer);
    if (n <= 0) break;
    messages.add(buffer, static_cast<std::size_t>(n));
  }
  std::filesystem::remove(o.tty_link, ec);
  std::filesystem::remove(socket_path, ec);
  return outcome;
}

}  // namespace vertebra::sim::hil
