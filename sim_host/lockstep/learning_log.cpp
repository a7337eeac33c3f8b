#include "sim_host/lockstep/learning_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

#include "sim_host/recorder.hpp"

namespace vertebra::sim::lockstep {
namespace {

constexpr double kLastS = 60.0;  // random_share_last_60s

std::optional<double> positive_net_speed(const std::optional<ReferenceSpeed>& reference) {
  if (reference && reference->net_speed_mps && *reference->net_speed_mps > 0.0) return reference->net_speed_mps;
  return std::nullopt;
}

// The speeds that time_to_half_reference_s and time_to_80pct_reference_s wait for, in that order.
std::vector<double> reference_targets(const std::optional<double>& reference_net) {
  if (!reference_net) return {};
  return {0.5 * *reference_net, 0.8 * *reference_net};
}

}  // namespace

Result<LearningLog> LearningLog::open(const std::string& dir, int modules, const LearningStart& start) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "learning.csv").string();
  File f(std::fopen(path.c_str(), "w"));
  if (f == nullptr) return Error{"cannot write " + path + ": " + std::strerror(errno)};
  std::string header = "t,speed_mps,reward,common_rules,specific_rules,random_share";
  for (int i = 1; i <= modules; ++i) {
    const std::string m = std::to_string(i);
    for (const char* column : {"_common", "_specific", "_random", "_output"}) {
      header.append(",m").append(m).append(column);
    }
  }
  header += "\n";
  std::fputs(header.c_str(), f.get());
  return LearningLog(std::move(f), path, start);
}

LearningLog::LearningLog(File file, std::string path, const LearningStart& start)
    : file_(std::move(file)),
      path_(std::move(path)),
      reference_(start.reference),
      no_reference_because_(start.no_reference_because),
      reference_net_(positive_net_speed(start.reference)),
      reference_times_(start.com, start.period, reference_targets(reference_net_)),
      reward_(start.period, TimeTo80pct::kNotWanted),  // the summary has the heading speed's only
      heading_(start.period),
      random_share_(start.period > 0.0 ? static_cast<std::size_t>(std::llround(kLastS / start.period)) : 0) {}

void LearningLog::row(double t, const CycleResult& cycle, const std::vector<ModuleView>& views) {
  int randoms = 0;
  for (const ModuleView& v : views) randoms += v.random_output ? 1 : 0;
  const double modules = views.empty() ? 1.0 : static_cast<double>(views.size());
  const RuleTotals totals = rule_totals(views);
  const double common = totals.common_per_module;
  const int specific_sum = totals.specific;
  const double random_share = randoms / modules;
  if (!first_common_ && common > 0.0) first_common_ = t;
  if (!first_specific_ && specific_sum > 0) first_specific_ = t;
  common_final_ = common;
  specific_final_ = specific_sum;
  reward_.add(cycle.step.reward_mps);
  heading_.add(cycle.step.heading_speed_mps);
  random_share_.add(random_share);
  reference_times_.add(cycle.step.com, cycle.step.period);
  if (file_ == nullptr) return;
  std::string line;
  append_csv_number(line, t);
  line += ',';
  append_csv_number(line, cycle.step.reward_mps);
  line += ',';
  append_csv_number(line, cycle.reward_raw / 10000.0);
  line += ',';
  append_csv_number(line, common);
  line.append(",").append(std::to_string(specific_sum)).append(",");
  append_csv_number(line, random_share);
  for (const ModuleView& v : views) {
    line.append(",").append(std::to_string(v.common_rules));
    line.append(",").append(std::to_string(v.specific_rules));
    line.append(v.random_output ? ",1" : ",0");
    line.append(",").append(std::to_string(v.output));
  }
  line += '\n';
  if (std::fputs(line.c_str(), file_.get()) < 0) failed_ = true;
}

Result<void> LearningLog::finish(nlohmann::json& summary, double body_length, const NetProgress& net) {
  if (file_ != nullptr && std::fclose(file_.release()) != 0) failed_ = true;
  const auto json_or_null = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json ref = nullptr;
  std::optional<double> ref_net;
  if (reference_) {
    ref_net = reference_->net_speed_mps;
    ref = {{"gait", reference_->gait}, {"speed_mps", reference_->speed_mps}, {"net_speed_mps", json_or_null(ref_net)}};
  }
  summary["reference"] = ref;
  summary["reference_net_speed_mps"] = json_or_null(ref_net);
  if (reference_net_) {
    summary["fraction_of_reference"] = net.net_speed_mps / *reference_net_;
    summary["time_to_half_reference_s"] = json_or_null(reference_times_.first_time(0));
    summary["time_to_80pct_reference_s"] = json_or_null(reference_times_.first_time(1));
  } else {
    std::string why = reference_ ? "the reference gait has no net speed (regenerate it: tools/sweep-reference)"
                                 : "no reference gait for this body (configs/reference_speeds.toml)";
    if (!reference_ && !no_reference_because_.empty()) why = no_reference_because_;
    summary["fraction_of_reference"] = nullptr;
    summary["time_to_half_reference_s"] = nullptr;
    summary["time_to_80pct_reference_s"] = nullptr;
    summary["no_fraction_because"] = why;
  }
  summary["net_speed_body_lengths_per_s"] = body_length > 0.0 ? net.net_speed_mps / body_length : 0.0;

  const SpeedFigures reward = reward_.figures();
  const SpeedFigures heading = heading_.figures();
  summary["reward_speed_mps"] = reward.final_speed_mps;
  summary["heading_speed_mps"] = heading.final_speed_mps;
  summary["heading_time_to_80pct_own_s"] = json_or_null(heading.time_to_80pct_s);
  summary["final_window_s"] = reward.final_window_s;
  summary["common_rules"] = common_final_;
  summary["specific_rules"] = specific_final_;
  summary["first_common_rule_s"] = json_or_null(first_common_);
  summary["first_specific_rule_s"] = json_or_null(first_specific_);
  double rs = 0.0;
  for (std::size_t k = 0; k < random_share_.size(); ++k) rs += random_share_.from_oldest(k);
  summary["random_share_last_60s"] = random_share_.size() > 0 ? rs / static_cast<double>(random_share_.size()) : 0.0;
  if (failed_) return Error{"writing " + path_ + " failed"};
  return {};
}

Result<void> write_rule_file(const std::string& dir, int module, const std::vector<std::string>& lines) {
  const std::filesystem::path rules = std::filesystem::path(dir) / "rules";
  std::error_code ec;
  std::filesystem::create_directories(rules, ec);
  const std::string path = (rules / ("module_" + std::to_string(module) + ".txt")).string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return Error{"cannot write " + path + ": " + std::strerror(errno)};
  bool ok = true;
  for (const std::string& l : lines) ok = ok && std::fputs(l.c_str(), f) >= 0 && std::fputc('\n', f) != EOF;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) return Error{"writing " + path + " failed"};
  return {};
}

}  // namespace vertebra::sim::lockstep
