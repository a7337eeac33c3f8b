// `vertebra hil`'s process supervisor: starts the module nodes and the simulator as child processes, waits for
// the simulator, then stops the nodes (SIGTERM, then SIGKILL after a grace period) and says which child failed.
// A node that ends before the simulator has finished has failed (the simulator carries on without it, as with
// a module that dies on a real robot); so has one that needs SIGKILL, and a simulator that exits non-zero.
// Nodes can also be stopped and started again at given simulated times (`hil --kill/--revive`): the supervisor
// follows the simulated time through a CycleSource (the simulator's SYNC frames), sends SIGKILL to the node at the
// first cycle of a kill it hears, and starts the same ChildSpec again at a revive's. A node killed so has not
// failed; one that dies unasked still has.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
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

// Where the supervisor learns the simulated time: a descriptor that is readable when there is news, and the
// latest cycle the simulator has begun (reading what is waiting), nullopt before the first.
class CycleSource {
 public:
  CycleSource() = default;
  CycleSource(const CycleSource&) = delete;
  CycleSource& operator=(const CycleSource&) = delete;
  virtual ~CycleSource() = default;
  virtual int fd() const = 0;
  virtual std::optional<std::uint32_t> cycle() = 0;
};

// A node stopped (SIGKILL) or started again, once the simulator has begun `cycle`.
struct NodeEvent {
  std::size_t node = 0;     // index into the nodes passed to supervise()
  std::uint32_t cycle = 0;
  bool start = false;       // false: SIGKILL; true: start its ChildSpec again
};

// What became of a NodeEvent: done at the cycle the supervisor had heard then, or not (the run ended first, or a
// start found the node still running, a kill found it gone).
struct NodeEventOutcome {
  NodeEvent event;
  bool done = false;
  std::uint32_t at_cycle = 0;
  pid_t pid = -1;  // the node's process killed or started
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
  std::vector<NodeEventOutcome> events;  // SupervisorOptions::events, in their order
};

struct SupervisorOptions {
  double grace_s = 2.0;   // between SIGTERM and SIGKILL when stopping the nodes
  bool announce = true;   // print "hil: started <name> (pid P)" on stdout as each child starts
  StatusFile* status = nullptr;  // where the supervisor keeps its state (status_file.hpp), or none
  std::vector<NodeEvent> events;  // kills and restarts, by cycle (ties in this order); need `cycles`
  CycleSource* cycles = nullptr;
  // Called with a node's index after its killed process has been reaped, before it is started again.
  std::function<void(std::size_t node)> before_restart;
};

// Starts `nodes` (in order), then `sim`; returns when every child has ended. Each child runs in a process group
// of its own with the default signal mask, and gets SIGTERM when the supervisor dies (PR_SET_PDEATHSIG), so
// none outlives it. When `stop` fires, the simulator gets SIGTERM (it writes what it has and exits 130), then the
// nodes are stopped as usual; the outcome is then not ok and says which signal it was.
SupervisorOutcome supervise(const std::vector<ChildSpec>& nodes, const ChildSpec& sim, const SupervisorOptions& options,
                            StopSignals& stop);

}  // namespace vertebra::sim::hil
