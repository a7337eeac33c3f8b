// A run directory as the viewer, the renderer and the plots read it (docs/viewer.md):
//   trajectory.bin   the bodies' poses (needed to draw the robot; optional for the plots)
//   log.csv          per control period: t, com_x, com_y, com_z, speed_mps, heading_speed_mps, ... (needed)
//   learning.csv     per control period: rule counts, random share, each module's output (learning runs only)
//   summary.json     the goal, the reference gait's net speed (optional)
//   rules/module_<i>.txt  each module's final laws in rulemine's text form (learning runs only)
//   decisions.csv    per control period, the rule that decided each module's output, as text (in-process
//                    learning runs only; sim_host/lockstep/decision_log.hpp)
// A missing optional file leaves its part empty; a missing or corrupt required one is an Error naming it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim_host/progress.hpp"
#include "sim_host/result.hpp"
#include "sim_host/trajectory.hpp"
#include "sim_host/vec3.hpp"

namespace vertebra::viz {

// A CSV file of numbers with a header row.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const;  // -1 when absent
  bool has(const std::string& name) const { return column(name) >= 0; }
  std::vector<double> values(const std::string& name) const;  // empty when absent
};

// Reads a CSV of numbers; an Error names the file and the line.
sim::Result<CsvTable> read_csv_table(const std::string& path);

// The goal as summary.json gives it, in world coordinates.
struct GoalMark {
  enum class Kind { kNone, kDirection, kPoint };
  Kind kind = Kind::kNone;
  sim::Vec3 direction{1.0, 0.0, 0.0};  // kDirection: unit, horizontal
  sim::Vec3 point;                     // kPoint
  double radius_m = 0.0;               // kPoint: the reached radius
};

// decisions.csv: rules[r][i] is the rule that decided module i+1's output in the period ending at t[r] ("random",
// "none" as decision_log.hpp says).
struct DecisionTable {
  std::vector<double> t;
  std::vector<std::vector<std::string>> rules;
  bool empty() const { return t.empty(); }
  // The row at simulated time `at` (the last one at or before it), or -1.
  int row_at(double at) const;
};

// Reads decisions.csv; an Error names the file and the line. A half-written last line is left out.
sim::Result<DecisionTable> read_decisions(const std::string& path);

struct RunData {
  std::string dir;
  std::optional<sim::Trajectory> trajectory;
  CsvTable log;
  CsvTable learning;                         // no rows for runs that did not learn
  nlohmann::json summary = nlohmann::json::object();
  GoalMark goal;
  std::optional<double> reference_net_speed_mps;
  std::vector<std::vector<std::string>> rules;  // rules[i]: module i+1's laws, one a line
  DecisionTable decisions;                      // empty without decisions.csv (older runs, hil runs)
  double period = 0.1;                          // control period (s)
};

struct LoadOptions {
  bool trajectory = true;  // trajectory.bin is required
  bool log = true;         // log.csv is required
};

sim::Result<RunData> load_run(const std::string& dir, const LoadOptions& options = {});

// The centre of mass after every control period (log.csv), with the start point, for progress.hpp.
sim::ComTrack com_track(const RunData& run);

// The running net speed (progress.hpp's running_net_speed over 10 s): (t, m/s) pairs.
std::vector<std::pair<double, double>> net_progress_series(const RunData& run);

// The goal mark from summary.json's "goal" object (kNone when there is none).
GoalMark goal_from_summary(const nlohmann::json& summary);

}  // namespace vertebra::viz
