// The 15-byte rule record, its segments, and the client-side assembler.
#include "protocol/rule_record.hpp"

#include "protocol/codec_detail.hpp"
#include "protocol/little_endian.hpp"

namespace vertebra::protocol {

using detail::out_of_range;

namespace {

constexpr bool neuron_valid(std::uint8_t neuron) { return neuron == kRuleCommon || is_module_id(neuron); }

// Every field check, shared by encode and decode; returns the offending byte or kNoOffset.
constexpr std::uint8_t first_bad_field(const RuleRecord& rule) {
  if (!neuron_valid(rule.neuron)) return 0;
  if (!is_level_or_absent(rule.output)) return 1;
  for (std::uint8_t k = 0; k < kMaxInputs; ++k) {
    if (!is_level_or_absent(rule.inputs[k])) return static_cast<std::uint8_t>(2 + k);
  }
  if (!speed_raw_in_range(rule.estimate)) return 6;
  return kNoOffset;
}

}  // namespace

CodecResult encode_rule_record(const RuleRecord& rule, RuleBytes& out) {
  const std::uint8_t bad = first_bad_field(rule);
  if (bad != kNoOffset) return out_of_range(bad);
  RuleBytes bytes = {};
  bytes[0] = rule.neuron;
  bytes[1] = rule.output;
  for (std::uint8_t k = 0; k < kMaxInputs; ++k) bytes[2 + k] = rule.inputs[k];
  le::put_i16(bytes.data() + 6, rule.estimate);
  le::put_u16(bytes.data() + 8, rule.support);
  le::put_u16(bytes.data() + 10, rule.spread);
  le::put_u16(bytes.data() + 12, rule.p_value);
  bytes[14] = rule.law ? kRuleLaw : 0u;
  out = bytes;
  return CodecResult::success();
}

CodecResult decode_rule_record(const RuleBytes& bytes, RuleRecord& out) {
  RuleRecord rule;
  rule.neuron = bytes[0];
  rule.output = bytes[1];
  for (std::uint8_t k = 0; k < kMaxInputs; ++k) rule.inputs[k] = bytes[2 + k];
  rule.estimate = le::get_i16(bytes.data() + 6);
  rule.support = le::get_u16(bytes.data() + 8);
  rule.spread = le::get_u16(bytes.data() + 10);
  rule.p_value = le::get_u16(bytes.data() + 12);
  const std::uint8_t bad = first_bad_field(rule);
  if (bad != kNoOffset) return out_of_range(bad);
  if ((bytes[14] & ~kRuleFlagsMask) != 0) return out_of_range(14);
  rule.law = (bytes[14] & kRuleLaw) != 0;
  out = rule;
  return CodecResult::success();
}

CodecResult make_rule_segment(std::uint8_t node, std::uint16_t rule, const RuleBytes& bytes, std::uint8_t segment,
                              ServiceResponse& out) {
  if (!is_module_id(node)) return out_of_range(kNoOffset);
  if (segment >= kRuleRecordSegments) return out_of_range(4);
  ServiceResponse response;
  response.node = node;
  response.op = ServiceOp::kReadRuleSegment;
  response.status = ServiceError::kOk;
  response.rule = rule;
  response.segment = segment;
  response.last = segment == kRuleRecordSegments - 1;
  for (std::uint8_t i = 0; i < kRuleSegmentDataBytes; ++i) {
    response.data[i] = bytes[static_cast<std::size_t>(segment * kRuleSegmentDataBytes + i)];
  }
  out = response;
  return CodecResult::success();
}

AssemblyStatus RuleAssembler::add(const ServiceResponse& response) {
  if (response.op != ServiceOp::kReadRuleSegment || response.status != ServiceError::kOk ||
      response.rule != rule_ || complete()) {
    return AssemblyStatus::kWrongResponse;
  }
  if (response.segment != next_) return AssemblyStatus::kOutOfOrder;
  const bool final_segment = next_ == kRuleRecordSegments - 1;
  if (response.last != final_segment) return AssemblyStatus::kBadLastFlag;
  for (std::uint8_t i = 0; i < kRuleSegmentDataBytes; ++i) {
    bytes_[static_cast<std::size_t>(next_ * kRuleSegmentDataBytes + i)] = response.data[i];
  }
  ++next_;
  return complete() ? AssemblyStatus::kComplete : AssemblyStatus::kIncomplete;
}

}  // namespace vertebra::protocol
