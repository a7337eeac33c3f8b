#include "sim_host/lockstep/rule_text.hpp"

#include <algorithm>
#include <array>

#include "firmware/core/format.hpp"

namespace vertebra::sim::lockstep {
namespace {

struct Row {
  std::size_t length;
  double estimate;
  std::string text;
};

std::vector<std::string> sorted_lines(std::vector<Row>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    if (a.length != b.length) return a.length < b.length;
    return a.estimate > b.estimate;
  });
  std::vector<std::string> lines;
  lines.reserve(rows.size());
  for (Row& r : rows) lines.push_back(std::move(r.text));
  return lines;
}

}  // namespace

std::vector<std::string> format_rule_records(const std::vector<protocol::RuleRecord>& records, float reward_scale) {
  std::vector<Row> rows;
  for (const protocol::RuleRecord& r : records) {
    if (!r.law) continue;
    core::Premise<app::Cap> premise;
    premise.neuron = r.neuron == protocol::kRuleCommon ? core::kNone : static_cast<std::uint8_t>(r.neuron - 1);
    for (std::size_t k = 0; k < app::Cap::kInputs && k < r.inputs.size(); ++k) {
      premise.levels[k] = r.inputs[k] == protocol::kAbsentLevel ? core::kNone : r.inputs[k];
    }
    premise.output = r.output;
    // The record's estimate is the mean: a sum of estimate x support gives format_rule the same r.
    core::Stats stats;
    stats.n = r.support;
    stats.sum = static_cast<std::int32_t>(r.estimate) * static_cast<std::int32_t>(r.support);
    std::array<char, 256> buffer{};
    core::format_rule(premise, stats, reward_scale, buffer.data(), buffer.size());
    rows.push_back({premise.length(), static_cast<double>(r.estimate), std::string(buffer.data())});
  }
  return sorted_lines(rows);
}

}  // namespace vertebra::sim::lockstep
