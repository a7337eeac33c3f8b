// What a module node counts: every frame it could not use and why, every cycle it could not close properly.
// The STATUS pages carry them (saturated to 16 bits); tests read them directly.
#pragma once

#include <cstdint>

namespace vertebra::app {

struct NodeCounters {
  std::uint32_t cycles = 0;            // SYNCs that opened a cycle
  std::uint32_t decisions = 0;         // outputs decided (one MOTOR and one SAMPLE each)
  std::uint32_t random_decisions = 0;  // of which random (no applicable law, or exploration)
  std::uint32_t missed_decisions = 0;  // cycles closed by the next SYNC before the node could act
  std::uint32_t cycle_jumps = 0;       // SYNC cycle numbers that did not follow the previous one
  std::uint32_t unknown_frames = 0;    // identifier outside the message set (or not a classic standard frame)
  std::uint32_t malformed_frames = 0;  // known identifier that did not decode (length, range)
  std::uint32_t late_frames = 0;       // REWARD, SAMPLE or SENSOR for a cycle that is not open
  std::uint32_t foreign_samples = 0;   // SAMPLE from a module id beyond this robot's modules
  std::uint32_t missing_rewards = 0;   // cycles whose REWARD never came (their samples are dropped)
  std::uint32_t missing_samples = 0;   // peers' SAMPLEs absent when their cycle was rewarded
  std::uint32_t broken_horizons = 0;   // cycles dropped because a reward of their horizon never came
  std::uint32_t missing_sensors = 0;   // decisions taken at the timeout without this cycle's SENSOR
  std::uint32_t rejected_samples = 0;  // samples the learner refused (out of the robot's ranges)
  std::uint32_t send_failures = 0;     // frames the port refused
  std::uint32_t encode_failures = 0;   // messages that did not encode (a bug: counted, never sent)
  std::uint32_t service_requests = 0;  // well-formed service requests served
  std::uint32_t service_errors = 0;    // service responses with an error status
  std::uint32_t storage_errors = 0;    // saves, erases and start-up restores of the learner image that failed
  std::uint32_t learn_units = 0;       // learner work units spent (wraps)
  std::uint32_t joint_stalls = 0;      // decisions whose previous targets the joint did not follow (joint_stall.hpp)
  // Liveness (neighbour_liveness.hpp): peers taken for dead after two silent cycles, peers heard again, and the
  // cycles at which this node's wiring (its feeder, or whether it plays the head) changed because of them.
  std::uint32_t peers_lost = 0;
  std::uint32_t peers_back = 0;
  std::uint32_t rewirings = 0;     // changes of the feeder or of the role
  std::uint32_t role_changes = 0;  // of which this node took the head's role, or gave it back
  std::uint32_t role_refusals = 0; // role changes whose rules the learner could not take (it kept its own)
  // Frame loss: cycles opened by REWARD(k) because SYNC(k+1) was not heard; phase inputs estimated because the
  // feeder's SAMPLE was not heard (module_node.hpp).
  std::uint32_t implied_syncs = 0;
  std::uint32_t estimated_phases = 0;
  std::uint32_t gapped_horizons = 0;  // cycles credited with fewer than H rewards (a REWARD in their horizon lost)
  std::uint32_t mended_samples = 0;   // lost peer SAMPLEs taken from the next one's repeat (module_node.hpp)
  std::uint32_t mended_rewards = 0;   // lost rewards taken from the next REWARD's repeat (reward_horizon.hpp)
};

}  // namespace vertebra::app
