#include "sim_host/viz/run_data.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim_host/goal.hpp"

namespace vertebra::viz {
namespace fs = std::filesystem;

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const int c = column(name);
  std::vector<double> out;
  if (c < 0) return out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[static_cast<std::size_t>(c)]);
  return out;
}

sim::Result<CsvTable> read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) return sim::Error{path + ": cannot open the file: " + std::strerror(errno)};
  CsvTable table;
  std::string line;
  if (!std::getline(in, line) || line.empty()) return sim::Error{path + ": empty file (no header row)"};
  {
    std::stringstream header(line);
    for (std::string name; std::getline(header, name, ',');) table.columns.push_back(name);
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<double> row;
    row.reserve(table.columns.size());
    const char* p = line.c_str();
    for (;;) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) return sim::Error{path + ":" + std::to_string(number) + ": not a number in column " +
                                      std::to_string(row.size() + 1)};
      row.push_back(v);
      p = end;
      if (*p == ',') {
        ++p;
        continue;
      }
      if (*p == '\0' || *p == '\r') break;
      return sim::Error{path + ":" + std::to_string(number) + ": unexpected '" + std::string(1, *p) + "'"};
    }
    if (row.size() != table.columns.size()) {
      // A run cut short can leave its last line half written: keep what came before it.
      if (in.peek() == std::char_traits<char>::eof()) break;
      return sim::Error{path + ":" + std::to_string(number) + ": " + std::to_string(row.size()) + " values, the header has " +
                        std::to_string(table.columns.size())};
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

int DecisionTable::row_at(double at) const {
  const auto it = std::upper_bound(t.begin(), t.end(), at);
  return static_cast<int>(it - t.begin()) - 1;
}

sim::Result<DecisionTable> read_decisions(const std::string& path) {
  std::ifstream in(path);
  if (!in) return sim::Error{path + ": cannot open the file: " + std::strerror(errno)};
  std::string line;
  if (!std::getline(in, line) || line.rfind("t,", 0) != 0) return sim::Error{path + ": no header row 't,m1_rule,...'"};
  const auto columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
  DecisionTable table;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    char* end = nullptr;
    const double t = cells.empty() ? 0.0 : std::strtod(cells[0].c_str(), &end);
    const bool good = !cells.empty() && end != cells[0].c_str() && *end == '\0' && cells.size() == columns + 1;
    if (!good) {
      // A run cut short can leave its last line half written: keep what came before it.
      if (in.peek() == std::char_traits<char>::eof()) break;
      return sim::Error{path + ":" + std::to_string(number) + ": not a time and " + std::to_string(columns) + " rules"};
    }
    table.t.push_back(t);
    cells.erase(cells.begin());
    table.rules.push_back(std::move(cells));
  }
  return table;
}

GoalMark goal_from_summary(const nlohmann::json& summary) {
  GoalMark g;
  if (!summary.is_object() || !summary.contains("goal") || !summary["goal"].is_object()) return g;
  const nlohmann::json& j = summary["goal"];
  const auto pair = [](const nlohmann::json& v, sim::Vec3& out) {
    if (!v.is_array() || v.size() < 2 || !v[0].is_number() || !v[1].is_number()) return false;
    out = {v[0].get<double>(), v[1].get<double>(), 0.0};
    return true;
  };
  const std::string kind = j.value("kind", "");
  if (kind == "direction" && j.contains("direction") && pair(j["direction"], g.direction)) {
    g.kind = GoalMark::Kind::kDirection;
  } else if (kind == "point" && j.contains("point") && pair(j["point"], g.point)) {
    g.kind = GoalMark::Kind::kPoint;
    g.radius_m = j.contains("reached_radius_m") && j["reached_radius_m"].is_number() ? j["reached_radius_m"].get<double>()
                                                                                      : sim::kGoalReachedRadiusM;
  }
  return g;
}

sim::Result<RunData> load_run(const std::string& dir, const LoadOptions& options) {
  RunData run;
  run.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return sim::Error{dir + ": no such run directory"};
  const fs::path base(dir);
  const std::string trajectory = (base / "trajectory.bin").string();
  if (fs::exists(trajectory, ec)) {
    auto t = sim::read_trajectory(trajectory);
    if (!t) return t.error();
    if (t->frames.empty()) return sim::Error{trajectory + ": no frames"};
    run.trajectory = std::move(t.value());
  } else if (options.trajectory) {
    return sim::Error{trajectory + ": no such file (was the run made with --no-trajectory?)"};
  }
  const std::string log = (base / "log.csv").string();
  if (fs::exists(log, ec)) {
    auto t = read_csv_table(log);
    if (!t) return t.error();
    for (const char* column : {"t", "com_x", "com_y", "speed_mps"}) {
      if (!t->has(column)) return sim::Error{log + ": no column '" + column + "'"};
    }
    run.log = std::move(t.value());
  } else if (options.log) {
    return sim::Error{log + ": no such file"};
  }
  const std::string learning = (base / "learning.csv").string();
  if (fs::exists(learning, ec)) {
    auto t = read_csv_table(learning);
    if (!t) return t.error();
    run.learning = std::move(t.value());
  }
  const std::string decisions = (base / "decisions.csv").string();
  if (fs::exists(decisions, ec)) {
    auto d = read_decisions(decisions);
    if (!d) return d.error();
    run.decisions = std::move(d.value());
  }
  const std::string summary = (base / "summary.json").string();
  if (fs::exists(summary, ec)) {
    std::ifstream in(summary);
    run.summary = nlohmann::json::parse(in, nullptr, false);
    if (run.summary.is_discarded() || !run.summary.is_object()) return sim::Error{summary + ": not a JSON object"};
    run.goal = goal_from_summary(run.summary);
    if (run.summary.contains("reference_net_speed_mps") && run.summary["reference_net_speed_mps"].is_number()) {
      run.reference_net_speed_mps = run.summary["reference_net_speed_mps"].get<double>();
    }
    if (run.summary.contains("control_period_s") && run.summary["control_period_s"].is_number()) {
      run.period = run.summary["control_period_s"].get<double>();
    }
  }
  if (run.log.rows.size() >= 2 && !run.summary.contains("control_period_s")) {
    run.period = run.log.rows[1][0] - run.log.rows[0][0];
  }
  for (int i = 1;; ++i) {
    const fs::path file = base / "rules" / ("module_" + std::to_string(i) + ".txt");
    if (!fs::exists(file, ec)) break;
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') lines.push_back(line);
    }
    run.rules.push_back(std::move(lines));
  }
  return run;
}

sim::ComTrack com_track(const RunData& run) {
  sim::ComTrack track;
  track.period = run.period;
  const int x = run.log.column("com_x"), y = run.log.column("com_y"), z = run.log.column("com_z");
  if (x < 0 || y < 0 || run.log.rows.empty()) return track;
  const auto at = [&](const std::vector<double>& row) {
    return sim::Vec3{row[static_cast<std::size_t>(x)], row[static_cast<std::size_t>(y)],
                     z >= 0 ? row[static_cast<std::size_t>(z)] : 0.0};
  };
  // The start point: summary.json's start is not recorded, so the first period's point stands in for t = 0
  // unless the trajectory's first frame gives the centre of mass at t = 0.
  sim::Vec3 start = at(run.log.rows.front());
  if (run.trajectory && !run.trajectory->frames.empty()) {
    double mass = 0.0;
    sim::Vec3 sum;
    const auto& f = run.trajectory->frames.front();
    for (std::size_t b = 0; b < f.poses.size() && b < run.trajectory->bodies.size(); ++b) {
      const double m = run.trajectory->bodies[b].mass;
      sum = {sum.x + m * f.poses[b].position.x, sum.y + m * f.poses[b].position.y, sum.z + m * f.poses[b].position.z};
      mass += m;
    }
    if (mass > 0.0) start = {sum.x / mass, sum.y / mass, sum.z / mass};
  }
  track.points.push_back(start);
  for (const auto& row : run.log.rows) track.points.push_back(at(row));
  return track;
}

std::vector<std::pair<double, double>> net_progress_series(const RunData& run) {
  return sim::running_net_speed(com_track(run));
}

}  // namespace vertebra::viz
