// Helpers for the vcan tests: opening ports, building frames, running shell commands (ip, tc, cansend) and
// reading a child process's output line by line with a deadline (candump).
// The tests run under tools/vcan-run --ifaces 3, which provides vcan0, vcan1 and vcan2 (all up).
#pragma once

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "hal/host/socketcan_port.hpp"

extern char** environ;

namespace vertebra::vcan_test {

using hal::CanFrame;
using hal::SocketCanPort;

inline constexpr const char* kBus = "vcan0";         // shared by most tests
inline constexpr const char* kUpDownBus = "vcan1";   // brought down and up again
inline constexpr const char* kQdiscBus = "vcan2";    // gets a transmit qdisc that holds frames

inline CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame result;
  result.id = id;
  for (std::uint8_t byte : bytes) {
    if (result.length < protocol::kMaxDataLength) {
      result.data[result.length++] = byte;
    }
  }
  return result;
}

inline std::string describe(const CanFrame& f) {
  char text[40];
  std::snprintf(text, sizeof text, "%03X#", static_cast<unsigned>(f.id));
  std::string result = text;
  for (std::uint8_t i = 0; i < f.length && i < protocol::kMaxDataLength; ++i) {
    std::snprintf(text, sizeof text, "%02X", static_cast<unsigned>(f.data[i]));
    result += text;
  }
  return result;
}

// Opens a port or fails the test with the port's message.
inline std::optional<SocketCanPort> open_port(const char* name, const hal::SocketCanOptions& options = {}) {
  auto opened = SocketCanPort::open(name, options);
  EXPECT_TRUE(opened.ok()) << opened.error();
  if (!opened) return std::nullopt;
  return std::move(opened).value();
}

// Runs a shell command; its exit status (-1 if it could not run).
inline int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

// A child process whose stdout is read through a pipe. Killed and reaped on destruction.
class Child {
 public:
  explicit Child(const std::vector<std::string>& argv) {
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
    std::vector<char*> args;
    for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    if (posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[1]);
    out_ = pipe_fds[0];
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (out_ >= 0) ::close(out_);
  }

  bool running() const { return pid_ > 0; }

  // The next line of the child's stdout, or nothing if none completes within `timeout`.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto newline = buffer_.find('\n');
      if (newline != std::string::npos) {
        std::string line = buffer_.substr(0, newline);
        buffer_.erase(0, newline + 1);
        return line;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0 || out_ < 0) return std::nullopt;
      pollfd watched{out_, POLLIN, 0};
      if (::poll(&watched, 1, static_cast<int>(left.count())) <= 0) continue;
      char chunk[512];
      const ssize_t n = ::read(out_, chunk, sizeof chunk);
      if (n <= 0) return std::nullopt;  // the child closed its stdout
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buffer_;
};

}  // namespace vertebra::vcan_test
