// The node's STATUS frames (docs/protocol.md, "STATUS"): the summary page every cycle, and one of the three
// error pages (frames, learning, I/O) every `error_page_every` cycles, in turn. Counters saturate at 65535.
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

// Sends (through send(message)) the error page that cycle `cycle` carries, if any: the node's own counters,
// its port's and its learner's.
template <hal::CanPort Port, class Send>
void send_error_page(std::uint8_t node, std::uint32_t cycle, std::uint8_t every, const NodeCounters& counters,
                     Port& port, const core::Counters& learner, Send&& send) {
  if (every == 0 || cycle % every != 0) return;
  const std::uint32_t page = (cycle / every) % 3u;
  const auto sat = [](std::uint32_t v) { return protocol::saturate_counter(v).raw; };
  if (page == 0) {
    protocol::StatusFrameErrors e;
    e.node = node;
    e.malformed_frames = sat(counters.malformed_frames);
    e.unknown_frames = sat(counters.unknown_frames);
    e.receive_overruns = sat(port.counters().receive_overruns);
    send(e);
  } else if (page == 1) {
    protocol::StatusLearningErrors e;
    e.node = node;
    e.missing_rewards = sat(counters.missing_rewards);
    e.missing_samples = sat(counters.missing_samples);
    e.table_overflows = sat(learner.table_full_evictions + learner.table_full_rejections);
    send(e);
  } else {
    protocol::StatusIoErrors e;
    e.node = node;
    // Every refused send is already in send_failures (the port's send_dropped counts the same frames).
    e.send_failures = sat(counters.send_failures);
    e.storage_errors = sat(counters.storage_errors);
    e.late_frames = sat(counters.late_frames);
    send(e);
  }
}

}  // namespace vertebra::app
