// Starting a child process for the host-in-the-loop runners: fork and exec, with a failed exec reported back
// through a close-on-exec pipe (so "cannot execute X: No such file or directory" comes from the parent, before
// it waits for a child that never ran), the default signal mask restored in the child, and a parent-death signal
// so that no child outlives its runner.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

struct SpawnOptions {
  int death_signal = 0;        // sent to the child when its parent dies (PR_SET_PDEATHSIG); 0 for none
  bool own_group = false;      // the child leads a process group of its own
  bool search_path = false;    // argv[0] without a '/' is looked up in PATH (execvp)
  int output_fd = -1;          // the child's standard output and error, when >= 0
};

struct Spawned {
  pid_t pid = -1;
};

// Starts argv (argv[0] the program). An Error ("cannot execute PROGRAM: REASON") only when the child could not be
// created or its exec failed; then *exec_errno, when given, is the exec's errno (0 when fork failed).
Result<Spawned> spawn(const std::vector<std::string>& argv, const SpawnOptions& options, int* exec_errno = nullptr);

}  // namespace vertebra::sim::hil
