#include "sim_host/recorder.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "sim_host/version.hpp"

namespace vertebra::sim {

void append_csv_number(std::string& line, double value) {
  char text[48];
  // Negative zero would print as "-0.000000" on one run and "0.000000" on another for the same physics: fold it.
  std::snprintf(text, sizeof text, "%.6f", value == 0.0 ? 0.0 : value);
  if (std::strcmp(text, "-0.000000") == 0) std::strcpy(text, "0.000000");
  line += text;
}

RunRecorder::RunRecorder(std::string dir, Plant& plant)
    : dir_(std::move(dir)),
      plant_(plant),
      start_time_(plant.time()),
      start_com_(plant.com()),
      track_(start_com_, plant.config().control.period),
      wall_start_(std::chrono::steady_clock::now()) {}

Result<std::unique_ptr<RunRecorder>> RunRecorder::open(const std::string& out_dir, Plant& plant,
                                                       RecorderOptions options) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) return Error{out_dir + ": cannot create the output directory: " + ec.message()};
  std::unique_ptr<RunRecorder> recorder(new RunRecorder(out_dir, plant));

  const std::string log_path = out_dir + "/log.csv";
  recorder->log_ = std::fopen(log_path.c_str(), "w");
  if (recorder->log_ == nullptr) return Error{log_path + ": cannot create the file: " + std::strerror(errno)};
  if (std::fputs(log_csv_header(plant.joint_count()).c_str(), recorder->log_) < 0) recorder->log_failed_ = true;

  if (options.trajectory) {
    auto writer = TrajectoryWriter::create(out_dir + "/trajectory.bin", plant, options.frame_rate);
    if (!writer) return writer.error();
    recorder->trajectory_.emplace(std::move(*writer));
    RunRecorder* self = recorder.get();
    plant.set_step_hook([self](const Plant& p) { self->trajectory_->on_step(p); });
  }
  return recorder;
}

RunRecorder::~RunRecorder() {
  if (!finished_) {
    if (trajectory_) plant_.set_step_hook({});
    if (log_ != nullptr) std::fclose(log_);
  }
}

void RunRecorder::record(const StepResult& period) {
  distance_ += period.reward_mps * period.period;
  seconds_ = period.time - start_time_;
  track_.add(period.com, period.period);
  if (plant_.goal().kind == Goal::Kind::kPoint) {
    if (closest_goal_m_ < 0.0 || period.goal_distance_m < closest_goal_m_) {
      closest_goal_m_ = period.goal_distance_m;
      closest_goal_time_s_ = period.time;
    }
    if (!goal_reached_s_ && period.goal_distance_m <= kGoalReachedRadiusM) goal_reached_s_ = period.time;
  }
  if (log_ == nullptr) return;
  const std::string line = log_csv_row(period.time, period.com, period.reward_mps, period.heading_speed_mps,
                                       period.bearing_rad, plant_);
  if (std::fputs(line.c_str(), log_) < 0) log_failed_ = true;
}

std::string log_csv_header(int joints) {
  std::string header = "t,com_x,com_y,com_z,speed_mps,heading_speed_mps,bearing_rad";
  for (int j = 1; j <= joints; ++j) {
    // Appends one piece at a time: g++ 12 -O3 warns falsely (-Wrestrict) on chained std::string additions.
    const std::string p = std::to_string(j);
    for (const char* suffix : {"_h", "_v", "_h_target", "_v_target"}) {
      header += ",j";
      header += p;
      header += suffix;
    }
  }
  header += '\n';
  return header;
}

std::string log_csv_row(double t, Vec3 com, double speed, double heading_speed, double bearing, const Plant& plant) {
  std::string line;
  line.reserve(64 + 48 * static_cast<std::size_t>(plant.joint_count()));
  append_csv_number(line, t);
  for (double v : {com.x, com.y, com.z, speed, heading_speed, bearing}) {
    line += ',';
    append_csv_number(line, v);
  }
  for (int j = 0; j < plant.joint_count(); ++j) {
    const JointAngles a = plant.angles(j);
    const JointAngles target = plant.targets(j);
    for (double v : {a.h, a.v, target.h, target.v}) {
      line += ',';
      append_csv_number(line, v);
    }
  }
  line += '\n';
  return line;
}

nlohmann::json RunRecorder::summary_now() const {
  const RobotConfig& c = plant_.config();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const Vec3 com = plant_.com();
  const Vec3 d = com - start_com_;
  const double speed = seconds_ > 0.0 ? distance_ / seconds_ : 0.0;
  const NetProgress net = track_.net_progress();
  const WorldGoal& goal = plant_.goal();
  nlohmann::json goal_json = {{"kind", goal.kind == Goal::Kind::kDirection ? "direction" : "point"}};
  if (goal.kind == Goal::Kind::kDirection) {
    goal_json["direction"] = {goal.direction.x, goal.direction.y};
  } else {
    goal_json["point"] = {goal.point.x, goal.point.y};
    goal_json["final_distance_m"] = goal_distance(goal, com);
    goal_json["start_distance_m"] = goal_distance(goal, start_com_);
    goal_json["closest_distance_m"] = closest_goal_m_ < 0.0 ? goal_distance(goal, start_com_) : closest_goal_m_;
    goal_json["closest_time_s"] = closest_goal_time_s_;
    goal_json["reached_radius_m"] = kGoalReachedRadiusM;
    goal_json["reached_s"] = goal_reached_s_ ? nlohmann::json(*goal_reached_s_) : nlohmann::json(nullptr);
  }
  nlohmann::json s = {
      {"seconds", seconds_},
      {"distance_m", distance_},
      {"speed_mps", speed},
      {"speed_body_lengths_per_s", speed / plant_.body_length()},
      {"body_length_m", plant_.body_length()},
      {"seed", plant_.seed()},
      {"robot", c.name()},
      {"robot_kind", std::string(to_string(c.kind))},
      {"modules", c.module_count()},
      {"joints", plant_.joint_count()},
      {"friction", std::string(to_string(c.friction.model))},
      {"physics_step_s", c.world.step},
      {"solver_iterations", c.world.solver_iterations},
      {"control_period_s", c.control.period},
      {"config", c.source},
      {"start_time_s", start_time_},
      {"displacement_m", std::sqrt(d.x * d.x + d.y * d.y)},
      {"net_speed_mps", net.net_speed_mps},
      {"straightness", net.straightness},
      {"path_speed_mps", net.path_speed_mps},
      {"net_window_s", net.window_s},
      {"reward", std::string(plant_.reward_name())},
      {"turn_credit_m", plant_.turn_credit_m()},
      {"turn_credit_heading", plant_.turn_credit_heading()},
      {"goal", goal_json},
      {"final_com", {com.x, com.y, com.z}},
      {"wall_seconds", wall},
      {"version", kVersion},
      {"real_time_factor", wall > 0.0 ? seconds_ / wall : 0.0},
  };
  if (plant_.has_custom_reward() && !plant_.custom_reward_name().empty()) {
    s["custom_reward_name"] = plant_.custom_reward_name();
  }
  s.update(extra_);
  return s;
}

Result<void> RunRecorder::finish() {
  if (finished_) return {};
  finished_ = true;
  if (trajectory_) plant_.set_step_hook({});
  std::string failures;
  if (log_ != nullptr && std::fclose(log_) != 0) log_failed_ = true;
  log_ = nullptr;
  if (log_failed_) failures += dir_ + "/log.csv: write error\n";
  if (trajectory_ && !trajectory_->close()) failures += dir_ + "/trajectory.bin: write error\n";

  const std::string summary_path = dir_ + "/summary.json";
  std::ofstream out(summary_path);
  out << summary_now().dump(2) << '\n';
  out.close();
  if (!out) failures += summary_path + ": write error\n";
  if (!failures.empty()) {
    failures.pop_back();
    return Error{failures};
  }
  return {};
}

}  // namespace vertebra::sim
