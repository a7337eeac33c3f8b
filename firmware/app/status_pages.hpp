// The node's STATUS frames (docs/protocol.md, "STATUS"): the summary page every cycle, and one of the seven error
// pages (frames, learning, I/O, liveness, role and joint, lost and mended frames) every `error_page_every`
// cycles, in turn. Counters saturate at 65535.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
#include "firmware/core/counters.hpp"
#include "hal/can_port.hpp"
#include "protocol/messages.hpp"
#include "protocol/units.hpp"

namespace vertebra::app {

// Laws in the learner's table, common (no P) or specific (P = this module), saturated to 16 bits.
template <class Learner>
std::uint16_t count_laws(const Learner& learner, bool specific) {
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<Cap> r = learner.rule(i);
    if (r.law && r.premise.specific() == specific) ++n;
  }
  return static_cast<std::uint16_t>(n > 0xFFFFu ? 0xFFFFu : n);
}

// The node's wiring as the liveness page carries it: the module whose phase it follows, and whether it plays
// the head (module_node.hpp's feeder() and role(), 0-based neurons).
struct Wiring {
  std::uint8_t feeder_neuron = 0;
  bool plays_head = false;
};

// Sends (through send(message)) the error page that cycle `cycle` carries, if any: the node's own counters,
// its port's and its learner's. The pages come in the order of protocol::StatusPage, one every `every`
// cycles, so a full turn takes kStatusErrorPageCount x `every` cycles.
template <hal::CanPort Port, class Send>
void send_error_page(std::uint8_t node, std::uint32_t cycle, std::uint8_t every, const NodeCounters& counters,
                     Port& port, const core::Counters& learner, Wiring wiring, Send&& send) {
  if (every == 0 || cycle % every != 0) return;
  const auto page = static_cast<protocol::StatusPage>(1u + (cycle / every) % protocol::kStatusErrorPageCount);
  const auto sat = [](std::uint32_t v) { return protocol::saturate_counter(v).raw; };
  switch (page) {
    case protocol::StatusPage::kSummary: return;  // not an error page (the index starts at 1)
    case protocol::StatusPage::kFrameErrors: {
      protocol::StatusFrameErrors e;
      e.node = node;
      e.malformed_frames = sat(counters.malformed_frames);
      e.unknown_frames = sat(counters.unknown_frames);
      e.receive_overruns = sat(port.counters().receive_overruns);
      send(e);
      return;
    }
    case protocol::StatusPage::kLearningErrors: {
      protocol::StatusLearningErrors e;
      e.node = node;
      e.missing_rewards = sat(counters.missing_rewards);
      e.missing_samples = sat(counters.missing_samples);
      e.table_overflows = sat(learner.table_full_evictions + learner.table_full_rejections);
      send(e);
      return;
    }
    case protocol::StatusPage::kIoErrors: {
      protocol::StatusIoErrors e;
      e.node = node;
      // Every refused send is already in send_failures (the port's send_dropped counts the same frames).
      e.send_failures = sat(counters.send_failures);
      e.storage_errors = sat(counters.storage_errors);
      e.late_frames = sat(counters.late_frames);
      send(e);
      return;
    }
    case protocol::StatusPage::kLiveness: {
      protocol::StatusLiveness e;
      e.node = node;
      e.feeder_module = static_cast<std::uint8_t>(wiring.feeder_neuron + 1u);
      e.plays_head = wiring.plays_head;
      e.peers_lost = sat(counters.peers_lost);
      e.peers_back = sat(counters.peers_back);
      e.rewirings = sat(counters.rewirings);
      send(e);
      return;
    }
    case protocol::StatusPage::kRoleAndJoint: {
      protocol::StatusRoleAndJoint e;
      e.node = node;
      e.role_changes = sat(counters.role_changes);
      e.role_refusals = sat(counters.role_refusals);
      e.joint_stalls = sat(counters.joint_stalls);
      send(e);
      return;
    }
    case protocol::StatusPage::kLostFrames: {
      protocol::StatusLostFrames e;
      e.node = node;
      e.implied_syncs = sat(counters.implied_syncs);
      e.missing_sensors = sat(counters.missing_sensors);
      e.estimated_phases = sat(counters.estimated_phases);
      send(e);
      return;
    }
    case protocol::StatusPage::kMendedFrames: {
      protocol::StatusMendedFrames e;
      e.node = node;
      e.mended_samples = sat(counters.mended_samples);
      e.mended_rewards = sat(counters.mended_rewards);
      e.gapped_horizons = sat(counters.gapped_horizons);
      send(e);
      return;
    }
  }
}

}  // namespace vertebra::app
