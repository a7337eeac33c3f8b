// The figure of tools/bench-compare: for every robot and budget a panel of every method's net progress (the
// 10 s running net speed, progress.hpp) against simulated time, the median over seeds as a line and the
// quartiles as a band, with the reference gait's net speed.
#pragma once

#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/chart.hpp"

namespace vertebra::viz {

// `compare_path`: a compare.json; each run's log.csv is read from <its folder>/<group dir>/<method>/seed<N>/.
sim::Result<Figure> compare_figure(const std::string& compare_path, int width = 900);

// The p-quantile of sorted `values` by linear interpolation between order statistics (Python's
// statistics.quantiles(method="inclusive"), as the benchmark tables use).
double quantile(const std::vector<double>& sorted, double p);

}  // namespace vertebra::viz
