// Service request/response: read and set a module's parameters, read its rule table segment by segment,
// save and erase its rules. One client (a service tool or the plant) talks to one module at a time and waits
// for the response before the next request (as a CANopen SDO client does), so requests carry no transaction
// tag; responses echo the request's key (parameter id, rule and segment) so a stale response is recognised.
//
// Request to module j (identifier SERVICE_REQUEST | j), byte 0 = op:
//   kReadParam        DLC 2  [1] param id
//   kWriteParam       DLC 6  [1] param id, [2..5] value int32 (in the parameter's unit, within its range)
//   kReadRuleSegment  DLC 4  [1..2] rule index uint16, [3] segment index (0..kRuleRecordSegments-1)
//   kSaveRules        DLC 1
//   kEraseRules       DLC 1
// Response from module j (identifier SERVICE_RESPONSE | j), [0] op echoed, [1] ServiceError:
//   kReadParam, kWriteParam  DLC 7  [2] param id, [3..6] value int32 (the value in force after the request)
//   kReadRuleSegment         DLC 8  [2..3] rule index, [4] bits 0..6 segment index, bit 7 last segment,
//                                   [5..7] three bytes of the rule's record (protocol/rule_record.hpp)
//   kSaveRules, kEraseRules  DLC 4  [2..3] number of rules saved (0 after erase)
//   an unknown op            DLC 2  (status kUnknownOp, op byte echoed as received)
// On an error status the value/data fields carry whatever the node had (normally zero) and are not range
// checked; on kOk they are.
#pragma once

#include <array>
#include <cstdint>

#include "protocol/can_frame.hpp"
#include "protocol/ids.hpp"
#include "protocol/learner_limits.hpp"
#include "protocol/little_endian.hpp"
#include "protocol/result.hpp"

namespace vertebra::protocol {

enum class ServiceOp : std::uint8_t {
  kReadParam = 1,
  kWriteParam = 2,
  kReadRuleSegment = 3,
  kSaveRules = 4,
  kEraseRules = 5,
};

constexpr bool is_known_op(std::uint8_t op) { return op >= 1 && op <= 5; }

enum class ServiceError : std::uint8_t {
  kOk = 0,
  kUnknownOp = 1,
  kMalformedRequest = 2,  // wrong length for the op
  kUnknownParam = 3,
  kValueOutOfRange = 4,   // outside the parameter's range, or rejected by the node (e.g. d0 > d_max)
  kReadOnly = 5,
  kNoSuchRule = 6,        // rule index >= the node's rule count
  kNoSuchSegment = 7,
  kBusy = 8,              // the node cannot serve it now (e.g. a save in progress); retry later
  kStorageFailed = 9,
  kNotPermitted = 10,     // refused in the node's current state
};
inline constexpr std::uint8_t kMaxServiceError = 10;

// Parameters. Values are int32 in the unit given; `writable` is policy the node enforces (kReadOnly), the
// codec only checks [min, max].
enum class ParamId : std::uint8_t {
  kExplorationRate = 1,   // 1e-4 (0..1)
  kLearningEnabled = 2,   // 0 or 1
  kAlpha = 3,             // 1e-4, significance level of the law test
  kMinSupport = 4,        // samples
  kBaseDepth = 5,         // d0, predicates
  kMaxDepth = 6,          // d_max, predicates
  kSliceBudget = 7,       // work units per learning slice
  kRuleCount = 8,         // rules in the table (read-only)
  kCommonRuleCount = 9,   // rules without P (read-only)
  kSpecificRuleCount = 10,// rules with P = this module (read-only)
  kWindowFill = 11,       // samples in the experience window (read-only)
  kProtocolVersion = 12,  // kProtocolVersion (read-only)
  kNodeId = 13,           // this module's node id (read-only)
  kDecisionRule = 14,     // 0 = best law (the paper's), 1 = optimistic (core::DecisionRule)
  kOptimism = 15,         // 1e-4 standard deviations, the optimistic bound's bonus factor (0..100)
};

inline constexpr std::int32_t kProtocolVersion = 1;

struct ParamInfo {
  ParamId id;
  const char* name;
  const char* unit;  // "" for plain counts and booleans
  std::int32_t min;
  std::int32_t max;
  bool writable;
};

inline constexpr std::array<ParamInfo, 15> kParams = {{
    {ParamId::kExplorationRate, "exploration_rate", "1e-4", 0, ratio_floor(LearnerLimits::kMaxExploration), true},
    {ParamId::kLearningEnabled, "learning_enabled", "", 0, 1, true},
    {ParamId::kAlpha, "alpha", "1e-4", ratio_ceil(LearnerLimits::kMinAlpha), ratio_floor(LearnerLimits::kMaxAlpha),
     true},
    {ParamId::kMinSupport, "min_support", "samples", 1, 65535, true},
    {ParamId::kBaseDepth, "base_depth", "predicates", 1, 8, true},
    {ParamId::kMaxDepth, "max_depth", "predicates", 1, 8, true},
    {ParamId::kSliceBudget, "slice_budget", "work units", 1,
     static_cast<std::int32_t>(LearnerLimits::kMaxSliceBudget), true},
    {ParamId::kRuleCount, "rule_count", "rules", 0, 65535, false},
    {ParamId::kCommonRuleCount, "common_rule_count", "rules", 0, 65535, false},
    {ParamId::kSpecificRuleCount, "specific_rule_count", "rules", 0, 65535, false},
    {ParamId::kWindowFill, "window_fill", "samples", 0, 65535, false},
    {ParamId::kProtocolVersion, "protocol_version", "", 1, 255, false},
    {ParamId::kNodeId, "node_id", "", kFirstModuleId, kMaxModuleId, false},
    {ParamId::kDecisionRule, "decision_rule", "", 0, 1, true},
    {ParamId::kOptimism, "optimism", "1e-4", 0, ratio_floor(LearnerLimits::kMaxOptimism), true},
}};

// The description of a parameter id, or nullptr when the id is not a parameter.
constexpr const ParamInfo* find_param(std::uint8_t id) {
  for (const ParamInfo& info : kParams) {
    if (static_cast<std::uint8_t>(info.id) == id) return &info;
  }
  return nullptr;
}

constexpr bool param_value_in_range(std::uint8_t id, std::int32_t value) {
  const ParamInfo* info = find_param(id);
  return info != nullptr && value >= info->min && value <= info->max;
}

// Fields not used by the op are zero after decoding and ignored by encoding.
struct ServiceRequest {
  std::uint8_t node = 0;  // the module addressed
  ServiceOp op = ServiceOp::kReadParam;
  std::uint8_t param = 0;
  std::int32_t value = 0;
  std::uint16_t rule = 0;
  std::uint8_t segment = 0;

  static constexpr ServiceRequest read_param(std::uint8_t node, ParamId id) {
    return {node, ServiceOp::kReadParam, static_cast<std::uint8_t>(id), 0, 0, 0};
  }
  static constexpr ServiceRequest write_param(std::uint8_t node, ParamId id, std::int32_t value) {
    return {node, ServiceOp::kWriteParam, static_cast<std::uint8_t>(id), value, 0, 0};
  }
  static constexpr ServiceRequest read_rule_segment(std::uint8_t node, std::uint16_t rule, std::uint8_t segment) {
    return {node, ServiceOp::kReadRuleSegment, 0, 0, rule, segment};
  }
  static constexpr ServiceRequest save_rules(std::uint8_t node) { return {node, ServiceOp::kSaveRules, 0, 0, 0, 0}; }
  static constexpr ServiceRequest erase_rules(std::uint8_t node) {
    return {node, ServiceOp::kEraseRules, 0, 0, 0, 0};
  }
  friend constexpr bool operator==(const ServiceRequest&, const ServiceRequest&) = default;
};

inline constexpr std::uint8_t kRuleSegmentDataBytes = 3;

struct ServiceResponse {
  std::uint8_t node = 0;  // the module answering
  ServiceOp op = ServiceOp::kReadParam;  // may hold an unknown op value when status is kUnknownOp
  ServiceError status = ServiceError::kOk;
  std::uint8_t param = 0;                // read/write param
  std::int32_t value = 0;                // read/write param
  std::uint16_t rule = 0;                // read rule segment; also the saved rule count (save/erase)
  std::uint8_t segment = 0;              // read rule segment
  bool last = false;                     // read rule segment: this is the record's last segment
  std::array<std::uint8_t, kRuleSegmentDataBytes> data = {};  // read rule segment
  friend constexpr bool operator==(const ServiceResponse&, const ServiceResponse&) = default;
};

// The request's length for its op (0 for an unknown op) and the response's.
constexpr std::uint8_t request_length(ServiceOp op) {
  switch (op) {
    case ServiceOp::kReadParam: return 2;
    case ServiceOp::kWriteParam: return 6;
    case ServiceOp::kReadRuleSegment: return 4;
    case ServiceOp::kSaveRules:
    case ServiceOp::kEraseRules: return 1;
  }
  return 0;
}

inline constexpr std::uint8_t kUnknownOpResponseLength = 2;
constexpr std::uint8_t response_length(ServiceOp op) {
  switch (op) {
    case ServiceOp::kReadParam:
    case ServiceOp::kWriteParam: return 7;
    case ServiceOp::kReadRuleSegment: return 8;
    case ServiceOp::kSaveRules:
    case ServiceOp::kEraseRules: return 4;
  }
  return kUnknownOpResponseLength;
}

// Payload byte offsets, shared by the codec and the error mapping below.
inline constexpr std::uint8_t kRequestOpOffset = 0;
inline constexpr std::uint8_t kRequestParamOffset = 1;
inline constexpr std::uint8_t kRequestValueOffset = 2;
inline constexpr std::uint8_t kRequestRuleOffset = 1;
inline constexpr std::uint8_t kRequestSegmentOffset = 3;

// The error a node answers with when decode(frame, ServiceRequest&) returned `result` for `frame` (the op
// byte decides between "unknown op" and "malformed": a request without any byte counts as an unknown op 0).
constexpr ServiceError request_error(const CanFrame& frame, const CodecResult& result) {
  const std::uint8_t op_byte = frame.length > 0 ? frame.data[kRequestOpOffset] : 0;
  switch (result.status) {
    case CodecStatus::kOk: return ServiceError::kOk;
    case CodecStatus::kWrongLength:
      return is_known_op(op_byte) ? ServiceError::kMalformedRequest : ServiceError::kUnknownOp;
    case CodecStatus::kOutOfRange:
      switch (result.offset) {
        case kRequestOpOffset: return ServiceError::kUnknownOp;
        case kRequestParamOffset: return ServiceError::kUnknownParam;  // any rule index is representable
        case kRequestValueOffset: return ServiceError::kValueOutOfRange;
        case kRequestSegmentOffset: return ServiceError::kNoSuchSegment;
        default: return ServiceError::kMalformedRequest;
      }
    case CodecStatus::kMalformedFrame:
    case CodecStatus::kUnknownId:
    case CodecStatus::kWrongType: break;
  }
  return ServiceError::kMalformedRequest;
}

// The response a node sends for a request it refuses with `error`: the op echoed as received (so an unknown
// op gives the 2-byte form), the request's parameter, rule and segment echoed when the op has them.
constexpr ServiceResponse error_response(std::uint8_t node, const CanFrame& request, ServiceError error) {
  ServiceResponse response;
  response.node = node;
  response.status = error;
  const std::uint8_t op_byte = request.length > 0 ? request.data[kRequestOpOffset] : 0;
  response.op = static_cast<ServiceOp>(op_byte);
  if (!is_known_op(op_byte)) {
    response.status = ServiceError::kUnknownOp;
    return response;
  }
  const auto op = static_cast<ServiceOp>(op_byte);
  if ((op == ServiceOp::kReadParam || op == ServiceOp::kWriteParam) && request.length > kRequestParamOffset) {
    response.param = request.data[kRequestParamOffset];
  }
  if (op == ServiceOp::kReadRuleSegment && request.length > kRequestSegmentOffset) {
    response.rule = le::get_u16(&request.data[kRequestRuleOffset]);
    response.segment = static_cast<std::uint8_t>(request.data[kRequestSegmentOffset] & 0x7Fu);
  }
  return response;
}

constexpr const char* to_string(ServiceError error) {
  switch (error) {
    case ServiceError::kOk: return "ok";
    case ServiceError::kUnknownOp: return "unknown operation";
    case ServiceError::kMalformedRequest: return "malformed request";
    case ServiceError::kUnknownParam: return "unknown parameter";
    case ServiceError::kValueOutOfRange: return "value out of range";
    case ServiceError::kReadOnly: return "parameter is read-only";
    case ServiceError::kNoSuchRule: return "no such rule";
    case ServiceError::kNoSuchSegment: return "no such segment";
    case ServiceError::kBusy: return "busy";
    case ServiceError::kStorageFailed: return "storage failed";
    case ServiceError::kNotPermitted: return "not permitted in this state";
  }
  return "invalid service error";
}

}  // namespace vertebra::protocol
