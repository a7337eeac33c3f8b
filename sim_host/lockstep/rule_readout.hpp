// Reads a module's rule table over the bus with the service transfer (protocol/service.hpp): "read param
// rule_count", then for every rule index "read rule segment" 0..4, assembled by protocol::RuleAssembler and
// checked by decode_rule_record. Both runners use it after their last cycle, so the rule files come from what
// the firmware sends on the wire, whichever bus carried it.
//
// The client waits for each response before the next request (as the protocol asks). `Wait` is how the
// runner waits for a frame: `bool wait(CanFrame& out)` returns the next frame the port received, or false when
// none came in its time (the in-process runner polls the node and reads the port; the SocketCAN runner waits
// on the socket). Frames that are not the awaited response (other traffic, stale responses) are skipped; a
// request that gets no answer is sent again, up to `attempts` times, then the read fails naming the module and
// the request.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_port.hpp"
#include "protocol/codec.hpp"
#include "protocol/ids.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/service.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::lockstep {

struct ReadoutOptions {
  int attempts = 3;           // sends of one request before giving up
  int frames_per_wait = 64;   // frames skipped while waiting for one response before the request counts as lost
};

namespace readout_detail {

inline bool answers(const protocol::ServiceResponse& r, const protocol::ServiceRequest& q) {
  if (r.node != q.node || r.op != q.op) return false;
  if (q.op == protocol::ServiceOp::kReadParam || q.op == protocol::ServiceOp::kWriteParam) return r.param == q.param;
  if (q.op == protocol::ServiceOp::kReadRuleSegment) return r.rule == q.rule && r.segment == q.segment;
  return true;
}

inline std::string describe(const protocol::ServiceRequest& q) {
  if (q.op == protocol::ServiceOp::kReadRuleSegment) {
    return "read rule segment (rule " + std::to_string(q.rule) + ", segment " + std::to_string(q.segment) + ")";
  }
  if (q.op == protocol::ServiceOp::kReadParam) {
    const protocol::ParamInfo* info = protocol::find_param(q.param);
    return std::string("read param ") + (info != nullptr ? info->name : std::to_string(q.param).c_str());
  }
  return "service op " + std::to_string(static_cast<int>(q.op));
}

}  // namespace readout_detail

// One request, one response (any status): the response, or an Error after `attempts` unanswered sends.
template <hal::CanPort Port, class Wait>
Result<protocol::ServiceResponse> service_call(Port& port, const protocol::ServiceRequest& request, Wait&& wait,
                                               const ReadoutOptions& options = {}) {
  protocol::CanFrame out;
  if (!protocol::encode(request, out).ok()) {
    return Error{"module " + std::to_string(request.node) + ": cannot encode " + readout_detail::describe(request)};
  }
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    if (port.send(out) != hal::SendStatus::kOk) continue;
    for (int skipped = 0; skipped < options.frames_per_wait; ++skipped) {
      protocol::CanFrame in;
      if (!wait(in)) break;
      const protocol::Classified c = protocol::classify(in.id);
      if (c.type != protocol::MessageType::kServiceResponse || c.node != request.node) continue;
      protocol::ServiceResponse response;
      if (!protocol::decode(in, response).ok()) continue;
      if (readout_detail::answers(response, request)) return response;
    }
  }
  return Error{"module " + std::to_string(request.node) + " did not answer " + readout_detail::describe(request) +
               " (" + std::to_string(options.attempts) + " attempts)"};
}

// Every rule of module `module`'s table, in table order (laws and candidates; RuleRecord::law tells which).
template <hal::CanPort Port, class Wait>
Result<std::vector<protocol::RuleRecord>> read_rule_table(Port& port, std::uint8_t module, Wait&& wait,
                                                          const ReadoutOptions& options = {}) {
  const std::string who = "module " + std::to_string(module);
  auto count = service_call(port, protocol::ServiceRequest::read_param(module, protocol::ParamId::kRuleCount), wait,
                            options);
  if (!count) return count.error();
  if (count->status != protocol::ServiceError::kOk) {
    return Error{who + " refused to give its rule count: " + protocol::to_string(count->status)};
  }
  if (count->value < 0 || count->value > 0xFFFF) {
    return Error{who + " reported an impossible rule count " + std::to_string(count->value)};
  }
  std::vector<protocol::RuleRecord> rules;
  rules.reserve(static_cast<std::size_t>(count->value));
  protocol::RuleAssembler assembler;
  for (int r = 0; r < count->value; ++r) {
    const auto index = static_cast<std::uint16_t>(r);
    assembler.start(index);
    while (!assembler.complete()) {
      const std::uint8_t segment = assembler.next_segment();
      auto response =
          service_call(port, protocol::ServiceRequest::read_rule_segment(module, index, segment), wait, options);
      if (!response) return response.error();
      if (response->status != protocol::ServiceError::kOk) {
        return Error{who + " refused rule " + std::to_string(r) + " segment " + std::to_string(segment) + ": " +
                     protocol::to_string(response->status)};
      }
      const protocol::AssemblyStatus s = assembler.add(*response);
      if (s != protocol::AssemblyStatus::kIncomplete && s != protocol::AssemblyStatus::kComplete) {
        return Error{who + " sent an inconsistent segment " + std::to_string(segment) + " of rule " +
                     std::to_string(r)};
      }
    }
    protocol::RuleRecord record;
    const protocol::CodecResult decoded = protocol::decode_rule_record(assembler.bytes(), record);
    if (!decoded.ok()) {
      return Error{who + " sent rule " + std::to_string(r) + " with a bad record (" +
                   protocol::to_string(decoded.status) + " at byte " + std::to_string(decoded.offset) + ")"};
    }
    rules.push_back(record);
  }
  return rules;
}

}  // namespace vertebra::sim::lockstep
