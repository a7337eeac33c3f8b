#include "sim_host/learning/rule_text.hpp"

#include <algorithm>
#include <array>

#include "firmware/core/format.hpp"

namespace vertebra::sim::learning {

std::vector<std::string> format_laws(const core::Learner<app::Cap>& learner) {
  struct Row {
    std::size_t length;
    double estimate;
    std::string text;
  };
  std::vector<Row> rows;
  for (std::size_t i = 0; i < learner.rule_count(); ++i) {
    const core::RuleInfo<app::Cap> r = learner.rule(i);
    if (!r.law) continue;
    std::array<char, 256> buffer{};
    core::format_rule(r.premise, r.stats, learner.reward_scale(), buffer.data(), buffer.size());
    const double estimate = r.stats.n == 0 ? 0.0 : static_cast<double>(r.stats.sum) / r.stats.n;
    rows.push_back({r.premise.length(), estimate, std::string(buffer.data())});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.length != b.length) return a.length < b.length;
    return a.estimate > b.estimate;
  });
  std::vector<std::string> lines;
  lines.reserve(rows.size());
  for (Row& r : rows) lines.push_back(std::move(r.text));
  return lines;
}

}  // namespace vertebra::sim::learning
