// `vertebra learn`'s fault flags (docs/robustness.md): --revive M@T, --stick M@T[=ANGLE], --frame-loss P,
// --jitter S, --faulty-frames TYPES, --sensor-noise SD. The parsers check the syntax and the module range and name what is wrong;
// lockstep::check_faults checks the rest against the run (a revive after a kill, jitter within the period).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim_host/lockstep/run_faults.hpp"

namespace vertebra::sim::cli {

struct FaultFlags {
  std::vector<std::string> revives;
  std::vector<std::string> sticks;
  double frame_loss = 0.0;
  double jitter_s = 0.0;
  double sensor_noise_sd = 0.0;
  std::string faulty_frames;  // "" = every type
};

void add_fault_flags(CLI::App& cmd, FaultFlags& flags);

// The faults the plant node injects (its stuck motors and sensor noise), for `vertebra sim` and `hil`, which have
// no in-process bus to lose frames on and no node of their own to stop.
struct PlantFaultFlags {
  std::vector<std::string> sticks;
  double sensor_noise_sd = 0.0;
};
void add_plant_fault_flags(CLI::App& cmd, PlantFaultFlags& flags);
// Parsed and checked against the robot (the error names the flag); `period` is the control period.
lockstep::FaultOptions plant_fault_options(const PlantFaultFlags& flags, int modules, double period);
// The same flags again, for a child `vertebra sim` (hil).
std::vector<std::string> plant_fault_args(const PlantFaultFlags& flags);

// Frame loss and jitter on a `vertebra node`'s own port (hal/host/frame_faults.hpp), for `vertebra node` and, for
// every node it starts, `vertebra hil`. The delay is wall-clock time on the node.
struct NodeFaultFlags {
  double frame_loss = 0.0;
  double jitter_s = 0.0;
  std::string faulty_frames;  // "" = every type
};
void add_node_fault_flags(CLI::App& cmd, NodeFaultFlags& flags);
// Parsed and checked as `vertebra learn` checks its --frame-loss, --jitter and --faulty-frames (the same errors);
// `period` is the control period.
lockstep::FaultOptions node_fault_options(const NodeFaultFlags& flags, int modules, double period);
// The same flags again, for a child `vertebra node` (hil); none when no fault is set.
std::vector<std::string> node_fault_args(const NodeFaultFlags& flags);

// MODULE@SECONDS, as --kill takes it.
lockstep::ModuleKill parse_kill(const std::string& text, int modules);
// MODULE@SECONDS, as --revive takes it.
lockstep::ModuleRevive parse_revive(const std::string& text, int modules);
// MODULE@SECONDS or MODULE@SECONDS=ANGLE (rad).
lockstep::MotorStick parse_stick(const std::string& text, int modules);

lockstep::FaultOptions fault_options(const FaultFlags& flags, int modules);

}  // namespace vertebra::sim::cli
