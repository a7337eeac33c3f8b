// The fixed-size binary form of one rule, as the service transfer carries it (and as a node may store it).
//
// A rule of form (0), forall i (P(i), X1(i)..Xm(i), Y(i) -> r), in 15 bytes, little-endian:
//   [0]      neuron    0 = common rule (no P); j in 1..kMaxModuleId = specific to module j (P: i = j)
//   [1]      output    Y: output index 0..63, or 0xFF when the rule has no output predicate
//   [2..5]   inputs    X: per input k the level it requires (0..63), or 0xFF for no condition on input k
//   [6..7]   estimate  int16, mean reward of the samples it covers, 1e-4 m/s (|raw| <= 32767)
//   [8..9]   support   uint16, samples covered (saturates at 65535)
//   [10..11] spread    uint16, standard deviation of those rewards, 1e-4 m/s (saturates at 65535)
//   [12..13] p_value   uint16, p-value of its law test in 1/65535
//   [14]     flags     bit 0: the rule is a probabilistic law; other bits 0
// It travels in kRuleRecordSegments segments of kRuleSegmentDataBytes bytes: segment s holds bytes
// [3s, 3s+3); the last segment has the `last` bit set.
#pragma once

#include <array>
#include <cstdint>

#include "protocol/messages.hpp"
#include "protocol/result.hpp"
#include "protocol/service.hpp"

namespace vertebra::protocol {

inline constexpr std::uint8_t kRuleRecordSize = 15;
inline constexpr std::uint8_t kRuleRecordSegments = kRuleRecordSize / kRuleSegmentDataBytes;  // 5
static_assert(kRuleRecordSegments * kRuleSegmentDataBytes == kRuleRecordSize);

inline constexpr std::uint8_t kRuleCommon = 0;  // RuleRecord::neuron of a rule without P
inline constexpr std::uint8_t kRuleLaw = 0x01;
inline constexpr std::uint8_t kRuleFlagsMask = kRuleLaw;

using RuleBytes = std::array<std::uint8_t, kRuleRecordSize>;

struct RuleRecord {
  std::uint8_t neuron = kRuleCommon;
  std::uint8_t output = kAbsentLevel;
  std::array<std::uint8_t, kMaxInputs> inputs = {kAbsentLevel, kAbsentLevel, kAbsentLevel, kAbsentLevel};
  std::int16_t estimate = 0;
  std::uint16_t support = 0;
  std::uint16_t spread = 0;
  std::uint16_t p_value = 0;
  bool law = false;
  friend constexpr bool operator==(const RuleRecord&, const RuleRecord&) = default;
};

// kOutOfRange names the byte of the bad field; `out` is untouched on error.
CodecResult encode_rule_record(const RuleRecord& rule, RuleBytes& out);
CodecResult decode_rule_record(const RuleBytes& bytes, RuleRecord& out);

// The response carrying segment `segment` of a rule's bytes (status kOk). Fails with kOutOfRange when the
// segment index is not below kRuleRecordSegments or the node is not a module id.
CodecResult make_rule_segment(std::uint8_t node, std::uint16_t rule, const RuleBytes& bytes,
                              std::uint8_t segment, ServiceResponse& out);

// Collects the segment responses of one rule on the client side. Segments must arrive in order 0, 1, ...
enum class AssemblyStatus : std::uint8_t {
  kIncomplete,     // accepted; more segments expected
  kComplete,       // accepted the last segment: bytes() holds the record
  kWrongResponse,  // not a kOk segment response for the rule being assembled (ignored)
  kOutOfOrder,     // not the segment expected next (ignored; ask for next_segment() again)
  kBadLastFlag,    // the `last` bit is set on a middle segment or missing on the final one (ignored)
};

class RuleAssembler {
 public:
  constexpr void start(std::uint16_t rule) {
    rule_ = rule;
    next_ = 0;
    bytes_ = {};
  }
  AssemblyStatus add(const ServiceResponse& response);
  constexpr std::uint16_t rule() const { return rule_; }
  constexpr std::uint8_t next_segment() const { return next_; }
  constexpr bool complete() const { return next_ == kRuleRecordSegments; }
  constexpr const RuleBytes& bytes() const { return bytes_; }

 private:
  std::uint16_t rule_ = 0;
  std::uint8_t next_ = 0;
  RuleBytes bytes_ = {};
};

}  // namespace vertebra::protocol
