// DIR/decisions.csv, the in-process learning run's record of which rule decided each module's output:
//   t,m1_rule,m2_rule,...    one row per control period (the same t as log.csv and learning.csv)
// Each m<i>_rule is the rule that decided module i's output in that period, in rulemine's text form
// (core::format_rule, as in rules/module_<i>.txt) with its statistics when it decided, e.g.
//   forall i: (i=3) & (x1=2) & (y=4) -> r=0.173 (n=57)
// or "random" when the output was drawn at random (no applicable rule, or exploration; learning.csv's
// m<i>_random is 1 exactly there), or "none" when the module did not decide in that period (its node stopped,
// or timed out). The text has no commas, so a row splits on ','. About 35 bytes a module a period on average
// (longer premises, up to about 70): a 600 s snake6 run (6,000 periods, 5 modules; seed 5) writes 1.1 MB.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "firmware/app/robot_profile.hpp"
#include "firmware/core/decision.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::lockstep {

inline constexpr const char* kRandomDecision = "random";
inline constexpr const char* kNoDecision = "none";

// A decision as decisions.csv writes it; `reward_scale` turns the statistics' speed units into m/s.
std::string decision_text(const core::Decision<app::Cap>& d, float reward_scale);

class DecisionLog {
 public:
  static Result<DecisionLog> open(const std::string& dir, int modules);
  DecisionLog(DecisionLog&&) noexcept;
  DecisionLog& operator=(DecisionLog&&) noexcept;
  ~DecisionLog();

  // One period: `rules[i]` is module i+1's decision_text (or kNoDecision).
  void row(double t, const std::vector<std::string>& rules);
  // Closes the file; an Error when a write failed.
  Result<void> finish();

 private:
  DecisionLog(std::FILE* file, std::string path);
  std::FILE* file_ = nullptr;
  std::string path_;
  bool failed_ = false;
};

}  // namespace vertebra::sim::lockstep
