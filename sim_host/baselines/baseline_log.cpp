#include "sim_host/baselines/baseline_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "sim_host/recorder.hpp"
#include "sim_host/reference_speeds.hpp"

namespace vertebra::sim::baselines {
namespace {

std::FILE* create(const std::string& path, const std::string& header, std::string& error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    error = path + ": cannot create the file: " + std::strerror(errno);
    return nullptr;
  }
  if (std::fputs(header.c_str(), f) < 0) error = path + ": cannot write";
  return f;
}

// The mean of the last `seconds` of a per-period series (the whole series when it is shorter).
double final_mean(const std::vector<double>& values, double period, double seconds) {
  const auto n = std::min(values.size(), static_cast<std::size_t>(std::llround(seconds / period)));
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = values.size() - n; i < values.size(); ++i) sum += values[i];
  return sum / static_cast<double>(n);
}

nlohmann::json or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

}  // namespace

Result<BaselineLog> BaselineLog::open(const std::string& dir, int joints, std::vector<std::string> columns,
                                      double period) {
  const std::string header = log_csv_header(joints);
  std::string learning_header = "t,speed_mps,reward";
  for (const std::string& c : columns) learning_header += "," + c;
  learning_header += '\n';
  std::string error;
  std::FILE* log = create(dir + "/log.csv", header, error);
  if (log == nullptr) return Error{error};
  std::FILE* learning = create(dir + "/learning.csv", learning_header, error);
  if (learning == nullptr) {
    std::fclose(log);
    return Error{error};
  }
  if (!error.empty()) {
    std::fclose(log);
    std::fclose(learning);
    return Error{error};
  }
  return BaselineLog(log, learning, dir, columns.size(), period);
}

BaselineLog::BaselineLog(std::FILE* log, std::FILE* learning, std::string dir, std::size_t columns, double period)
    : log_(log), learning_(learning), dir_(std::move(dir)), columns_(columns), period_(period) {
  track_.period = period;
}

BaselineLog::BaselineLog(BaselineLog&& o) noexcept
    : log_(std::exchange(o.log_, nullptr)),
      learning_(std::exchange(o.learning_, nullptr)),
      dir_(std::move(o.dir_)),
      columns_(o.columns_),
      period_(o.period_),
      periods_(o.periods_),
      resets_(o.resets_),
      reset_seconds_(o.reset_seconds_),
      offset_(o.offset_),
      track_(std::move(o.track_)),
      speeds_(std::move(o.speeds_)),
      heading_speeds_(std::move(o.heading_speeds_)),
      distance_(o.distance_),
      failed_(o.failed_) {}

BaselineLog::~BaselineLog() {
  if (log_ != nullptr) std::fclose(log_);
  if (learning_ != nullptr) std::fclose(learning_);
}

void BaselineLog::start(const Plant& plant) {
  offset_ = {};
  track_.points.assign(1, plant.com());
}

void BaselineLog::reset(const Plant& plant, double seconds, std::span<const double> values) {
  const Vec3 last = track_.points.empty() ? plant.com() : track_.points.back();
  const Vec3 com = plant.com();
  offset_ = {last.x - com.x, last.y - com.y, 0.0};
  ++resets_;
  const long periods = std::lround(seconds / period_);
  reset_seconds_ += static_cast<double>(periods) * period_;
  for (long k = 0; k < periods; ++k) row(plant, 0.0, 0.0, 0.0, com + offset_, values);
}

void BaselineLog::record(const Plant& plant, const StepResult& step, std::span<const double> values) {
  distance_ += step.reward_mps * step.period;
  row(plant, step.reward_mps, step.heading_speed_mps, step.paid_mps, step.com + offset_, values);
}

void BaselineLog::row(const Plant& plant, double speed, double heading_speed, double paid, Vec3 com,
                      std::span<const double> values) {
  ++periods_;
  const double t = time();
  track_.points.push_back(com);
  speeds_.push_back(speed);
  heading_speeds_.push_back(heading_speed);
  std::string line = log_csv_row(t, com, speed, heading_speed, plant.goal_bearing(), plant);
  if (log_ != nullptr && std::fputs(line.c_str(), log_) < 0) failed_ = true;
  line.clear();
  append_csv_number(line, t);
  for (double v : {speed, paid}) {
    line += ',';
    append_csv_number(line, v);
  }
  for (std::size_t c = 0; c < columns_; ++c) {
    line += ',';
    append_csv_number(line, c < values.size() ? values[c] : 0.0);
  }
  line += '\n';
  if (learning_ != nullptr && std::fputs(line.c_str(), learning_) < 0) failed_ = true;
}

Result<void> BaselineLog::finish(nlohmann::json& summary, const RobotConfig& robot, double body_length) {
  for (std::FILE** f : {&log_, &learning_}) {
    if (*f != nullptr && std::fclose(*f) != 0) failed_ = true;
    *f = nullptr;
  }
  if (failed_) return Error{"writing " + dir_ + "/log.csv or learning.csv failed"};
  const NetProgress net = net_progress(track_);
  const double seconds = time();
  summary["seconds"] = seconds;
  summary["distance_m"] = distance_;
  summary["speed_mps"] = seconds > 0.0 ? distance_ / seconds : 0.0;
  summary["net_speed_mps"] = net.net_speed_mps;
  summary["path_speed_mps"] = net.path_speed_mps;
  summary["straightness"] = net.straightness;
  summary["net_window_s"] = net.window_s;
  summary["net_speed_body_lengths_per_s"] = body_length > 0.0 ? net.net_speed_mps / body_length : 0.0;
  summary["body_length_m"] = body_length;
  summary["resets"] = resets_;
  summary["reset_seconds"] = reset_seconds_;
  summary["reward_speed_mps"] = final_mean(speeds_, period_, kNetWindowS);
  summary["heading_speed_mps"] = final_mean(heading_speeds_, period_, kNetWindowS);
  summary["final_window_s"] = std::min(seconds, kNetWindowS);

  // The reference and the figures against it, as the learning runs compute them (learning_log.hpp).
  auto loaded = load_reference_speed(default_reference_speeds_path(robot), robot);
  if (!loaded) return loaded.error();
  const std::optional<ReferenceSpeed>& reference = loaded->reference;
  double reference_mps = 0.0;
  if (reference && reference->net_speed_mps) reference_mps = *reference->net_speed_mps;
  summary["reference"] = reference ? nlohmann::json{{"gait", reference->gait},
                                                    {"speed_mps", reference->speed_mps},
                                                    {"net_speed_mps", or_null(reference->net_speed_mps)}}
                                   : nlohmann::json(nullptr);
  summary["reference_net_speed_mps"] = reference_mps > 0.0 ? nlohmann::json(reference_mps) : nlohmann::json(nullptr);
  if (reference_mps > 0.0) {
    summary["fraction_of_reference"] = net.net_speed_mps / reference_mps;
    summary["time_to_half_reference_s"] = or_null(time_to_net_speed(track_, 0.5 * reference_mps));
    summary["time_to_80pct_reference_s"] = or_null(time_to_net_speed(track_, 0.8 * reference_mps));
  } else {
    summary["fraction_of_reference"] = nullptr;
    summary["time_to_half_reference_s"] = nullptr;
    summary["time_to_80pct_reference_s"] = nullptr;
    summary["no_fraction_because"] = reference ? std::string("the reference gait has no net speed (tools/sweep-reference)")
                                               : loaded->why_none;
  }
  return {};
}

}  // namespace vertebra::sim::baselines
