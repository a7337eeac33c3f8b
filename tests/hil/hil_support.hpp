// Helpers for the host-in-the-loop tests: the paths CMake passes in, child processes with their output in files,
// reading files and JSON, and a small plant-side socket that speaks the protocol to a node.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/files.hpp"

namespace vertebra::hil_test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

inline const std::string kExe = VERTEBRA_EXE;
inline const std::string kSource = VERTEBRA_SOURCE_DIR;
inline const std::string kDecoder = kSource + "/tools/candump-decode";
inline const std::string kSnake6 = kSource + "/configs/snake6.toml";
inline constexpr const char* kBus = "vcan0";

// A fresh directory for one test's files (under the build tree, visible inside user-mode Linux too).
inline std::string work_dir(const std::string& name) {
  const fs::path dir = fs::path(VERTEBRA_TEST_WORK_DIR) / name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir.string();
}

using vertebra::test::read_file;

inline nlohmann::json read_json(const std::string& path) {
  const std::string text = read_file(path);
  return nlohmann::json::parse(text, nullptr, false);
}

// A child process with stdout and stderr in files. Killed (SIGKILL) and reaped on destruction if still running.
class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path)
      : out_path_(out_path), err_path_(err_path) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) ::_exit(126);
      ::dup2(out, STDOUT_FILENO);
      ::dup2(err, STDERR_FILENO);
      ::execvp(args[0], args.data());
      ::_exit(127);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
    }
  }

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !done_; }
  void signal(int s) const {
    if (running()) ::kill(pid_, s);
  }

  // Waits up to `timeout`; true when it ended (then status() is its wait status).
  bool wait(std::chrono::milliseconds timeout) {
    if (done_) return true;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
      if (r == pid_) {
        done_ = true;
        return true;
      }
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
  int status() const { return status_; }
  // Exit status, or 128 + signal, or -1 while running.
  int exit_code() const {
    if (!done_) return -1;
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
    return -1;
  }
  std::string out() const { return read_file(out_path_); }
  std::string err() const { return read_file(err_path_); }

  // Waits until stdout contains `text`; true when it did within `timeout`.
  bool wait_for_output(const std::string& text, std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (out().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool done_ = false;
  std::string out_path_;
  std::string err_path_;
};

// Runs a command to completion (at most `timeout`); its exit code as Process::exit_code gives it.
inline int run(const std::vector<std::string>& argv, const std::string& dir, const std::string& name,
               std::chrono::seconds timeout = 300s) {
  Process p(argv, dir + "/" + name + ".out", dir + "/" + name + ".err");
  if (!p.wait(timeout)) return -1;
  return p.exit_code();
}

}  // namespace vertebra::hil_test
