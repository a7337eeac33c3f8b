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

// `env`: VAR=VALUE assignments for the command's environment alone ("" for none).
inline Outcome vertebra(const std::string& args, const std::string& env = "") {
  const std::string command = std::string("cd ") + VERTEBRA_SOURCE_DIR + " && " + (env.empty() ? "" : "env " + env + " ") +
                              VERTEBRA_CLI + " " + args + " 2>&1";
  Outcome outcome;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return outcome;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) outcome.output.append(buffer, n);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

inline bool mentions(const Outcome& outcome, const std::string& text) { return outcome.mentions(text); }

}  // namespace vertebra::test
