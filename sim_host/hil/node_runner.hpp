// `vertebra node`: one module of the robot as a Linux process on a SocketCAN interface. The firmware's
// app::ModuleNode runs unchanged over two raw CAN sockets: one is the node's own port, the other its
// SimulatedJointIo (SENSOR frames about this module in, MOTOR frames out), as a servo board on the bus would
// be. Its clock is the steady clock; it sleeps in poll() on both sockets and the stop signals, so it uses no
// CPU between frames, and it keeps running across simulator restarts (a new episode-start SYNC, or a jump in
// the cycle count, resets its cycle state; its learner keeps what it has learned). With frame loss or jitter its
// own port is a hal::FaultyPort, and it also wakes when a frame held back falls due.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/host/frame_faults.hpp"
#include "sim_host/hil/io_wait.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

struct NodeOptions {
  std::string iface;
  int module = 1;                 // module id, 1..profile.modules
  std::uint64_t run_seed = 1;     // the run's seed: the node's own is lockstep::module_seed(run_seed, module)
  // How long the node waits after SYNC for its REWARD and SENSOR before it decides without them. The robot
  // file's [learner] cycle_timeout is sized for a bus where the plant answers at once; between processes on a
  // shared machine a scheduling delay must never make a node act early (that would change what it learns).
  std::uint32_t cycle_timeout_us = 1000000;
  bool quiet = false;             // no start/stop lines on stderr
  // The module's persistent storage: its learner image (firmware/app/learner_image.hpp), restored at start when
  // the file is there, written on the service kSaveRules and removed on kEraseRules. "" for none (both refused).
  std::string image;
  // An image the node cannot use (another profile, another module's, corrupt) is never overwritten: false, the
  // node refuses to start and says why; true, it moves the file aside (FILE.<why>, image_files.hpp) and starts
  // with no rules.
  bool fresh_image = false;
  // Where the node keeps its cycle and state for a person or a test to read (status_file.hpp); "" for none.
  std::string status_file;
  // Frame loss and jitter on the node's own port (hal::FaultyPort, docs/robustness.md): each frame it receives
  // there is lost with probability `frame_loss`, otherwise delayed by up to `jitter_us` of wall-clock time, only
  // frames of the types in `faulty_types` (bit 1 << protocol::MessageType). Drawn from a generator seeded by the
  // node's seed. The joint's socket (the module's servo and encoder) is not touched, as in `vertebra learn`.
  double frame_loss = 0.0;
  std::uint64_t jitter_us = 0;
  std::uint32_t faulty_types = hal::FrameFaults::kAllTypes;
};

struct NodeReport {
  app::NodeCounters counters;
  hal::FrameFaultCounters frame_faults;  // what the loss and jitter did (zero without them)
  int stop_signal = 0;  // the signal that stopped it
};

// Runs until `stop` fires. An Error (interface missing or down, bad module id, profile refused) before the
// first frame; never fails once running.
Result<NodeReport> run_node(const app::RobotProfile& profile, const NodeOptions& options, StopSignals& stop);

}  // namespace vertebra::sim::hil
