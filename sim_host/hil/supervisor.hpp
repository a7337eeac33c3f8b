// `vertebra hil`'s process supervisor: starts the module nodes and the simulator as child processes, waits for
// the simulator, then stops the nodes (SIGTERM, then SIGKILL after a grace period) and says which child failed.
// A node that ends before the simulator has finished has failed (the simulator carries on without it, as with
// a module that dies on a real robot); so has one that needs SIGKILL, and a simulator that exits non-zero.
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

#include "sim_host/hil/io_wait.hpp"
#include "sim_host/hil/status_file.hpp"

namespace vertebra::sim::hil {

struct ChildSpec {
  std::string name;               // for messages: "node 3", "sim"
  std::vector<std::string> argv;  // argv[0] is the program to execute
};

struct ChildOutcome {
  std::string name;
  pid_t pid = -1;
  bool ok = false;
  std::string what;  // how it ended, for a person
};

struct SupervisorOutcome {
  bool ok = false;
  int stop_signal = 0;  // SIGINT/SIGTERM that interrupted the run (forwarded to every child), else 0
  std::vector<ChildOutcome> children;  // nodes in start order, then the simulator
};

struct SupervisorOptions {
  double grace_s = 2.0;   // between SIGTERM and SIGKILL when stopping the nodes
  bool announce = true;   // print "hil: started <name> (pid P)" on stdout as each child starts
  StatusFile* status = nullptr;  // where the supervisor keeps its state (status_file.hpp), or none
};

// Starts `nodes` (in order), then `sim`; returns when every child has ended. Each child runs in a process group
// of its own with the default signal mask, and gets SIGTERM when the supervisor dies (PR_SET_PDEATHSIG), so
// none outlives it. When `stop` fires, the simulator gets SIGTERM (it writes what it has and exits 130), then the
// nodes are stopped as usual; the outcome is then not ok and says which signal it was.
SupervisorOutcome supervise(const std::vector<ChildSpec>& nodes, const ChildSpec& sim, const SupervisorOptions& options,
                            StopSignals& stop);

}  // namespace vertebra::sim::hil
