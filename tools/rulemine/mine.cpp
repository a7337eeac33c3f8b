#include "tools/rulemine/mine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "firmware/core/format.hpp"
#include "firmware/core/learner.hpp"

namespace vertebra::core::mine {
namespace {

using Cap = MineCapacity;

NetworkConfig<Cap> network_of(const Dataset& data, double scale) {
  NetworkConfig<Cap> net;
  net.reward_scale = static_cast<float>(scale);
  std::array<std::array<int, kMaxInputs>, Cap::kNeurons> levels{};
  std::array<int, Cap::kNeurons> outputs{};
  for (auto& row : levels) row.fill(-1);
  std::uint8_t neurons = 0;
  for (const Row& r : data.rows) {
    neurons = std::max<std::uint8_t>(neurons, static_cast<std::uint8_t>(r.neuron + 1));
    outputs[r.neuron] = std::max<int>(outputs[r.neuron], r.output);
    for (std::size_t k = 0; k < data.inputs; ++k) {
      if (r.levels[k] != kAbsent) levels[r.neuron][k] = std::max<int>(levels[r.neuron][k], r.levels[k]);
    }
  }
  net.neurons = neurons;
  for (std::uint8_t j = 0; j < neurons; ++j) {
    net.neuron[j].outputs = static_cast<std::uint8_t>(outputs[j] + 1);
    for (std::size_t k = 0; k < data.inputs; ++k) {
      if (levels[j][k] < 0) continue;
      const auto count = static_cast<std::uint8_t>(levels[j][k] + 1);
      // The data is already quantized: the identity on 0..count-1.
      net.neuron[j].inputs[k] = Quantizer<Cap::kLevels>::uniform(0.0f, static_cast<float>(count), count);
    }
  }
  return net;
}

std::int16_t to_raw(double r, double scale) {
  const double raw = std::round(r / scale);
  return static_cast<std::int16_t>(std::clamp(raw, -32767.0, 32767.0));
}

}  // namespace

double choose_scale(double max_abs) { return max_abs > 0.0 ? max_abs / 32767.0 : 1.0; }

std::string MineError::describe(const std::string& source) const {
  if (!data) return "bad option: " + message;
  return source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
}

bool mine_laws(const Dataset& data, const MineOptions& options, MineResult& result, MineError& error) {
  result = MineResult{};
  error = MineError{};
  result.samples = data.rows.size();
  double max_abs = 0.0;
  std::size_t max_line = 0;
  for (const Row& r : data.rows) {
    if (std::fabs(r.reward) > max_abs) {
      max_abs = std::fabs(r.reward);
      max_line = r.line;
    }
  }
  // The float scale the learner stores is what every printed estimate uses. Its largest |r| maps to 32767 raw
  // units: a scale that is not a finite positive float (|r| near the double range, or so small that the scale
  // underflows) cannot hold these rewards.
  const double scale = choose_scale(max_abs);
  const float scale_f = static_cast<float>(scale);
  if (!(scale_f > 0.0f) || !std::isfinite(scale_f) || !std::isnormal(scale_f)) {
    error.data = true;
    error.line = max_line;
    char text[160];
    std::snprintf(text, sizeof text,
                  "reward %g is too %s for the learner's fixed-point scale (the largest |r| must lie in about "
                  "[%g, %g])",
                  max_abs, std::isfinite(scale_f) ? "small" : "large",
                  static_cast<double>(std::numeric_limits<float>::min()) * 32767.0,
                  static_cast<double>(std::numeric_limits<float>::max()) * 32767.0 / 2.0);
    error.message = text;
    return false;
  }
  result.scale = static_cast<double>(scale_f);

  if (data.rows.size() < 2) {
    error.data = true;
    error.message = std::to_string(data.rows.size()) + " sample" + (data.rows.size() == 1 ? "" : "s") +
                    ": at least 2 are needed";
    return false;
  }
  const std::size_t window = options.window == 0 ? std::min<std::size_t>(data.rows.size(), Cap::kWindow)
                                                 : options.window;
  if (window < 2 || window > Cap::kWindow) {
    error.message = "--window " + std::to_string(window) + " outside 2.." + std::to_string(Cap::kWindow);
    return false;
  }
  result.window = std::min(window, data.rows.size());
  if (options.min_support > result.window) {
    // Not the option's fault alone: the file (or --window) gives fewer samples than one rule needs.
    error.data = options.window == 0 || options.window >= data.rows.size();
    error.message = std::to_string(result.window) + " samples" +
                    (options.window != 0 && options.window < data.rows.size() ? " in --window" : " in the file") +
                    ", fewer than --min-support " + std::to_string(options.min_support) +
                    " (each rule needs that many samples in R and in S\\R)";
    return false;
  }

  LearnerParams params;
  params.alpha = options.alpha;
  params.min_support = options.min_support;
  params.d0 = options.d0;
  params.d_max = options.d_max;
  params.test = options.test;
  params.exploration = 0.0f;
  params.slice_budget = options.slice_budget;
  params.window = static_cast<std::uint32_t>(window);
  // Fisher: binarise at the mean of the samples that stay in the window (r > floor(mean) <=> r > mean).
  const std::size_t first = data.rows.size() - result.window;
  std::int64_t sum = 0;
  for (std::size_t i = first; i < data.rows.size(); ++i) sum += to_raw(data.rows[i].reward, result.scale);
  const auto n = static_cast<std::int64_t>(result.window);
  std::int64_t floor_mean = sum / n;
  if (sum % n != 0 && sum < 0) --floor_mean;
  params.fixed_threshold = true;
  params.threshold = static_cast<std::int16_t>(floor_mean);
  result.threshold = params.threshold;

  const NetworkConfig<Cap> net = network_of(data, result.scale);
  result.neurons = net.neurons;
  auto learner = std::make_unique<Learner<Cap>>();
  const ConfigStatus status = learner->configure(net, params, kAllNeurons);
  if (!status.ok()) {
    error.message = describe(status.error);
    return false;
  }
  for (const Row& r : data.rows) {
    Sample<Cap> s;
    s.neuron = r.neuron;
    s.output = r.output;
    s.reward = to_raw(r.reward, result.scale);
    for (std::size_t k = 0; k < kMaxInputs; ++k) s.levels[k] = r.levels[k];
    if (learner->add_sample(s) != SampleStatus::kOk) {
      error.data = true;
      error.line = r.line;
      error.message = "sample refused by the learner";
      return false;
    }
  }
  while (!learner->converged() && result.slices < options.max_slices) {
    learner->learn_slice();
    ++result.slices;
  }
  result.converged = learner->converged();
  result.counters = learner->counters();

  char text[256];
  for (std::size_t i = 0; i < learner->rule_count(); ++i) {
    const RuleInfo<Cap> info = learner->rule(i);
    if (!info.law) continue;
    MinedLaw law;
    law.premise = info.premise;
    law.stats = info.stats;
    law.estimate = info.stats.n > 0 ? static_cast<double>(info.stats.sum) * result.scale / info.stats.n : 0.0;
    law.sd = static_cast<double>(stddev_raw(info.stats)) * result.scale;
    law.p_value = learner->p_value(i);
    law.length = info.length;
    format_rule(info.premise, info.stats, static_cast<float>(result.scale), text, sizeof text,
                FormatOptions{options.digits, true});
    law.text = text;
    result.laws.push_back(std::move(law));
  }
  std::sort(result.laws.begin(), result.laws.end(), [](const MinedLaw& a, const MinedLaw& b) {
    if (a.length != b.length) return a.length < b.length;
    const int c = compare_means(a.stats, b.stats);
    if (c != 0) return c > 0;
    if (a.stats.n != b.stats.n) return a.stats.n > b.stats.n;
    return a.text < b.text;
  });
  return true;
}

void write_text(std::ostream& out, const MineResult& result) {
  for (const MinedLaw& law : result.laws) out << law.text << '\n';
}

void write_json(std::ostream& out, const MineResult& result, const MineOptions& options) {
  nlohmann::ordered_json laws = nlohmann::ordered_json::array();
  for (const MinedLaw& law : result.laws) {
    nlohmann::ordered_json inputs = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < kMaxInputs; ++k) {
      if (law.premise.levels[k] != kNone) inputs["x" + std::to_string(k + 1)] = law.premise.levels[k];
    }
    laws.push_back({
        {"text", law.text},
        {"neuron", law.premise.neuron == kNone ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(law.premise.neuron + 1)},
        {"inputs", inputs},
        {"y", law.premise.output},
        {"length", law.length},
        {"estimate", law.estimate},
        {"sd", law.sd},
        {"support", law.stats.n},
        {"p_value", law.p_value},
    });
  }
  const nlohmann::ordered_json doc = {
      {"samples", result.samples},
      {"window", result.window},
      {"neurons", result.neurons},
      {"reward_scale", result.scale},
      {"test", options.test == TestKind::kWelch ? "welch" : "fisher"},
      {"alpha", std::round(static_cast<double>(options.alpha) * 1e6) / 1e6},
      {"min_support", options.min_support},
      {"d0", options.d0},
      {"d_max", options.d_max},
      {"converged", result.converged},
      {"slices", result.slices},
      {"generator_cycles", result.counters.generator_cycles},
      {"candidates_evaluated", result.counters.candidates_evaluated},
      {"laws", laws},
  };
  out << doc.dump(2) << '\n';
}

}  // namespace vertebra::core::mine
