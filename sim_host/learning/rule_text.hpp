// A module's laws as text, one a line, in rulemine's form ("forall i: (i=3) & (x1=2) & (y=4) -> r=0.173
// (n=57)"), sorted by premise length, then estimate (highest first).
#pragma once

#include <string>
#include <vector>

#include "firmware/app/robot_profile.hpp"
#include "firmware/core/learner.hpp"

namespace vertebra::sim::learning {

std::vector<std::string> format_laws(const core::Learner<app::Cap>& learner);

}  // namespace vertebra::sim::learning
