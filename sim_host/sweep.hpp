// Grid search over a gait's parameters for one robot and friction model: every combination of the grid's values
// is run from the same seed and scored by its speed after a warm-up. The best speed is the reference a learned
// gait is measured against (configs/reference_speeds.toml).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim_host/gait_runner.hpp"
#include "sim_host/gaits.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim {

struct SweepGrid {
  GaitKind kind = GaitKind::kSerpenoid;
  // values[p]: the values of gait_parameters(kind)[p] to try.
  std::vector<std::vector<double>> values;

  // The default grid of gaits.cpp.
  static SweepGrid defaults(GaitKind kind);
  // Every combination, skipping duplicates that differ only in a phase whose amplitude is zero.
  std::vector<Gait> points() const;
};

struct SweepOptions {
  double seconds = 12.0;  // simulated per point
  double warmup = 2.0;    // s left out of the score
  std::uint64_t seed = 1;
  bool continuous = false;
  std::vector<int> limp;  // joints (0-based) limp at every point (GaitRunOptions::limp)
  // Called after every point (index, count, gait, its run): progress output.
  std::function<void(std::size_t, std::size_t, const Gait&, const GaitRunResult&)> progress;
};

struct SweepPoint {
  Gait gait;
  double speed_mps = 0.0;  // measured after warm-up
};

struct SweepResult {
  std::vector<SweepPoint> points;
  std::size_t best = 0;
  double wall_seconds = 0.0;
  double simulated_seconds = 0.0;
};

Result<SweepResult> run_sweep(const RobotConfig& config, const SweepGrid& grid, const SweepOptions& options);

// DIR/sweep.csv (one row per point: the parameters, then speed_mps and speed_body_lengths_per_s) and
// DIR/best.json (robot, friction, gait, parameters, speed_mps, speed_body_lengths_per_s, seed, seconds, warmup).
Result<void> write_sweep(const std::string& dir, const RobotConfig& config, const SweepResult& result,
                         const SweepOptions& options, double body_length);

}  // namespace vertebra::sim
