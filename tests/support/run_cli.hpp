// Runs the `vertebra` executable (VERTEBRA_CLI, defined by the suite's CMakeLists) from the source tree, the way a
// person would, and captures its exit status and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace vertebra::test {

struct Outcome {
  int status = -1;     // exit status; -1 when it did not exit normally
  std::string output;  // stdout and stderr
  bool mentions(const std::string& text) const { return output.find(text) != std::string::npos; }
};

// Runs a shell command line and captures its exit status and its output (stdout and stderr, when the command
// sends stderr to stdout).
inline Outcome run_shell(const std::string& command) {
  Outcome outcome;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) outcome.output.append(buffer, n);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

// `env`: VAR=VALUE assignments for the command's environment alone ("" for none); `launcher`: a program that
// runs the command (xvfb-run, for one), "" for none.
inline Outcome vertebra(const std::string& args, const std::string& env = "", const std::string& launcher = "") {
  return run_shell(std::string("cd ") + VERTEBRA_SOURCE_DIR + " && " + (env.empty() ? "" : "env " + env + " ") +
                   (launcher.empty() ? "" : launcher + " ") + VERTEBRA_CLI + " " + args + " 2>&1");
}

inline bool mentions(const Outcome& outcome, const std::string& text) { return outcome.mentions(text); }

}  // namespace vertebra::test
