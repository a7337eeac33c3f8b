// A module's laws as text, one a line, in rulemine's form ("forall i: (i=3) & (x1=2) & (y=4) -> r=0.173
// (n=57)"), sorted by premise length, then estimate (highest first).
//
// format_rule_records works from the rule records a node sends over the bus (protocol/rule_record.hpp): both
// runners read each module's table through the service transfer and print it with this, so their rule files
// agree. A record carries the estimate as an integer mean in speed units (the node truncates the exact mean),
// so r is that mean times the reward scale: formatted from the learner's exact sums it could differ in the last
// digit, and in the order of rules whose means differ by less than one unit.
#pragma once

#include <string>
#include <vector>

#include "firmware/app/robot_profile.hpp"
#include "firmware/core/learner.hpp"
#include "protocol/rule_record.hpp"

namespace vertebra::sim::lockstep {

// The laws among `records` (RuleRecord::law), formatted with core::format_rule; `reward_scale` turns the
// estimate's speed units into m/s (core::NetworkConfig::reward_scale).
std::vector<std::string> format_rule_records(const std::vector<protocol::RuleRecord>& records, float reward_scale);

}  // namespace vertebra::sim::lockstep
