#include "sim_host/learning/learning_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "sim_host/recorder.hpp"

namespace vertebra::sim::learning {

LearningMetrics compute_metrics(const std::vector<double>& speeds, double period) {
  LearningMetrics m;
  if (speeds.empty() || !(period > 0.0)) return m;
  const auto n = speeds.size();
  const auto last = std::min<std::size_t>(n, static_cast<std::size_t>(std::llround(60.0 / period)));
  double sum = 0.0;
  for (std::size_t i = n - last; i < n; ++i) sum += speeds[i];
  m.final_speed_mps = sum / static_cast<double>(last);
  m.final_window_s = static_cast<double>(last) * period;
  if (m.final_speed_mps > 0.0) {
    const auto w = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(10.0 / period)));
    double running = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      running += speeds[i];
      if (i >= w) running -= speeds[i - w];
      if (i + 1 >= w && running / static_cast<double>(w) >= 0.8 * m.final_speed_mps) {
        m.time_to_80pct_s = static_cast<double>(i + 1) * period;
        break;
      }
    }
  }
  return m;
}

Result<LearningLog> LearningLog::open(const std::string& dir, int modules) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "learning.csv").string();
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return Error{"cannot write " + path + ": " + std::strerror(errno)};
  std::string header = "t,speed_mps,reward,common_rules,specific_rules,random_share";
  for (int i = 1; i <= modules; ++i) {
    const std::string m = std::to_string(i);
    for (const char* column : {"_common", "_specific", "_random", "_output"}) {
      header.append(",m").append(m).append(column);
    }
  }
  header += "\n";
  std::fputs(header.c_str(), f);
  return LearningLog(f, path, modules);
}

LearningLog::LearningLog(std::FILE* file, std::string path, int modules)
    : file_(file), path_(std::move(path)), modules_(modules) {}

LearningLog::LearningLog(LearningLog&& o) noexcept
    : file_(std::exchange(o.file_, nullptr)),
      path_(std::move(o.path_)),
      modules_(o.modules_),
      failed_(o.failed_),
      speeds_(std::move(o.speeds_)),
      heading_speeds_(std::move(o.heading_speeds_)),
      random_share_(std::move(o.random_share_)),
      first_common_(o.first_common_),
      first_specific_(o.first_specific_),
      common_final_(o.common_final_),
      specific_final_(o.specific_final_) {}

LearningLog& LearningLog::operator=(LearningLog&& o) noexcept {
  if (this != &o) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = std::exchange(o.file_, nullptr);
    path_ = std::move(o.path_);
    modules_ = o.modules_;
    failed_ = o.failed_;
    speeds_ = std::move(o.speeds_);
    heading_speeds_ = std::move(o.heading_speeds_);
    random_share_ = std::move(o.random_share_);
    first_common_ = o.first_common_;
    first_specific_ = o.first_specific_;
    common_final_ = o.common_final_;
    specific_final_ = o.specific_final_;
  }
  return *this;
}

LearningLog::~LearningLog() {
  if (file_ != nullptr) std::fclose(file_);
}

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
  speeds_.push_back(cycle.step.reward_mps);
  heading_speeds_.push_back(cycle.step.heading_speed_mps);
  random_share_.push_back(random_share);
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
  if (std::fputs(line.c_str(), file_) < 0) failed_ = true;
}

Result<void> LearningLog::finish(nlohmann::json& summary, double period, double body_length, const ComTrack& track,
                                 const std::optional<ReferenceSpeed>& reference) {
  if (file_ != nullptr) {
    if (std::fclose(file_) != 0) failed_ = true;
    file_ = nullptr;
  }
  const auto json_or_null = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  const NetProgress net = net_progress(track);
  nlohmann::json ref = nullptr;
  std::optional<double> ref_net;
  if (reference) {
    ref_net = reference->net_speed_mps;
    ref = {{"gait", reference->gait}, {"speed_mps", reference->speed_mps}, {"net_speed_mps", json_or_null(ref_net)}};
  }
  summary["reference"] = ref;
  summary["reference_net_speed_mps"] = json_or_null(ref_net);
  if (ref_net && *ref_net > 0.0) {
    summary["fraction_of_reference"] = net.net_speed_mps / *ref_net;
    summary["time_to_half_reference_s"] = json_or_null(time_to_net_speed(track, 0.5 * *ref_net));
    summary["time_to_80pct_reference_s"] = json_or_null(time_to_net_speed(track, 0.8 * *ref_net));
  } else {
    const std::string why = reference ? "the reference gait has no net speed (regenerate it: tools/sweep-reference)"
                                      : "no reference gait for this body (configs/reference_speeds.toml)";
    summary["fraction_of_reference"] = nullptr;
    summary["time_to_half_reference_s"] = nullptr;
    summary["time_to_80pct_reference_s"] = nullptr;
    summary["no_fraction_because"] = why;
  }
  summary["net_speed_body_lengths_per_s"] = body_length > 0.0 ? net.net_speed_mps / body_length : 0.0;

  const LearningMetrics reward = compute_metrics(speeds_, period);
  const LearningMetrics heading = compute_metrics(heading_speeds_, period);
  summary["reward_speed_mps"] = reward.final_speed_mps;
  summary["heading_speed_mps"] = heading.final_speed_mps;
  summary["heading_time_to_80pct_own_s"] = json_or_null(heading.time_to_80pct_s);
  summary["final_window_s"] = reward.final_window_s;
  summary["common_rules"] = common_final_;
  summary["specific_rules"] = specific_final_;
  summary["first_common_rule_s"] = json_or_null(first_common_);
  summary["first_specific_rule_s"] = json_or_null(first_specific_);
  double rs = 0.0;
  const auto last = std::min<std::size_t>(random_share_.size(), static_cast<std::size_t>(std::llround(60.0 / period)));
  for (std::size_t i = random_share_.size() - last; i < random_share_.size(); ++i) rs += random_share_[i];
  summary["random_share_last_60s"] = last > 0 ? rs / static_cast<double>(last) : 0.0;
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

}  // namespace vertebra::sim::learning
