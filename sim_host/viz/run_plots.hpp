// The figures `vertebra plot` writes (docs/viewer.md), built from run directories:
//   learning_curves  net progress (10 s), heading speed (10 s mean), the reference gait's net speed; common and
//                    specific rule counts; the share of random outputs (10 s mean). A run without learning.csv
//                    (a scripted gait) gets the first panel only.
//   path             the centre of mass's path seen from above, with the start, the end and the goal.
//   bench            for tools/bench-learning's bench.json: every seed's net progress per variant, with the median.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sim_host/result.hpp"
#include "sim_host/viz/chart.hpp"
#include "sim_host/viz/run_data.hpp"

namespace vertebra::viz {

Figure learning_curves_figure(const RunData& run, int width = 900);
Figure path_figure(const RunData& run, int width = 640);

// `bench_path`: a bench.json; each run's log.csv is read from <its folder>/<variant>/seed<N>/.
sim::Result<Figure> bench_figure(const std::string& bench_path, int width = 900);

// A running mean over `window` samples (the first window-1 values average what there is so far).
std::vector<double> running_mean(const std::vector<double>& values, std::size_t window);

}  // namespace vertebra::viz
