// What `vertebra learn`, `vertebra sim` and `vertebra hil` print when a learning run ends: its speed next to
// the reference gait's, the rule counts, and the bus load it caused.
#pragma once

#include <nlohmann/json.hpp>

namespace vertebra::sim::cli {

// `s` is the run's summary.json; `wall` the wall-clock seconds the run took.
void print_learning_summary(const nlohmann::json& s, double wall);

}  // namespace vertebra::sim::cli
