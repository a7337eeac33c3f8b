// The scaling benchmark's figure (tools/bench-scaling's scaling.json): for each robot kind against its module
// count, the median net fraction of each size's own reference with its quartiles, the median time to half the
// reference, the rules per module (common and specific), and the bus load at 1 Mbit/s.
#pragma once

#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/chart.hpp"

namespace vertebra::viz {

sim::Result<Figure> scaling_figure(const std::string& scaling_path, int width = 900);

}  // namespace vertebra::viz
