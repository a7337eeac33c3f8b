// The module node (app::ModuleNode) driven through its CAN port by the board's scripted plant
// (firmware/boards/mps2_an386/synthetic/scripted_plant.hpp, which describes the script), the same way on the host
// and on the target, so the two reports can be compared text for text (target.node.report_matches_host).
// The node's port is a board::LoopbackCanPort, its joint and clock are the script's, and its storage is a
// hal::TwoSectorStorage on emulated flash in an array (a copy of the array is a module restarted with that
// flash). Freestanding (no heap, no I/O): the report goes
// through the caller's `write`.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/module_node.hpp"
#include "firmware/app/robot_profile.hpp"
#include "firmware/boards/mps2_an386/board_flash.hpp"
#include "firmware/boards/mps2_an386/loopback_can_port.hpp"
#include "firmware/boards/mps2_an386/synthetic/scripted_plant.hpp"
#include "hal/emulated_flash.hpp"
#include "hal/storage.hpp"
#include "hal/two_sector_storage.hpp"
#include "protocol/codec.hpp"
#include "tests/target/scenarios/planted_scenario.hpp"

namespace vertebra::scenario {

using board::synthetic::kNodeCycles;
using board::synthetic::kNodeModule;
using board::synthetic::kNodeSeed;
using board::synthetic::kSnakeJoints;
using board::synthetic::node_profile;
using board::synthetic::NodeOutcome;
using board::synthetic::ScriptedPlant;
using board::synthetic::ScriptedClock;
using board::synthetic::ScriptedJoint;

using NodePort = board::LoopbackCanPort<64>;
using NodeStorage = hal::TwoSectorStorage<hal::EmulatedFlash>;
using ScenarioNode = app::ModuleNode<NodePort, ScriptedJoint, ScriptedClock, NodeStorage>;

// The board's sector size and program unit (board_flash.hpp), so that the rig's storage is the node image's.
inline constexpr std::size_t kFlashSector = board::kStorageSectorBytes;
static_assert(app::kMaxImageSize<app::Cap> + NodeStorage::kHeaderSize <= kFlashSector);

// One node and everything around it, its storage two sectors of emulated flash in `flash_memory` (erased at
// construction, as a new part's). Tens of KiB: keep it static.
struct NodeRig {
  NodeRig() { (void)storage.erase(); }
  NodePort port{};
  ScriptedJoint joint{};
  ScriptedClock clock{};
  std::array<std::uint8_t, board::kStorageSectors * kFlashSector> flash_memory{};
  hal::EmulatedFlash flash{flash_memory.data(), board::kStorageSectors, kFlashSector, board::kStorageProgramUnit};
  NodeStorage storage{flash, 0};
  ScenarioNode node{port, joint, clock, &storage};
};

// Initialises rig.node (restoring its image, if the storage has one) and runs `cycles` cycles of the script.
inline NodeOutcome run_node(NodeRig& rig, std::uint32_t cycles) {
  rig.joint.commands = 0;
  if (rig.node.init(node_profile(), kNodeModule, kNodeSeed) != app::NodeInitError::kOk) return NodeOutcome{};
  ScriptedPlant script(cycles);
  for (std::uint32_t k = 0; k < cycles; ++k) {
    script.begin_cycle(rig);
    rig.node.poll();
    script.end_cycle(rig);
  }
  NodeOutcome out = script.outcome();
  out.init_ok = true;
  return out;
}

// A service request to the node and its response (status kOk expected by the caller).
inline protocol::ServiceResponse ask(NodeRig& rig, const protocol::ServiceRequest& request) {
  return ScriptedPlant::ask(rig, request);
}

// The report both sides print: the node's rule table and counters (planted_scenario.hpp's dump_table), the
// outcome's counts, and the node's own counters.
inline std::uint32_t report_node(const NodeRig& rig, const NodeOutcome& o, const char* name, Write write) {
  write("=== node ");
  write(name);
  write(" begin ===\n");
  Fnv1a hash;
  auto emit = [&hash, write](const char* text) {
    hash.add(text);
    write(text);
  };
  char number[24];
  auto field = [&](const char* label, std::uint64_t v) {
    emit(label);
    detail::put_unsigned(number, sizeof number, v);
    emit(number);
    emit("\n");
  };
  field("cycles ", o.cycles);
  field("joint_commands ", o.joint_commands);
  field("own_samples ", o.own_samples);
  field("status_frames ", o.status_frames);
  field("copies ", o.copies);
  field("copies_last_quarter ", o.copies_last_quarter);
  const app::NodeCounters& c = rig.node.counters();
  field("node.decisions ", c.decisions);
  field("node.random_decisions ", c.random_decisions);
  field("node.missing_rewards ", c.missing_rewards);
  field("node.missing_samples ", c.missing_samples);
  field("node.malformed_frames ", c.malformed_frames);
  field("node.send_failures ", c.send_failures);
  field("node.common_rules ", rig.node.common_rules());
  field("node.specific_rules ", rig.node.specific_rules());
  const std::uint32_t table = dump_table(rig.node.learner(), write);
  field("table_fnv1a ", table);
  write("=== node ");
  write(name);
  write(" end: fnv1a=");
  detail::put_unsigned(number, sizeof number, hash.value());
  write(number);
  write(" ===\n");
  return hash.value();
}

}  // namespace vertebra::scenario
