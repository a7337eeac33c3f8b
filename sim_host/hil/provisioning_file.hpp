// The provisioning record (firmware/app/provisioning_record.hpp) on the host: what a module image is told at
// boot about itself and its robot, built exactly as `vertebra node` builds its node's inputs, and written to a
// file that QEMU loads into the module's config page, as a factory programmer would write it to flash.
#pragma once

#include <cstdint>
#include <string>

#include "firmware/app/provisioning_record.hpp"
#include "firmware/app/robot_profile.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::hil {

// Module `module` of `robot` in a run of seed `run_seed`, as run_node() starts it: the robot's profile with
// the node's cycle timeout (NodeOptions::cycle_timeout_us), the module id and lockstep::module_seed(run_seed,
// module). An Error when the robot has no module `module`, worded as `vertebra node --id` reports it.
Result<app::Provisioning> node_provisioning(const app::RobotProfile& robot, int module, std::uint64_t run_seed,
                                            std::uint32_t cycle_timeout_us);

// Writes the record of `provisioning` to `path` (replacing the file): exactly app::kProvisioningBytes bytes.
// An Error naming the path and the system's reason when the file cannot be written, and, before anything is
// written, when the record is one the module would refuse (decode_provisioning()'s reason).
Result<void> write_provisioning_file(const std::string& path, const app::Provisioning& provisioning);

}  // namespace vertebra::sim::hil
