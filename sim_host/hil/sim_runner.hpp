// `vertebra sim`: the simulator as the plant node on a SocketCAN interface, in lockstep with module nodes
// that run as other processes (`vertebra node`). One cycle k: PlantNode::begin_cycle sends SYNC(k), the SENSORs
// and REWARD(k-1); the simulator then waits on its socket until every live module's MOTOR(k), SAMPLE(k) and
// STATUS(k) are in, or the timeout passes (a module silent that long is failed, logged and left limp by
// PlantNode, and not waited for again until it speaks); then the physics steps one period. Waiting for the
// SAMPLEs too means that when SYNC(k+1) goes out every node already has every peer's SAMPLE(k) queued, so each
// node sees the same frames in the same order within a cycle as in the in-process run, and the learning log is
// the same for the same seed (docs/hil.md).
//
// Before cycle 0 it asks every module for its node id (a service request) until all have answered, so the
// nodes may start before or after it. After the last cycle it reads every module's rule table over the bus
// (the service transfer) and writes the files `vertebra learn` writes, plus the bus load it counted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/goal.hpp"
#include "sim_host/hil/io_wait.hpp"
#include "sim_host/lockstep/plant_faults.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::hil {

struct SimOptions {
  std::string iface;
  double seconds = 20.0;
  std::uint64_t seed = 1;
  std::string out;
  bool trajectory = true;
  bool realtime = false;           // start cycle k at wall time k x period (else as fast as the nodes answer)
  double timeout_s = 1.0;          // wall time a cycle waits for the modules before failing the silent ones
  double startup_timeout_s = 10.0; // wall time to wait for every node to answer before cycle 0
  bool progress = false;           // --progress on stderr (run_progress.hpp)
  // After the rule readout, ask every module to save its learner image (the service save-rules): for nodes
  // started with --image. summary.json's module_stats then say what each saved.
  bool save_images = false;
  Mission mission;                 // the goal and the reward (goal.hpp)
  std::string command_line;        // recorded in summary.json
  // Where the simulator keeps its cycle and state for a person or a test to read (status_file.hpp); "" for none.
  std::string status_file;
  // Faults of the body the plant node injects (plant_faults.hpp): stuck motors and sensor noise; none by default.
  std::vector<lockstep::MotorStick> sticks;
  double sensor_noise_sd = 0.0;
};

// Runs and writes DIR/{log.csv,learning.csv,summary.json,trajectory.bin,rules/}. Returns the summary, whose
// "interrupted" is true when `stop` ended the run early (the files then cover the cycles run).
Result<nlohmann::json> run_sim(const LoadedConfig& config, const app::RobotProfile& profile, const SimOptions& options,
                               StopSignals& stop);

}  // namespace vertebra::sim::hil
