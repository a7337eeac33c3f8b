#include "sim_host/sweep.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim_host/body_signature.hpp"
#include "sim_host/gait_runner.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/recorder.hpp"

namespace vertebra::sim {
namespace {

// Parameters that only shape a component whose amplitude may be zero: (phase index, amplitude index).
std::vector<std::pair<std::size_t, std::size_t>> phase_of_amplitude(GaitKind kind) {
  if (kind == GaitKind::kSerpenoid) return {{4, 3}};  // vertical_phase needs vertical_amplitude
  return {{4, 1}};                                    // lift_phase needs lift_amplitude
}

}  // namespace

SweepGrid SweepGrid::defaults(GaitKind kind) {
  SweepGrid grid;
  grid.kind = kind;
  for (const GaitParameterInfo& p : gait_parameters(kind)) {
    grid.values.emplace_back(p.grid.begin(), p.grid.begin() + p.grid_size);
  }
  return grid;
}

std::vector<Gait> SweepGrid::points() const {
  const std::size_t n = gait_parameters(kind).size();
  std::vector<Gait> out;
  for (std::size_t p = 0; p < n; ++p) {
    if (p >= values.size() || values[p].empty()) return out;
  }
  std::vector<std::size_t> index(n, 0);
  const auto dependent = phase_of_amplitude(kind);
  for (;;) {
    Gait gait;
    gait.kind = kind;
    for (std::size_t p = 0; p < n; ++p) gait.values[p] = values[p][index[p]];
    bool duplicate = false;
    for (auto [phase, amplitude] : dependent) {
      if (gait.values[amplitude] == 0.0 && index[phase] != 0) duplicate = true;
    }
    if (!duplicate) out.push_back(gait);
    std::size_t p = n;
    while (p > 0) {
      --p;
      if (++index[p] < values[p].size()) break;
      index[p] = 0;
      if (p == 0) return out;
    }
  }
}

Result<SweepResult> run_sweep(const RobotConfig& config, const SweepGrid& grid, const SweepOptions& options) {
  if (gait_for(config.kind) != grid.kind) {
    return Error{"the " + std::string(to_string(grid.kind)) + " gait does not drive a " +
                 std::string(to_string(config.kind))};
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<Gait> gaits = grid.points();
  if (gaits.empty()) return Error{"the sweep grid is empty"};
  SweepResult result;
  for (std::size_t i = 0; i < gaits.size(); ++i) {
    auto plant = Plant::create(config, options.seed);
    if (!plant) return plant.error();
    GaitRunOptions run;
    run.seconds = options.seconds;
    run.warmup = options.warmup;
    run.continuous = options.continuous;
    run.limp = options.limp;
    const GaitRunResult r = run_gait(*plant, gaits[i], run);
    result.points.push_back({gaits[i], r.measured_speed_mps});
    result.simulated_seconds += r.seconds;
    if (r.measured_speed_mps > result.points[result.best].speed_mps) result.best = i;
    if (options.progress) options.progress(i, gaits.size(), gaits[i], r);
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

Result<void> write_sweep(const std::string& dir, const RobotConfig& config, const SweepResult& result,
                         const SweepOptions& options, double body_length) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{dir + ": cannot create the output directory: " + ec.message()};
  if (result.points.empty()) return Error{"no sweep points to write"};
  const GaitKind kind = result.points.front().gait.kind;
  const auto params = gait_parameters(kind);

  const std::string csv_path = dir + "/sweep.csv";
  std::ofstream csv(csv_path);
  std::string line;
  for (const GaitParameterInfo& p : params) {
    line += p.name;
    line += ',';
  }
  line += "speed_mps,speed_body_lengths_per_s\n";
  csv << line;
  for (const SweepPoint& point : result.points) {
    line.clear();
    for (std::size_t p = 0; p < params.size(); ++p) {
      append_csv_number(line, point.gait.values[p]);
      line += ',';
    }
    append_csv_number(line, point.speed_mps);
    line += ',';
    append_csv_number(line, point.speed_mps / body_length);
    line += '\n';
    csv << line;
  }
  csv.close();
  if (!csv) return Error{csv_path + ": write error"};

  const SweepPoint& best = result.points[result.best];
  nlohmann::json parameters = nlohmann::json::object();
  for (std::size_t p = 0; p < params.size(); ++p) parameters[std::string(params[p].name)] = best.gait.values[p];
  nlohmann::json json = {
      {"robot", config.name()},
      {"friction", std::string(to_string(config.friction.model))},
      {"gait", std::string(to_string(kind))},
      {"parameters", parameters},
      {"speed_mps", best.speed_mps},
      {"speed_body_lengths_per_s", best.speed_mps / body_length},
      {"body_length_m", body_length},
      {"seed", options.seed},
      {"seconds_per_point", options.seconds},
      {"warmup_s", options.warmup},
      {"continuous", options.continuous},
      {"control_period_s", config.control.period},
      {"physics_step_s", config.world.step},
      {"points", result.points.size()},
      {"wall_seconds", result.wall_seconds},
      {"config", config.source},
  };
  nlohmann::json body = nlohmann::json::object();
  for (const auto& [name, value] : body_signature(config)) body[name] = value;
  json["body"] = body;
  // A sweep around limp joints measures a crippled body: not a reference for the whole one.
  if (!options.limp.empty()) {
    json["limp_joints"] = nlohmann::json::array();
    for (int j : options.limp) json["limp_joints"].push_back(j + 1);
  }
  const std::string json_path = dir + "/best.json";
  std::ofstream out(json_path);
  out << json.dump(2) << '\n';
  out.close();
  if (!out) return Error{json_path + ": write error"};
  return {};
}

}  // namespace vertebra::sim
