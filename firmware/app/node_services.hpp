// The node's side of the service requests (docs/protocol.md, "Service request and response") that read and
// write parameters and read the rule table, as functions of the learner they serve. The requests that save and
// erase the learner image are node_persistence.hpp's.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "firmware/app/robot_profile.hpp"
#include "firmware/app/status_pages.hpp"
#include "firmware/core/config.hpp"
#include "firmware/core/stats.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/service.hpp"
#include "protocol/units.hpp"

namespace vertebra::app::services {

// A learner parameter in the protocol's ratio unit (1e-4), rounded to nearest.
inline std::int32_t ratio_to_raw(float x) {
  return protocol::to_fixed<std::int32_t>(x, static_cast<float>(protocol::kRatioUnitsPerOne),
                                          std::numeric_limits<std::int32_t>::min(),
                                          std::numeric_limits<std::int32_t>::max())
      .raw;
}

// The value of parameter `id` in force: the learner's, or the node's own (learning, node id, counts).
template <class Learner>
[[nodiscard]] protocol::ServiceError read_param(const Learner& learner, bool learning, std::uint8_t node_id, std::uint8_t id,
                                  std::int32_t& value) {
  const core::LearnerParams& p = learner.params();
  switch (static_cast<protocol::ParamId>(id)) {
    case protocol::ParamId::kExplorationRate: value = ratio_to_raw(p.exploration); break;
    case protocol::ParamId::kLearningEnabled: value = learning ? 1 : 0; break;
    case protocol::ParamId::kAlpha: value = ratio_to_raw(p.alpha); break;
    case protocol::ParamId::kMinSupport: value = p.min_support; break;
    case protocol::ParamId::kBaseDepth: value = p.d0; break;
    case protocol::ParamId::kMaxDepth: value = p.d_max; break;
    case protocol::ParamId::kSliceBudget: value = static_cast<std::int32_t>(p.slice_budget); break;
    case protocol::ParamId::kRuleCount: value = static_cast<std::int32_t>(learner.rule_count()); break;
    case protocol::ParamId::kCommonRuleCount: value = count_laws(learner, false); break;
    case protocol::ParamId::kSpecificRuleCount: value = count_laws(learner, true); break;
    case protocol::ParamId::kWindowFill: value = static_cast<std::int32_t>(learner.window_size()); break;
    case protocol::ParamId::kProtocolVersion: value = protocol::kProtocolVersion; break;
    case protocol::ParamId::kNodeId: value = node_id; break;
    case protocol::ParamId::kDecisionRule: value = p.decision == core::DecisionRule::kOptimistic ? 1 : 0; break;
    case protocol::ParamId::kOptimism: value = ratio_to_raw(p.optimism); break;
    default: return protocol::ServiceError::kUnknownParam;
  }
  return protocol::ServiceError::kOk;
}

// Writes parameter `id`: `learning` (the service's learning switch) or the learner's, which keeps its window and
// rules (Learner::set_params); a parameter set the learner rejects (d0 > d_max, ...) changes nothing.
template <class Learner>
[[nodiscard]] protocol::ServiceError write_param(Learner& learner, bool& learning, std::uint8_t id, std::int32_t value) {
  const protocol::ParamInfo* info = protocol::find_param(id);
  if (info == nullptr) return protocol::ServiceError::kUnknownParam;
  if (!info->writable) return protocol::ServiceError::kReadOnly;
  if (value < info->min || value > info->max) return protocol::ServiceError::kValueOutOfRange;
  if (static_cast<protocol::ParamId>(id) == protocol::ParamId::kLearningEnabled) {
    learning = value != 0;
    return protocol::ServiceError::kOk;
  }
  core::LearnerParams p = learner.params();
  const float ratio = static_cast<float>(value) / static_cast<float>(protocol::kRatioUnitsPerOne);
  switch (static_cast<protocol::ParamId>(id)) {
    case protocol::ParamId::kExplorationRate: p.exploration = ratio; break;
    case protocol::ParamId::kAlpha: p.alpha = ratio; break;
    case protocol::ParamId::kMinSupport: p.min_support = static_cast<std::uint16_t>(value); break;
    case protocol::ParamId::kBaseDepth: p.d0 = static_cast<std::uint8_t>(value); break;
    case protocol::ParamId::kMaxDepth: p.d_max = static_cast<std::uint8_t>(value); break;
    case protocol::ParamId::kSliceBudget: p.slice_budget = static_cast<std::uint32_t>(value); break;
    case protocol::ParamId::kDecisionRule:
      p.decision = value != 0 ? core::DecisionRule::kOptimistic : core::DecisionRule::kBestLaw;
      break;
    case protocol::ParamId::kOptimism: p.optimism = ratio; break;
    default: return protocol::ServiceError::kReadOnly;
  }
  if (!learner.set_params(p).ok()) return protocol::ServiceError::kValueOutOfRange;
  return protocol::ServiceError::kOk;
}

// The estimate a rule record carries: the exact mean truncated towards zero, in speed units, saturated. (Not
// core::mean_raw() rounded: that would change about half of the records' estimates, and with them the rule files
// the runners write from the records.)
inline std::int16_t record_estimate(const core::Stats& s) {
  const std::int64_t mean = s.n == 0 ? 0 : s.sum / static_cast<std::int64_t>(s.n);
  if (mean > 32767) return 32767;
  if (mean < -32767) return -32767;
  return static_cast<std::int16_t>(mean);
}

// The standard deviation a rule record carries, in speed units, rounded and saturated. Computed in double from
// the sums (not core::stddev_raw(), whose float result rounds to another integer for about 1 rule in 1,000).
inline std::uint16_t record_spread(const core::Stats& s) {
  if (s.n < 2) return 0;
  const double n = static_cast<double>(s.n);
  const double mean = static_cast<double>(s.sum) / n;
  double var = (static_cast<double>(s.sum_sq) - n * mean * mean) / (n - 1.0);
  if (var < 0.0) var = 0.0;
  const double sd = std::sqrt(var);
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): sd >= 0, where +0.5 rounds to nearest.
  return sd >= 65535.0 ? std::uint16_t{65535} : static_cast<std::uint16_t>(sd + 0.5);
}

// Rule `index` of the learner's table as the 15-byte record a read-rule-segment request transfers.
template <class Learner>
[[nodiscard]] protocol::ServiceError rule_bytes(const Learner& learner, std::uint16_t index, protocol::RuleBytes& out) {
  if (index >= learner.rule_count()) return protocol::ServiceError::kNoSuchRule;
  const core::RuleInfo<Cap> info = learner.rule(index);
  protocol::RuleRecord rec;
  rec.neuron = info.premise.specific() ? static_cast<std::uint8_t>(info.premise.neuron + 1) : protocol::kRuleCommon;
  rec.output = info.premise.output;
  for (std::size_t k = 0; k < Cap::kInputs; ++k) {
    rec.inputs[k] = info.premise.levels[k] == core::kNone ? protocol::kAbsentLevel : info.premise.levels[k];
  }
  rec.estimate = record_estimate(info.stats);
  rec.support = info.stats.n;
  rec.spread = record_spread(info.stats);
  rec.p_value = protocol::probability_to_raw(learner.p_value(index)).raw;
  rec.law = info.law;
  return protocol::encode_rule_record(rec, out).ok() ? protocol::ServiceError::kOk
                                                      : protocol::ServiceError::kNoSuchRule;
}

}  // namespace vertebra::app::services
